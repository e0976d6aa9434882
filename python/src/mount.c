/* python/src/mount.c -- isocont.mount("static" | "harmonic" | "random",
 * ...): the six-DOF linear mount's static deflection, base
 * transmissibility and random response (mount6.h) as "isocont mount
 * static", "isocont mount harmonic" and "isocont mount random".
 *
 * Part of isocont.  The keys and numbers are those of the CLI's JSON:
 * static {cg, accel_g, isolators {name: {global, local}}, points {name}};
 * harmonic {axis, points {cg | name: {freq_hz, x|y|z: {mag, phase_deg}}}}
 * on the CLI's frequency grid (iso_mount_grid: 100 per decade, 10 per
 * band of 3 about each natural frequency, default range f1 / 10 .. 10 f6),
 * phases unwrapped along the sweep; random {grms {cg | name: {x, y, z}},
 * axis, input_grms, range_hz} on the grid of the PSD's range, with the
 * response PSDs. */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "iso_io.h"
#include "mount6.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char *const axis_names[3] = { "x", "y", "z" };

static iso_mount *
mount_open (const char *file)
{
  char err[1024];
  iso_mount *m = NULL;
  if (iso_mount_read_file (file, &m, err, sizeof err) != CONT_OK)
    {
      PyErr_SetString (isopy_error, err);
      return NULL;
    }
  return m;
}

/* d[k] = v (a new reference; NULL is skipped, its error stays set). */
static void
put (PyObject *d, const char *k, PyObject *v)
{
  if (v == NULL)
    return;
  PyDict_SetItemString (d, k, v);
  Py_DECREF (v);
}

PyObject *
isopy_mount_static (PyObject *self, PyObject *args)
{
  const char *file;
  double a[3], q[6];
  iso_mount *m;
  PyObject *d, *isos, *pts;
  size_t i;
  int st;
  (void) self;
  if (!PyArg_ParseTuple (args, "s(ddd)", &file, &a[0], &a[1], &a[2]))
    return NULL;
  if ((m = mount_open (file)) == NULL)
    return NULL;
  st = iso_mount_static (m, a, q);
  if (st != CONT_OK)
    {
      PyErr_SetString (st == ISO_EPARAM ? isopy_error : PyExc_RuntimeError,
                       iso_mount_message (m));
      iso_mount_free (m);
      return NULL;
    }
  d = PyDict_New ();
  isos = PyDict_New ();
  pts = PyDict_New ();
  put (d, "cg", isopy_darray (q, 6));
  put (d, "accel_g", isopy_darray (a, 3));
  for (i = 0; i < m->niso; i++)
    {
      double dg[3], dl[3];
      iso_mount_isolator_deflection (m, i, q, dg, dl);
      put (isos, m->iso[i].name,
           Py_BuildValue ("{s:N,s:N}", "global", isopy_darray (dg, 3),
                          "local", isopy_darray (dl, 3)));
    }
  for (i = 0; i < m->npts; i++)
    {
      double p[3];
      iso_mount_point_motion (m->pts[i].pos, q, p);
      put (pts, m->pts[i].name, isopy_darray (p, 3));
    }
  put (d, "points", pts);
  put (d, "isolators", isos);
  iso_mount_free (m);
  if (PyErr_Occurred ())
    {
      Py_DECREF (d);
      return NULL;
    }
  return d;
}

/* Magnitude and unwrapped phase (deg) of location l, direction a, at
 * frequency k from its motion dr + i di (the CLI's loop). */
static void
harm_store (double *mag, double *ph, size_t nf, size_t l, int a, size_t k,
            double dr, double di)
{
  size_t idx = nf * (3 * l + (size_t) a) + k;
  double p = atan2 (di, dr) * 180 / M_PI;
  mag[idx] = hypot (dr, di);
  if (k > 0)
    {
      double prev = ph[idx - 1];
      while (p - prev > 180)
        p -= 360;
      while (p - prev < -180)
        p += 360;
    }
  ph[idx] = p;
}

/* The transmissibilities on f[0..nf-1] into mag, ph (nf * 3 * nloc).
 * 0, or -1 with an exception. */
static int
harm_sweep (const iso_mount *m, int axis, const double *f, size_t nf,
            double *mag, double *ph)
{
  size_t k, l, nloc = m->npts + 1;
  int a, st;
  for (k = 0; k < nf; k++)
    {
      double Qr[6], Qi[6];
      st = iso_mount_transmissibility (m, axis, f[k], ISO_MOUNT_HYSTERETIC,
                                       NULL, Qr, Qi);
      if (st != CONT_OK)
        {
          PyErr_Format (PyExc_RuntimeError, "singular dynamic stiffness at "
                        "%g Hz (%s)", f[k], iso_strerror (st));
          return -1;
        }
      for (l = 0; l < nloc; l++)
        {
          double dr[3], di[3];
          if (l == 0)
            {
              memcpy (dr, Qr, sizeof dr);
              memcpy (di, Qi, sizeof di);
            }
          else
            {
              iso_mount_point_motion (m->pts[l - 1].pos, Qr, dr);
              iso_mount_point_motion (m->pts[l - 1].pos, Qi, di);
            }
          for (a = 0; a < 3; a++)
            harm_store (mag, ph, nf, l, a, k, dr[a], di[a]);
        }
    }
  return 0;
}

PyObject *
isopy_mount_harmonic (PyObject *self, PyObject *args)
{
  const char *file;
  int axis;
  PyObject *f0o, *f1o, *d = NULL, *pts;
  Py_ssize_t npoints;
  iso_mount_grid_params gp = iso_mount_grid_default ();
  iso_mount_modal r;
  iso_mount *m;
  double f0, f1, *f = NULL, *mag = NULL, *ph = NULL;
  size_t nf = 0, l, nloc;
  int a, st;
  (void) self;
  if (!PyArg_ParseTuple (args, "siOOn", &file, &axis, &f0o, &f1o, &npoints))
    return NULL;
  if (axis < 0 || axis > 2 || npoints < 0)
    {
      PyErr_SetString (isopy_error, "mount harmonic: axis X, Y or Z, "
                       "npoints >= 0");
      return NULL;
    }
  if ((m = mount_open (file)) == NULL)
    return NULL;
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      PyErr_SetString (st == ISO_EPARAM ? isopy_error : PyExc_RuntimeError,
                       iso_mount_message (m));
      goto out;
    }
  f0 = f0o != Py_None ? PyFloat_AsDouble (f0o) : r.freq_hz[0] / 10;
  f1 = f1o != Py_None ? PyFloat_AsDouble (f1o) : r.freq_hz[5] * 10;
  if (PyErr_Occurred ())
    goto out;
  gp.per_decade = npoints ? (size_t) npoints : 100;
  gp.per_band = 10;
  gp.band = 3;
  if (iso_mount_grid (&r, NULL, f0, f1, &gp, &f, &nf) != CONT_OK)
    {
      PyErr_Format (isopy_error, "mount harmonic: cannot build the "
                    "frequency grid on %g:%g Hz", f0, f1);
      goto out;
    }
  nloc = m->npts + 1;
  mag = PyMem_Malloc (nf * 3 * nloc * sizeof *mag + 1);
  ph = PyMem_Malloc (nf * 3 * nloc * sizeof *ph + 1);
  if (mag == NULL || ph == NULL)
    {
      PyErr_NoMemory ();
      goto out;
    }
  if (harm_sweep (m, axis, f, nf, mag, ph) != 0)
    goto out;
  d = PyDict_New ();
  pts = PyDict_New ();
  for (l = 0; l < nloc; l++)
    {
      PyObject *e = PyDict_New ();
      put (e, "freq_hz", isopy_darray (f, nf));
      for (a = 0; a < 3; a++)
        put (e, axis_names[a],
             Py_BuildValue ("{s:N,s:N}", "mag",
                            isopy_darray (mag + nf * (3 * l + (size_t) a), nf),
                            "phase_deg",
                            isopy_darray (ph + nf * (3 * l + (size_t) a), nf)));
      put (pts, l == 0 ? "cg" : m->pts[l - 1].name, e);
    }
  put (d, "axis", PyUnicode_FromString (axis_names[axis]));
  put (d, "points", pts);
  if (PyErr_Occurred ())
    Py_CLEAR (d);
out:
  free (f);
  PyMem_Free (mag);
  PyMem_Free (ph);
  iso_mount_free (m);
  return d;
}

/* The PSD of spec: "F1:S1,F2:S2,..." or a file (as the CLI's --psd). */
static iso_mount_psd *
random_psd (const char *spec)
{
  char err[512];
  iso_mount_psd *psd;
  FILE *fp = strchr (spec, ':') ? fopen (spec, "r") : NULL;
  if (fp != NULL)
    fclose (fp);
  psd = (strchr (spec, ':') && fp == NULL)
            ? iso_mount_psd_parse (spec, err, sizeof err)
            : iso_mount_psd_read (spec, err, sizeof err);
  if (psd == NULL)
    PyErr_Format (isopy_error, "mount random: psd: %s", err);
  return psd;
}

/* The response PSDs so[] and grms[] of m on f[0..nf-1] as a dict (the
 * CLI's JSON keys grms, axis, input_grms, range_hz, plus the PSDs). */
static PyObject *
random_dict (const iso_mount *m, const iso_mount_psd *psd, int axis,
             const double *f, size_t nf, const double *so, const double *grms,
             double f0, double f1)
{
  PyObject *d = PyDict_New (), *g = PyDict_New (), *ps = PyDict_New ();
  double *sin_ = PyMem_Malloc ((nf + 1) * sizeof *sin_);
  size_t l, k, nloc = m->npts + 1;
  int a;
  if (sin_ == NULL)
    {
      Py_XDECREF (d);
      Py_XDECREF (g);
      Py_XDECREF (ps);
      return PyErr_NoMemory ();
    }
  for (k = 0; k < nf; k++)
    sin_[k] = iso_mount_psd_eval (psd, f[k]);
  for (l = 0; l < nloc; l++)
    {
      const char *name = l == 0 ? "cg" : m->pts[l - 1].name;
      PyObject *e = PyDict_New (), *o = PyDict_New ();
      for (a = 0; a < 3; a++)
        {
          put (e, axis_names[a], PyFloat_FromDouble (grms[3 * l + (size_t) a]));
          put (o, axis_names[a],
               isopy_darray (so + nf * (3 * l + (size_t) a), nf));
        }
      put (g, name, e);
      put (ps, name, o);
    }
  put (d, "grms", g);
  put (d, "axis", PyUnicode_FromString (axis_names[axis]));
  put (d, "input_grms", PyFloat_FromDouble (iso_mount_psd_grms (psd)));
  put (d, "range_hz", Py_BuildValue ("(dd)", f0, f1));
  put (d, "freq_hz", isopy_darray (f, nf));
  put (d, "psd_in", isopy_darray (sin_, nf));
  put (d, "psd", ps);
  PyMem_Free (sin_);
  if (PyErr_Occurred ())
    Py_CLEAR (d);
  return d;
}

PyObject *
isopy_mount_random (PyObject *self, PyObject *args)
{
  const char *file, *spec;
  int axis;
  PyObject *f0o, *f1o, *d = NULL;
  iso_mount_modal r;
  iso_mount_psd *psd = NULL;
  iso_mount *m = NULL;
  double f0, f1, *f = NULL, *so = NULL, *grms = NULL;
  size_t nf = 0, nloc, i;
  int st;
  (void) self;
  if (!PyArg_ParseTuple (args, "ssiOO", &file, &spec, &axis, &f0o, &f1o))
    return NULL;
  if (axis < 0 || axis > 2)
    {
      PyErr_SetString (isopy_error, "mount random: axis X, Y or Z");
      return NULL;
    }
  if ((psd = random_psd (spec)) == NULL || (m = mount_open (file)) == NULL)
    goto out;
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      PyErr_SetString (st == ISO_EPARAM ? isopy_error : PyExc_RuntimeError,
                       iso_mount_message (m));
      goto out;
    }
  f0 = psd->f[0];
  f1 = psd->f[psd->n - 1];
  if (f0o != Py_None)
    f0 = fmax (f0, PyFloat_AsDouble (f0o));
  if (f1o != Py_None)
    f1 = fmin (f1, PyFloat_AsDouble (f1o));
  if (PyErr_Occurred ())
    goto out;
  if (!(f1 > f0))
    {
      PyErr_Format (isopy_error, "mount random: the range does not overlap "
                    "the PSD (%g to %g Hz)", psd->f[0], psd->f[psd->n - 1]);
      goto out;
    }
  if (iso_mount_grid (&r, psd, f0, f1, NULL, &f, &nf) != CONT_OK)
    {
      PyErr_SetString (PyExc_RuntimeError, "mount random: cannot build the "
                       "grid");
      goto out;
    }
  nloc = m->npts + 1;
  so = PyMem_Malloc (nf * 3 * nloc * sizeof *so + 1);
  grms = PyMem_Malloc (3 * nloc * sizeof *grms + 1);
  if (so == NULL || grms == NULL)
    {
      PyErr_NoMemory ();
      goto out;
    }
  st = iso_mount_random (m, axis, psd, f, nf, so, grms);
  if (st != CONT_OK)
    {
      PyErr_Format (PyExc_RuntimeError, "mount random: %s", iso_strerror (st));
      goto out;
    }
  for (i = 0; i < 3 * nloc; i++)
    if (!isfinite (grms[i]) || !isfinite (iso_mount_psd_grms (psd)))
      {
        PyErr_SetString (isopy_error, "mount random: psd: the levels are too "
                         "large, the response overflows; scale the PSD down");
        goto out;
      }
  d = random_dict (m, psd, axis, f, nf, so, grms, f0, f1);
out:
  free (f);
  PyMem_Free (so);
  PyMem_Free (grms);
  iso_mount_psd_free (psd);
  iso_mount_free (m);
  return d;
}

/* Peak absolute acceleration (g) and relative displacement (m) per
 * location and direction, the largest |value| with its sign, over the
 * nt samples of acc and u (6 per sample), as {cg | name: {x, y, z}}
 * dicts (the CLI's peak_accel_g, peak_rel_disp_m). */
static void
shock_peaks (const iso_mount *m, const double *acc, const double *u,
             size_t nt, PyObject *pa, PyObject *pd)
{
  size_t l, k, nloc = m->npts + 1;
  int a;
  for (l = 0; l < nloc; l++)
    {
      double peak_a[3] = { 0, 0, 0 }, peak_u[3] = { 0, 0, 0 };
      const char *name = l == 0 ? "cg" : m->pts[l - 1].name;
      for (k = 0; k < nt; k++)
        {
          double da[3], du[3];
          if (l == 0)
            {
              memcpy (da, acc + 6 * k, sizeof da);
              memcpy (du, u + 6 * k, sizeof du);
            }
          else
            {
              iso_mount_point_motion (m->pts[l - 1].pos, acc + 6 * k, da);
              iso_mount_point_motion (m->pts[l - 1].pos, u + 6 * k, du);
            }
          for (a = 0; a < 3; a++)
            {
              double ag = da[a] / ISO_MOUNT_G0;
              if (fabs (ag) > fabs (peak_a[a]))
                peak_a[a] = ag;
              if (fabs (du[a]) > fabs (peak_u[a]))
                peak_u[a] = du[a];
            }
        }
      put (pa, name, Py_BuildValue ("{s:d,s:d,s:d}", "x", peak_a[0], "y",
                                    peak_a[1], "z", peak_a[2]));
      put (pd, name, Py_BuildValue ("{s:d,s:d,s:d}", "x", peak_u[0], "y",
                                    peak_u[1], "z", peak_u[2]));
    }
}

/* The half-sine base shock of "isocont mount shock": the response by
 * time integration with the viscous equivalent damping (iso_mount_viscous,
 * iso_mount_integrate) on nt samples of [0, t_end] and the shock response
 * spectrum on 100 log-spaced frequencies from 5 to 2000 Hz. */
PyObject *
isopy_mount_shock (PyObject *self, PyObject *args)
{
  const char *file;
  int axis, st;
  double amp, dur, t_end, zeta, C[36], fn[100], srs[100];
  double *t = NULL, *u = NULL, *acc = NULL;
  Py_ssize_t npoints;
  iso_mount_modal r;
  iso_mount_halfsine pulse;
  iso_mount *m = NULL;
  PyObject *d = NULL, *pa, *pd;
  size_t nt, k;
  (void) self;
  if (!PyArg_ParseTuple (args, "siddddn", &file, &axis, &amp, &dur, &t_end,
                         &zeta, &npoints))
    return NULL;
  if (axis < 0 || axis > 2 || !isfinite (amp) || !(dur > 0)
      || !isfinite (dur) || !(t_end >= 0) || !(zeta >= 0 && zeta < 1)
      || npoints == 1 || npoints < 0)
    {
      PyErr_Format (isopy_error, "mount shock: axis X, Y or Z, a finite "
                    "amplitude (%g), duration > 0 (%g), time >= 0 (%g, 0: "
                    "default), 0 <= zeta < 1 (%g), npoints >= 2 (%zd, 0: "
                    "default)", amp, dur, t_end, zeta, npoints);
      return NULL;
    }
  if ((m = mount_open (file)) == NULL)
    return NULL;
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      PyErr_SetString (st == ISO_EPARAM ? isopy_error : PyExc_RuntimeError,
                       iso_mount_message (m));
      goto out;
    }
  nt = npoints ? (size_t) npoints : 2000;
  pulse.amp_g = amp;
  pulse.dur = dur;
  if (!(t_end > 0))
    t_end = pulse.dur + 5.0 / r.freq_hz[0];
  if (!(t_end * r.freq_hz[5] <= 1e6) || nt > 1e6)
    {
      PyErr_Format (isopy_error, "mount shock: %g s simulated (duration, "
                    "time) are %.3g cycles of the highest mode at %g Hz and "
                    "%zu samples (npoints); at most 1e+06 of each", t_end,
                    t_end * r.freq_hz[5], r.freq_hz[5], nt);
      goto out;
    }
  iso_mount_viscous (m, &r, C);
  t = PyMem_Malloc (nt * sizeof *t);
  u = PyMem_Malloc (6 * nt * sizeof *u);
  acc = PyMem_Malloc (6 * nt * sizeof *acc);
  if (t == NULL || u == NULL || acc == NULL)
    {
      PyErr_NoMemory ();
      goto out;
    }
  for (k = 0; k < nt; k++)
    t[k] = t_end * (double) k / (double) (nt - 1);
  st = iso_mount_integrate (m, C, axis, iso_mount_halfsine_accel, &pulse,
                            pulse.dur, t, nt, u, acc, NULL);
  if (st != CONT_OK)
    {
      PyErr_Format (PyExc_RuntimeError, "mount shock: time integration "
                    "failed: %s", iso_strerror (st));
      goto out;
    }
  for (k = 0; k < 100; k++)
    fn[k] = 5.0 * pow (2000.0 / 5.0, (double) k / 99.0);
  st = iso_mount_srs (&pulse, zeta, fn, 100, srs, NULL);
  if (st != CONT_OK)
    {
      PyErr_Format (PyExc_RuntimeError, "mount shock: SRS failed: %s",
                    iso_strerror (st));
      goto out;
    }
  d = PyDict_New ();
  pa = PyDict_New ();
  pd = PyDict_New ();
  shock_peaks (m, acc, u, nt, pa, pd);
  put (d, "peak_accel_g", pa);
  put (d, "peak_rel_disp_m", pd);
  put (d, "axis", PyUnicode_FromString (axis_names[axis]));
  put (d, "pulse", Py_BuildValue ("{s:d,s:d,s:s}", "amplitude_g", pulse.amp_g,
                                  "duration_s", pulse.dur, "shape",
                                  "half-sine"));
  put (d, "srs", Py_BuildValue ("{s:d,s:N,s:N}", "zeta", zeta, "freq_hz",
                                isopy_darray (fn, 100), "accel_g",
                                isopy_darray (srs, 100)));
  put (d, "t_s", isopy_darray (t, nt));
  if (PyErr_Occurred ())
    Py_CLEAR (d);
out:
  PyMem_Free (t);
  PyMem_Free (u);
  PyMem_Free (acc);
  iso_mount_free (m);
  return d;
}
