/* isolators/nsys/nsys_rattle.c -- the travel of every element over a
 * period: the least and largest relative displacement r_e, for checking
 * the rattle space of end stops and snubbers (doc/systems.md,
 * "Element travel").
 *
 * Part of isocont (libiso).  r_e(theta) = w_e . q(theta) + wb_e z(theta)
 * is sampled at max(NSYS_TRAVEL_SAMPLES, nt) phases; at the extreme
 * samples the parabola through the sample and its two neighbours gives
 * the refined value (error O(h^3) for a smooth extremum, exact at a
 * sample). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nsys.h"
#include "nsys_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NSYS_TRAVEL_SAMPLES 512

/* The extremum of the parabola through (-1, a), (0, b), (1, c), if
 * inside [-1, 1], else b. */
static double
parab (double a, double b, double c)
{
  double den = a - 2.0 * b + c, t;
  if (den == 0.0)
    return b;
  t = 0.5 * (a - c) / den;
  if (!(t >= -1.0 && t <= 1.0))
    return b;
  return b + 0.25 * (c - a) * t;
}

int
nsys_element_travel (const iso_model *m, const hb_plan *hp, const double X[],
                     double omega, double rmin[], double rmax[])
{
  const nsys *S = nsys_of_type (iso_model_type_of (m));
  const double *pm = iso_model_p (m);
  size_t ns, nd, ie, j, i;
  double *q, *r, *p;
  if (S == NULL || hp == NULL || X == NULL || pm == NULL || rmin == NULL
      || rmax == NULL || hb_plan_ndof (hp) != S->ndof)
    return CONT_EINVAL;
  nd = S->ndof;
  ns = hb_plan_nt (hp) > NSYS_TRAVEL_SAMPLES ? hb_plan_nt (hp)
                                             : NSYS_TRAVEL_SAMPLES;
  q = malloc ((nd * ns + ns * S->nelem + 1 + S->nparams) * sizeof *q);
  if (q == NULL)
    return CONT_ENOMEM;
  r = q + nd * ns;
  p = r + ns * S->nelem;
  memcpy (p, pm, (1 + S->nparams) * sizeof *p);
  p[0] = omega;
  for (j = 0; j < ns; j++)
    {
      double th = 2.0 * M_PI * (double) j / (double) ns, z, dz;
      hb_eval (hp, X, th, q + j * nd, NULL);
      nsys_base_motion (S, p, th, &z, &dz);
      for (ie = 0; ie < S->nelem; ie++)
        {
          const nsys_element *e = &S->elem[ie];
          double rr = e->wb * z;
          for (i = 0; i < nd; i++)
            rr += e->w[i] * q[j * nd + i];
          r[ie * ns + j] = rr;
        }
    }
  for (ie = 0; ie < S->nelem; ie++)
    {
      const double *re = r + ie * ns;
      size_t jmin = 0, jmax = 0;
      for (j = 1; j < ns; j++)
        {
          if (re[j] < re[jmin])
            jmin = j;
          if (re[j] > re[jmax])
            jmax = j;
        }
      rmin[ie] = parab (re[(jmin + ns - 1) % ns], re[jmin],
                        re[(jmin + 1) % ns]);
      rmax[ie] = parab (re[(jmax + ns - 1) % ns], re[jmax],
                        re[(jmax + 1) % ns]);
    }
  free (q);
  return CONT_OK;
}
