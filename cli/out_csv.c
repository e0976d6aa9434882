/* cli/out_csv.c -- CSV writer of FRF results. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "nsys.h"
#include "out.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

const char *
cli_point_label (const iso_frf_result *r, size_t i)
{
  size_t k;
  int ev = r->event[i];
  if (ev == CONT_EV_NONE)
    return "";
  if (ev == CONT_EV_USER)
    {
      for (k = 0; k < r->nmaxima; k++)
        if (r->maxima[k].index == i)
          return "peak";
      return "user";
    }
  return cont_event_name ((cont_event) ev);
}

const char *
cli_peak_where (int where, int type)
{
  switch (where)
    {
    case ISO_FRF_PEAK_MAXIMUM:
      return "maximum";
    case ISO_FRF_PEAK_RANGE_END:
      return "range end";
    case ISO_FRF_PEAK_BOUNDARY:
      return type == CONT_EV_NONE ? "stability boundary"
             : type == CONT_EV_FOLD ? "fold"
             : type == CONT_EV_STAB ? "stability change"
                                    : cont_event_name ((cont_event) type);
    default:
      return "grid";
    }
}

static void
coef_name (const hb_plan *hp, size_t idx, char *buf, size_t len)
{
  size_t ndof = hb_plan_ndof (hp), j, nh = hb_plan_nharm (hp);
  size_t blk = idx / ndof, dof = idx % ndof, off = 0;
  buf[0] = '\0';
  for (j = 0; j < nh; j++)
    {
      size_t k = hb_plan_harmonic (hp, j);
      size_t nb = (k == 0) ? 1 : 2;
      if (blk < off + nb)
        {
          const char *kind = (k == 0) ? "c" : (blk == off ? "a" : "b");
          if (ndof == 1)
            snprintf (buf, len, "%s%zu", kind, k);
          else
            snprintf (buf, len, "%s%zu_%zu", kind, k, dof);
          return;
        }
      off += nb;
    }
  snprintf (buf, len, "x%zu", idx);
}

int
cli_write_csv (const char *path, const iso_frf_result *r, const hb_plan *hp,
               int coeffs, char *err, size_t errlen)
{
  return cli_write_csv_dofs (path, r, hp, coeffs, NULL, err, errlen);
}

int
cli_write_csv_dofs (const char *path, const iso_frf_result *r,
                    const hb_plan *hp, int coeffs, const iso_model *m,
                    char *err, size_t errlen)
{
  return cli_write_csv_units (path, r, hp, coeffs, m, NULL, err, errlen);
}

/* The checks column of a point (written when a check failed on some
 * point of the trace): "ok", or the names of the run-time
 * checks that failed there joined by '+' (doc/methods.md, "Run-time
 * checks"). */
/* 1 if a check of some point failed (the column is then written). */
static int
checks_failed_somewhere (const iso_frf_result *r)
{
  size_t i;
  if (r->checks == NULL)
    return 0;
  for (i = 0; i < r->npoints; i++)
    if (r->checks[i] != 0)
      return 1;
  return 0;
}

static void
checks_cell (FILE *fp, unsigned bits)
{
  int b, first = 1;
  fputc (',', fp);
  if (bits == 0)
    {
      fputs ("ok", fp);
      return;
    }
  for (b = 0; b < ISO_FRF_NCHECKS; b++)
    if (bits & (1u << b))
      {
        fprintf (fp, "%s%s", first ? "" : "+", iso_frf_check_name (1 << b));
        first = 0;
      }
}

int
cli_write_csv_units (const char *path, const iso_frf_result *r,
                     const hb_plan *hp, int coeffs, const iso_model *m,
                     const cli_units *u, char *err, size_t errlen)
{
  return cli_write_csv_mult (path, r, hp, coeffs, m, u, 0, NULL, NULL, err,
                             errlen);
}

int
cli_write_csv_mult (const char *path, const iso_frf_result *r,
                    const hb_plan *hp, int coeffs, const iso_model *m,
                    const cli_units *u, size_t nmu, const double *mu_re,
                    const double *mu_im, char *err, size_t errlen)
{
  int xm = u != NULL && u->on && isfinite (u->x_scale), checks_col;
  FILE *fp;
  cli_atomic a;
  size_t i, j, ndof = 0;
  char name[64];
  const nsys *S = m ? nsys_of_type (iso_model_type_of (m)) : NULL;
  double *amp = NULL, *ph = NULL;
  if (S != NULL && r->X != NULL && hp != NULL)
    {
      ndof = S->ndof;
      amp = malloc (2 * ndof * sizeof (double));
      if (amp == NULL)
        {
          snprintf (err, errlen, "out of memory");
          return -1;
        }
      ph = amp + ndof;
    }
  fp = cli_open_atomic (path, &a, err, errlen);
  if (fp == NULL)
    {
      free (amp);
      return -1;
    }
  coeffs = coeffs && r->X != NULL && hp != NULL;
  checks_col = checks_failed_somewhere (r);
  fprintf (fp, "Omega,A1,phase_deg,xmax,stable,event");
  for (j = 0; j < ndof; j++)
    fprintf (fp, ",A1_%s,phase_%s", S->dof_names[j], S->dof_names[j]);
  if (coeffs)
    for (j = 0; j < r->ncoef; j++)
      {
        coef_name (hp, j, name, sizeof name);
        fprintf (fp, ",%s", name);
      }
  if (u != NULL && u->on)
    fprintf (fp, ",omega_rad_s,f_Hz%s", xm ? ",x_m" : "");
  if (r->segment != NULL)
    fprintf (fp, ",segment"); /* parts of a covering trace, from 0 */
  for (j = 0; mu_re != NULL && j < nmu; j++)
    fprintf (fp, ",mu%zu_re,mu%zu_im", j + 1, j + 1);
  if (checks_col)
    fprintf (fp, ",checks"); /* the run-time checks failed, or ok */
  fputc ('\n', fp);
  for (i = 0; i < r->npoints; i++)
    {
      fprintf (fp, "%.12g,%.12g,%.10g,%.12g,%d,%s", r->omega[i], r->A1[i],
               r->phase_deg[i], r->xmax[i], r->stable[i],
               cli_point_label (r, i));
      if (ndof > 0)
        {
          if (nsys_dof_amplitudes_at (m, hp, r->X + i * r->ncoef, r->omega[i],
                                      amp, ph)
              != CONT_OK)
            for (j = 0; j < ndof; j++)
              amp[j] = ph[j] = NAN;
          for (j = 0; j < ndof; j++)
            fprintf (fp, ",%.12g,%.10g", amp[j], ph[j]);
        }
      if (coeffs)
        for (j = 0; j < r->ncoef; j++)
          fprintf (fp, ",%.12g", r->X[i * r->ncoef + j]);
      if (u != NULL && u->on)
        fprintf (fp, ",%.12g,%.12g", r->omega[i] * u->w_scale,
                 r->omega[i] * u->w_scale / (2 * M_PI));
      if (xm)
        fprintf (fp, ",%.12g", r->A1[i] * u->x_scale);
      if (r->segment != NULL)
        fprintf (fp, ",%d", r->segment[i]);
      for (j = 0; mu_re != NULL && j < nmu; j++)
        fprintf (fp, ",%.12g,%.12g", mu_re[i * nmu + j], mu_im[i * nmu + j]);
      if (checks_col)
        checks_cell (fp, r->checks[i]);
      fputc ('\n', fp);
    }
  free (amp);
  if (cli_commit_atomic (&a, 1) != 0)
    {
      snprintf (err, errlen, "%s", a.err);
      return -1;
    }
  return 0;
}
