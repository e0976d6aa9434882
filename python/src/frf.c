/* python/src/frf.c -- isocont.frf: the FRF driver of libiso (iso_frf_cover)
 * with the settings of "isocont frf", the GIL released and Ctrl-C kept.
 *
 * Part of isocont.  The run follows cli/cmd_frf.c step by step (model,
 * units, default range, system scaling, plan, covering trace) so that the
 * JSON summary, written by the CLI's own writer (cli/out_json.c), is the
 * one "isocont frf MODEL ... --json" writes for the same settings
 * (doc/python.md, "Results equal to the command line"). */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <numpy/arrayobject.h>
#include "nsys.h"
#include "out.h"

/* The largest H, as the CLI's --harmonics (its Hill matrix for one DOF is
 * 4002 x 4002 complex numbers, 256 MB). */
#ifndef CLI_MAX_HARMONICS
#define CLI_MAX_HARMONICS 1000
#endif

static int
frf_progress (size_t npoints, double omega, double A1, void *data)
{
  (void) npoints;
  (void) omega;
  (void) A1;
  return isopy_run_poll (data);
}

/* The CLI's JSON summary of r (cli_frf_json, the text "isocont frf
 * --json" writes) as a Python str; "status" is "interrupted" when Ctrl-C
 * stopped the run, as the CLI writes after SIGINT. */
static PyObject *
frf_json_text (const cli_run_info *info, const iso_frf_result *r,
               int interrupted)
{
  json_t *root = cli_frf_json (info, r);
  char *text;
  PyObject *s;
  if (root == NULL)
    return PyErr_NoMemory ();
  if (interrupted)
    json_object_set_new (root, "status", json_string ("interrupted"));
  text = json_dumps (root, CLI_FRF_JSON_FLAGS);
  json_decref (root);
  if (text == NULL)
    return PyErr_NoMemory ();
  s = PyUnicode_FromFormat ("%s\n", text);
  free (text);
  return s;
}

/* The arrays of r, its point labels and coefficients, and the JSON text. */
static PyObject *
frf_result_dict (const cli_run_info *info, const iso_frf_result *r,
                 int interrupted)
{
  npy_intp dim[2];
  PyObject *d, *stable, *events, *X, *json;
  size_t i;
  dim[0] = (npy_intp) r->npoints;
  dim[1] = (npy_intp) (r->X != NULL ? r->ncoef : 0);
  stable = PyArray_SimpleNew (1, dim, NPY_INT8);
  events = PyList_New ((Py_ssize_t) r->npoints);
  X = PyArray_ZEROS (2, dim, NPY_DOUBLE, 0);
  json = frf_json_text (info, r, interrupted);
  if (stable == NULL || events == NULL || X == NULL || json == NULL)
    {
      Py_XDECREF (stable);
      Py_XDECREF (events);
      Py_XDECREF (X);
      Py_XDECREF (json);
      return NULL;
    }
  for (i = 0; i < r->npoints; i++)
    {
      ((signed char *) PyArray_DATA ((PyArrayObject *) stable))[i]
          = (signed char) r->stable[i];
      PyList_SetItem (events, (Py_ssize_t) i,
                      PyUnicode_FromString (cli_point_label (r, i)));
    }
  if (r->X != NULL && r->npoints > 0)
    memcpy (PyArray_DATA ((PyArrayObject *) X), r->X,
            r->npoints * r->ncoef * sizeof (double));
  d = Py_BuildValue (
      "{s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:N,s:O,s:i,s:n,s:n}", "Omega",
      isopy_darray (r->omega, r->npoints), "A1",
      isopy_darray (r->A1, r->npoints), "phase_deg",
      isopy_darray (r->phase_deg, r->npoints), "xmax",
      isopy_darray (r->xmax, r->npoints), "Tr",
      isopy_darray (r->Tr, r->npoints), "stable", stable, "events", events,
      "X", X, "json", json, "interrupted", interrupted ? Py_True : Py_False,
      "status_code", r->status, "ndof", (Py_ssize_t) hb_plan_ndof (info->hp),
      "nh", (Py_ssize_t) hb_plan_nh (info->hp));
  return d;
}

/* The harmonic-coefficient names of the plan: c0, a1, b1, ... (one DOF)
 * or c0_i, a1_i, ... (DOF i), in the order of X. */
static PyObject *
frf_coef_names (const hb_plan *hp)
{
  size_t n = hb_plan_size (hp), nd = hb_plan_ndof (hp), j, k, dof;
  size_t nharm = hb_plan_nharm (hp);
  PyObject *names = PyList_New ((Py_ssize_t) n);
  char buf[48];
  for (j = 0; names != NULL && j < nharm; j++)
    for (k = 0; k < 2; k++)
      for (dof = 0; dof < nd; dof++)
        {
          size_t h = hb_plan_harmonic (hp, j);
          size_t idx;
          if (h == 0 && k == 1)
            continue;
          idx = hb_plan_index (hp, h, k == 0 ? HB_COS : HB_SIN, dof);
          if (idx == (size_t) -1 || idx >= n)
            continue;
          if (h == 0)
            snprintf (buf, sizeof buf, nd > 1 ? "c0_%zu" : "c0", dof);
          else if (nd > 1)
            snprintf (buf, sizeof buf, "%c%zu_%zu", k ? 'b' : 'a', h, dof);
          else
            snprintf (buf, sizeof buf, "%c%zu", k ? 'b' : 'a', h);
          PyList_SetItem (names, (Py_ssize_t) idx, PyUnicode_FromString (buf));
        }
  for (j = 0; names != NULL && j < n; j++)
    if (PyList_GetItem (names, (Py_ssize_t) j) == NULL)
      PyList_SetItem (names, (Py_ssize_t) j, PyUnicode_FromString ("?"));
  return names;
}

/* The settings of s as the CLI's (cli_units_of reads them). */
static cli_setting *
frf_cli_settings (const isopy_settings *s)
{
  cli_setting *c = PyMem_Calloc (s->n + 1, sizeof *c);
  size_t i;
  for (i = 0; c != NULL && i < s->n; i++)
    {
      c[i].is_preset = s->is_preset[i];
      c[i].arg = s->arg[i];
    }
  return c;
}

/* Runs the covering trace of m with par (GIL released) and returns the
 * result dict.  The CLI's steps between the model and the trace are
 * done by the caller. */
static PyObject *
frf_trace (iso_model *m, iso_frf_params *par, const char *stab,
           const char *file, const cli_units *units, int hconv,
           isopy_run *run)
{
  iso_frf_cover_opts cover = iso_frf_cover_default ();
  cli_run_info info = { NULL, NULL, NULL, NULL, NULL, NULL, 0, NULL, NULL };
  iso_frf_result *r = NULL;
  iso_frf *f;
  PyObject *d = NULL;
  int st;
  cover.hconv = hconv;
  f = iso_frf_alloc (m, par, &st);
  if (f == NULL)
    {
      if (st == CONT_ENOTSUP)
        PyErr_SetString (isopy_error, "monodromy stability needs a pointwise "
                         "time-domain force (this model is hysteretic or "
                         "frequency-domain); use stability='hill'");
      else
        PyErr_Format (st == CONT_EINVAL ? isopy_error : PyExc_RuntimeError,
                      "cannot set up the continuation: %s", iso_strerror (st));
      return NULL;
    }
  isopy_run_begin (run);
  st = iso_frf_cover (m, par, &cover, frf_progress, run, &r);
  isopy_run_end (run);
  if (isopy_run_raise (run))
    {
      iso_frf_result_free (r);
      iso_frf_free (f);
      return NULL;
    }
  if (r == NULL)
    {
      PyErr_Format (PyExc_RuntimeError, "frf: %s", iso_strerror (st));
      iso_frf_free (f);
      return NULL;
    }
  info.model = m;
  info.par = par;
  info.hp = iso_frf_plan (f);
  if (par->stability == ISO_FRF_STAB_AUTO) /* the method auto picked */
    stab = r->stab_used == ISO_FRF_STAB_VARIATIONAL ? "variational" : "hill";
  info.stability = stab;
  info.model_file = file;
  info.units = units;
  d = frf_result_dict (&info, r, run->interrupted);
  if (d != NULL)
    {
      PyObject *names = frf_coef_names (info.hp);
      PyDict_SetItemString (d, "coef_names", names);
      Py_XDECREF (names);
      PyObject *nt = PyLong_FromSize_t (hb_plan_nt (info.hp));
      PyDict_SetItemString (d, "samples", nt);
      Py_XDECREF (nt);
    }
  iso_frf_result_free (r);
  iso_frf_free (f);
  return d;
}

/* Stability method by name (the CLI's --stability). */
static int
frf_stability (const char *s)
{
  if (strcmp (s, "auto") == 0)
    return ISO_FRF_STAB_AUTO;
  if (strcmp (s, "hill") == 0)
    return ISO_FRF_STAB_HILL;
  if (strcmp (s, "monodromy") == 0)
    return ISO_FRF_STAB_MONODROMY;
  if (strcmp (s, "variational") == 0)
    return ISO_FRF_STAB_VARIATIONAL;
  if (strcmp (s, "none") == 0)
    return ISO_FRF_STAB_NONE;
  PyErr_Format (isopy_error, "stability: auto, hill, variational, monodromy "
                "or none, not '%s'", s);
  return -1;
}

/* Checks and fills the stepper and plan options of par; 0 or -1. */
static int
frf_options (iso_frf_params *par, Py_ssize_t nh, Py_ssize_t nt,
             const char *hset, Py_ssize_t max_points, double ds,
             double ds_max)
{
  if (nh < 1 || nh > CLI_MAX_HARMONICS)
    {
      PyErr_Format (isopy_error, "harmonics must be >= 1 and <= %d (got "
                    "%zd)", CLI_MAX_HARMONICS, nh);
      return -1;
    }
  if (nt < 0 || (nt != 0 && nt < 2 * nh + 1))
    {
      PyErr_Format (isopy_error, "samples %zd is too few for H = %zd (need "
                    "at least 2 H + 1 = %zd)", nt, nh, 2 * nh + 1);
      return -1;
    }
  par->nh = (size_t) nh;
  par->nt = (size_t) nt;
  if (hset != NULL && strcmp (hset, "all") == 0)
    par->flags = HB_ALL;
  else if (hset != NULL && strcmp (hset, "odd") == 0)
    par->flags = HB_ODD;
  else if (hset != NULL)
    {
      PyErr_Format (isopy_error, "harmonic_set: 'all' or 'odd', not '%s'",
                    hset);
      return -1;
    }
  if (max_points < 0 || !(ds >= 0) || !(ds_max >= 0))
    {
      PyErr_SetString (isopy_error, "max_points, ds and ds_max must be >= 0");
      return -1;
    }
  if (max_points > 0)
    par->cont.max_points = (size_t) max_points;
  if (ds_max > 0)
    par->cont.ds_max = ds_max;
  if (ds > 0)
    par->cont.ds = ds;
  if (par->cont.ds > par->cont.ds_max)
    par->cont.ds = par->cont.ds_max;
  par->store_coeffs = 1;
  return 0;
}

PyObject *
isopy_frf (PyObject *self, PyObject *args, PyObject *kw)
{
  static char *kwlist[] = { "model", "file", "text", "settings", "harmonics",
                            "w0", "w1", "stability", "samples",
                            "harmonic_set", "max_points", "ds", "ds_max",
                            "force", "force_jac", "check_harmonics", NULL };
  const char *name = NULL, *file = NULL, *text = NULL, *stab = "auto";
  const char *hset = NULL;
  PyObject *setl = NULL, *w0o = Py_None, *w1o = Py_None, *force = Py_None;
  PyObject *fjac = Py_None, *d = NULL;
  Py_ssize_t nh = 7, nt = 0, maxp = 0;
  int hconv = 1;
  double ds = 0, ds_max = 0;
  iso_frf_params par = iso_frf_params_default ();
  iso_model_type *owned = NULL, *custom = NULL;
  const iso_model_type *T;
  isopy_settings s;
  isopy_run run;
  cli_setting *cs = NULL;
  cli_units units;
  iso_model *m = NULL;
  (void) self;
  memset (&run, 0, sizeof run);
  if (!PyArg_ParseTupleAndKeywords (args, kw, "zzzO!|nOOsnzndd$OOp", kwlist,
                                    &name, &file, &text, &PyList_Type, &setl,
                                    &nh, &w0o, &w1o, &stab, &nt, &hset, &maxp,
                                    &ds, &ds_max, &force, &fjac, &hconv))
    return NULL;
  if ((par.stability = frf_stability (stab)) < 0
      || frf_options (&par, nh, nt, hset, maxp, ds, ds_max) != 0)
    return NULL;
  if (isopy_settings_from (setl, &s) != 0)
    return NULL;
  if (force != Py_None)
    T = custom = isopy_custom_type (force, fjac, &run);
  else
    T = isopy_model_type (name, file, text, &owned);
  if (T == NULL || (m = isopy_model_build (T, &s)) == NULL)
    goto out;
  if (nsys_of_type (T) != NULL && par.nt > 0)
    {
      char err[512];
      if (nsys_check_samples (nsys_of_type (T), par.nt, err, sizeof err)
          != CONT_OK)
        {
          PyErr_SetString (isopy_error, err);
          goto out;
        }
    }
  cs = frf_cli_settings (&s);
  if (cs == NULL)
    {
      PyErr_NoMemory ();
      goto out;
    }
  cli_units_of (m, cs, s.n, 0, &units);
  if (w0o == Py_None || w1o == Py_None)
    cli_model_range (T, &par.omega_start, &par.omega_end);
  if (w0o != Py_None)
    par.omega_start = PyFloat_AsDouble (w0o);
  if (w1o != Py_None)
    par.omega_end = PyFloat_AsDouble (w1o);
  if (PyErr_Occurred ())
    goto out;
  if (!(par.omega_start > 0) || !(par.omega_end > par.omega_start)
      || !isfinite (par.omega_end))
    {
      PyErr_Format (isopy_error, "range: need finite 0 < W0 < W1 (got "
                    "%g:%g)", par.omega_start, par.omega_end);
      goto out;
    }
  if (ds == 0 && ds_max == 0)
    cli_system_scale (m, &par, NULL, NULL);
  else
    cli_system_samples (m, &par);
  d = frf_trace (m, &par, stab, file, &units, hconv, &run);
out:
  PyMem_Free (cs);
  iso_model_free (m);
  nsys_model_type_free (owned);
  isopy_custom_type_free (custom);
  isopy_settings_free (&s);
  return d;
}
