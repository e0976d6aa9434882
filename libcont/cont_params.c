/* libcont/cont_params.c -- default options and small shared helpers. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "cont_internal.h"

/* Defaults (AUTO-07p-like).  All tolerances live here, none in the code. */
cont_params
cont_params_default (void)
{
  cont_params p;
  p.ip = 0;
  p.ds = 0.02;
  p.ds_min = 1e-8;
  p.ds_max = 0.2;
  p.ds_corner = 1e-4;
  p.lambda_min = -HUGE_VAL;
  p.lambda_max = HUGE_VAL;
  p.epsabs_r = 1e-10;
  p.epsrel_x = 1e-10;
  p.eps_event = 1e-11;
  p.max_newton = 12;
  p.newton_target = 3;
  p.max_angle = 0.15;
  p.grow = 1.6;
  p.shrink = 0.5;
  p.max_points = 5000;
  p.max_fail = 60;
  p.fd_h = 1e-7;
  p.lambda_scale = 1.0;
  p.detect = CONT_DETECT_FOLD | CONT_DETECT_BRANCH | CONT_DETECT_STAB
             | CONT_DETECT_USER;
  p.stability = 0;
  p.stab_tol = 1e-7;
  p.max_event_iter = 60;
  /* generous work bounds: a step normally costs < 100 evaluations */
  p.max_evals = 10000000;
  p.max_step_evals = 20000;
  return p;
}

int
cont_set_error (char *buf, int status, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  vsnprintf (buf, CONT_ERRLEN, fmt, ap);
  va_end (ap);
  return status;
}

double
cont_norm_inf (size_t n, const double v[])
{
  double m = 0.0;
  size_t i;
  for (i = 0; i < n; i++)
    {
      double a = fabs (v[i]);
      if (!(a <= m))
        m = a; /* also propagates NaN */
    }
  return m;
}

int
cont_call_residual (const cont_model *m, const double x[], const double p[],
                    double r[])
{
  size_t i;
  int st = m->residual (m->n, x, m->np, p, r, m->params);
  if (st)
    return st;
  for (i = 0; i < m->n; i++)
    if (!isfinite (r[i]))
      return 1;
  return 0;
}
