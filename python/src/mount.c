/* python/src/mount.c -- isocont.mount("static" | "harmonic", ...): the
 * six-DOF linear mount's static deflection and base transmissibility
 * (mount6.h) as "isocont mount static" and "isocont mount harmonic".
 *
 * Part of isocont.  The keys and numbers are those of the CLI's JSON:
 * static {cg, accel_g, isolators {name: {global, local}}, points {name}};
 * harmonic {axis, points {cg | name: {freq_hz, x|y|z: {mag, phase_deg}}}}
 * on the CLI's frequency grid (iso_mount_grid: 100 per decade, 10 per
 * band of 3 about each natural frequency, default range f1 / 10 .. 10 f6),
 * phases unwrapped along the sweep. */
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
