/* python/src/custom.c -- a model whose nonlinear force is a Python callable.
 *
 * Part of isocont (doc/python.md, "A custom force").  The oscillator is the
 * force-excited one of the Duffing model (doc/models.md) with its cubic
 * term replaced by the user's force:
 *
 *     x'' + 2 zeta x' + x + f(x, x') = F cos(Omega tau),
 *
 * A1 = |x1|.  The AFT evaluation calls f once per residual with the nt
 * samples of x and x' as numpy arrays (vectorised) and expects nt values.
 * With a jac callable returning (df/dx, df/dx') the analytic chain rule of
 * libcont is used (HB_JAC_LOCAL); without it libcont differentiates the
 * residual by finite differences (HB_JAC_NONE). */
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL isopy_ARRAY_API
#define NO_IMPORT_ARRAY
#include "isopy.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <numpy/arrayobject.h>

/* The type first, so the type pointer is the block. */
typedef struct
{
  iso_model_type T;
  PyObject *f, *jac; /* borrowed from the caller of frf */
  isopy_run *run;
} custom_type;

static const iso_param_info custom_params[] = {
  { "zeta", ISO_GROUP, "1", 0.01, "damping ratio" },
  { "F", ISO_GROUP, "1", 0.1, "force amplitude" },
};

static const char *const custom_pnames[] = { "Omega", "zeta", "F" };

static int
custom_resolve (size_t nset, const char *const names[], const double values[],
                double g[], double opt[], char *err, char *warn,
                size_t errlen)
{
  size_t i;
  (void) opt;
  g[0] = 0.01;
  g[1] = 0.1;
  warn[0] = '\0';
  for (i = 0; i < nset; i++)
    {
      if (strcmp (names[i], "zeta") == 0 || strcmp (names[i], "xi") == 0)
        g[0] = values[i];
      else if (strcmp (names[i], "F") == 0)
        g[1] = values[i];
      else
        {
          snprintf (err, errlen, "custom: unknown parameter '%s' (the "
                    "custom-force model has zeta and F)", names[i]);
          return ISO_EUNKNOWN;
        }
    }
  if (!(g[0] >= 0) || !isfinite (g[0]))
    {
      snprintf (err, errlen, "custom: damping ratio zeta must be >= 0 (got "
                "%g)", g[0]);
      return ISO_EPARAM;
    }
  if (!(g[1] >= 0) || !isfinite (g[1]))
    {
      snprintf (err, errlen, "custom: force amplitude F must be >= 0 (got "
                "%g)", g[1]);
      return ISO_EPARAM;
    }
  return CONT_OK;
}

/* M = 1, C = 2 zeta, K = 1. */
static int
custom_mck (size_t ndof, size_t np, const double p[], double M[], double C[],
            double K[], void *params)
{
  (void) ndof;
  (void) np;
  (void) params;
  M[0] = 1.0;
  C[0] = 2.0 * p[1];
  K[0] = 1.0;
  return 0;
}

static int
custom_excite (const hb_plan *hp, double omega, size_t np, const double p[],
               double Fex[], void *params)
{
  size_t ia = hb_plan_index (hp, 1, HB_COS, 0);
  (void) omega;
  (void) np;
  (void) params;
  if (ia == (size_t) -1)
    return -1;
  Fex[ia] = p[2];
  return 0;
}

/* Copies the values of the Python result res (nt of them, finite) into
 * out; what names it for the message.  0, or -1 with an exception. */
static int
custom_copy (PyObject *res, size_t nt, double out[], const char *what)
{
  PyArrayObject *a = (PyArrayObject *) PyArray_FROMANY (
      res, NPY_DOUBLE, 0, 1, NPY_ARRAY_CARRAY | NPY_ARRAY_FORCECAST);
  size_t j;
  const double *v;
  if (a == NULL)
    return -1;
  if ((size_t) PyArray_SIZE (a) != nt)
    {
      PyErr_Format (isopy_error, "custom force: %s returned %zd values, "
                    "expected one per AFT sample (%zu)", what,
                    (Py_ssize_t) PyArray_SIZE (a), nt);
      Py_DECREF (a);
      return -1;
    }
  v = PyArray_DATA (a);
  for (j = 0; j < nt; j++)
    {
      if (!isfinite (v[j]))
        {
          PyErr_Format (isopy_error, "custom force: %s returned a "
                        "non-finite value (%g) at sample %zu", what, v[j], j);
          Py_DECREF (a);
          return -1;
        }
      out[j] = v[j];
    }
  Py_DECREF (a);
  return 0;
}

/* f(x, x') at the nt samples (and its derivatives by jac when asked). */
static int
custom_force (size_t ndof, size_t nt, const double theta[], const double q[],
              const double qd[], size_t np, const double p[], double f[],
              double df_dq[], double df_dqd[], void *params)
{
  custom_type *C = params;
  PyGILState_STATE g;
  npy_intp dim = (npy_intp) nt;
  PyObject *x, *v, *res = NULL;
  int st = -1;
  (void) ndof;
  (void) theta;
  (void) np;
  (void) p;
  if (C->run->etype != NULL || C->run->interrupted)
    return -1;
  g = PyGILState_Ensure ();
  x = PyArray_SimpleNew (1, &dim, NPY_DOUBLE);
  v = PyArray_SimpleNew (1, &dim, NPY_DOUBLE);
  if (x != NULL && v != NULL)
    {
      memcpy (PyArray_DATA ((PyArrayObject *) x), q, nt * sizeof *q);
      memcpy (PyArray_DATA ((PyArrayObject *) v), qd, nt * sizeof *qd);
      res = PyObject_CallFunctionObjArgs (C->f, x, v, NULL);
      if (res != NULL && custom_copy (res, nt, f, "f(x, xdot)") == 0)
        st = 0;
      Py_XDECREF (res);
      if (st == 0 && df_dq != NULL && C->jac != NULL)
        {
          PyObject *a = NULL, *b = NULL;
          st = -1;
          res = PyObject_CallFunctionObjArgs (C->jac, x, v, NULL);
          if (res != NULL && PyArg_ParseTuple (res, "OO", &a, &b)
              && custom_copy (a, nt, df_dq, "jac: df/dx") == 0
              && custom_copy (b, nt, df_dqd, "jac: df/dxdot") == 0)
            st = 0;
          else if (res != NULL && !PyErr_Occurred ())
            PyErr_SetString (isopy_error, "custom force: jac must return "
                             "(df/dx, df/dxdot)");
          Py_XDECREF (res);
        }
    }
  Py_XDECREF (x);
  Py_XDECREF (v);
  if (st != 0 && PyErr_ExceptionMatches (PyExc_KeyboardInterrupt))
    {
      /* Ctrl-C while f ran: stop the run as the progress poll does */
      PyErr_Clear ();
      C->run->interrupted = 1;
    }
  else if (st != 0)
    isopy_run_keep_error (C->run);
  PyGILState_Release (g);
  return st;
}

static int
custom_system (const iso_model_type *T, const double g[], const double opt[],
               void *data, hb_system *sys)
{
  const custom_type *C = (const custom_type *) T;
  (void) g;
  (void) opt;
  (void) data;
  memset (sys, 0, sizeof *sys);
  sys->ndof = 1;
  sys->np = 3;
  sys->iomega = 0;
  sys->mck = custom_mck;
  sys->force = custom_force;
  sys->force_jac = C->jac != NULL ? HB_JAC_LOCAL : HB_JAC_NONE;
  sys->excite = custom_excite;
  sys->pnames = custom_pnames;
  sys->params = (void *) C;
  return CONT_OK;
}

static int
custom_output (const hb_plan *hp, const double X[], const double p[],
               const void *data, iso_output *out)
{
  (void) p;
  (void) data;
  return iso_output_force_excited (hp, X, out);
}

iso_model_type *
isopy_custom_type (PyObject *f, PyObject *jac, isopy_run *run)
{
  custom_type *C;
  if (!PyCallable_Check (f) || (jac != Py_None && !PyCallable_Check (jac)))
    {
      PyErr_SetString (PyExc_TypeError, "force and force_jac must be "
                       "callables f(x, xdot) (force_jac may be None)");
      return NULL;
    }
  C = PyMem_Calloc (1, sizeof *C);
  if (C == NULL)
    {
      PyErr_NoMemory ();
      return NULL;
    }
  C->T.name = "custom";
  C->T.doc = "x'' + 2 zeta x' + x + f(x, x') = F cos(Omega tau) with a "
             "Python force f; A1 = |x1|.";
  C->T.nparams = sizeof custom_params / sizeof custom_params[0];
  C->T.params = custom_params;
  C->T.ngroups = 2;
  C->T.default_flags = HB_ALL;
  C->T.resolve = custom_resolve;
  C->T.output = custom_output;
  C->T.system_t = custom_system;
  C->f = f;
  C->jac = jac != Py_None ? jac : NULL;
  C->run = run;
  return &C->T;
}

void
isopy_custom_type_free (iso_model_type *T)
{
  PyMem_Free (T);
}
