/* tests/chain_fixture.h -- the chain of examples/systems/chain.py as an
 * nsys system, shared by the stability tests and bench/bench_stab: n unit
 * masses, unit springs, a cubic link k3 (x_i - x_{i-1})^3 each, modal
 * damping ratio 0.01 (1 % per mode), F cos on x_n, the odd harmonic set,
 * the range from half to twice the lowest natural frequency.
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifndef ISOCONT_TESTS_CHAIN_FIXTURE_H
#define ISOCONT_TESTS_CHAIN_FIXTURE_H

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "nsys.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static nsys *
make_chain (size_t n, double k3, double F)
{
  nsys *S = nsys_alloc (n, n, 1, 2);
  size_t i, j, r, c;
  if (S == NULL)
    return NULL;
  for (i = 0; i < n; i++)
    snprintf (S->dof_names[i], sizeof S->dof_names[i], "x%zu", i + 1);
  strcpy (S->param_names[0], "k3");
  S->param_def[0] = k3;
  strcpy (S->param_names[1], "F");
  S->param_def[1] = F;
  for (i = 0; i < n; i++)
    {
      S->M[i * n + i] = 1.0;
      S->K[i * n + i] = i + 1 < n ? 2.0 : 1.0;
      if (i > 0)
        S->K[i * n + i - 1] = S->K[(i - 1) * n + i] = -1.0;
    }
  for (j = 1; j <= n; j++)
    {
      double a = (2.0 * j - 1.0) * M_PI / (2.0 * n + 1.0);
      double w = 2.0 * sin (a / 2.0), nrm = 0.0;
      for (i = 0; i < n; i++)
        nrm += sin (a * (i + 1.0)) * sin (a * (i + 1.0));
      for (r = 0; r < n; r++)
        for (c = 0; c < n; c++)
          S->C[r * n + c] += 0.02 * w * sin (a * (r + 1.0))
                             * sin (a * (c + 1.0)) / nrm;
    }
  for (i = 0; i < n; i++)
    {
      nsys_element *e = &S->elem[i];
      snprintf (e->name, sizeof e->name, "link%zu", i + 1);
      e->kind = NSYS_POLY_SPRING;
      e->w[i] = 1.0;
      if (i > 0)
        e->w[i - 1] = -1.0;
      if (nsys_element_poly (e, 1) != CONT_OK)
        {
          nsys_free (S);
          return NULL;
        }
      e->powers[0] = 3;
      e->coef[0].ip = 0;
    }
  S->force[0].dof = n - 1;
  S->force[0].amp.ip = 1;
  S->force[0].form = NSYS_COS;
  S->w_out[n - 1] = 1.0;
  snprintf (S->out_name, sizeof S->out_name, "x%zu", n);
  S->harmonics = HB_ODD;
  S->range[0] = 0.5 * 2.0 * sin (M_PI / (2.0 * (2.0 * n + 1.0)));
  S->range[1] = 4.0 * S->range[0];
  return S;
}

#endif /* ISOCONT_TESTS_CHAIN_FIXTURE_H */
