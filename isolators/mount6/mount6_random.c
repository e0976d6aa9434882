/* isolators/mount6/mount6_random.c -- six-DOF mount: random vibration response to
 * a base acceleration PSD (breakpoint tables, log-log interpolation),
 * direct receptance on a grid refined around the modes (doc/models.md).
 * Part of isocont (libiso). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"

iso_mount_psd *
iso_mount_psd_alloc (size_t n)
{
  iso_mount_psd *p = calloc (1, sizeof *p);
  if (!p)
    return NULL;
  p->n = n;
  p->f = calloc (n ? n : 1, sizeof (double));
  p->s = calloc (n ? n : 1, sizeof (double));
  if (!p->f || !p->s)
    {
      iso_mount_psd_free (p);
      return NULL;
    }
  return p;
}

void
iso_mount_psd_free (iso_mount_psd *p)
{
  if (!p)
    return;
  free (p->f);
  free (p->s);
  free (p);
}

static int
psd_check (const iso_mount_psd *p, char *err, size_t errlen)
{
  size_t j;
  if (p->n < 2)
    {
      iso_mount_errf (err, errlen, "PSD needs at least two breakpoints "
                                   "(got %zu)", p->n);
      return ISO_EPARAM;
    }
  for (j = 0; j < p->n; j++)
    {
      if (!isfinite (p->f[j]) || !(p->f[j] > 0) || p->f[j] > 1e7)
        {
          iso_mount_errf (err, errlen, "PSD breakpoint %zu: frequency must "
                          "be > 0 and at most 1e7 Hz (got %g)", j + 1,
                          p->f[j]);
          return ISO_EPARAM;
        }
      if (!isfinite (p->s[j]) || !(p->s[j] > 0))
        {
          iso_mount_errf (err, errlen, "PSD breakpoint %zu: level must be "
                          "> 0 g^2/Hz for log-log interpolation (got %g)",
                          j + 1, p->s[j]);
          return ISO_EPARAM;
        }
      if (j > 0 && !(p->f[j] > p->f[j - 1]))
        {
          iso_mount_errf (err, errlen, "PSD breakpoint %zu: frequencies "
                          "must increase (%g after %g)", j + 1, p->f[j],
                          p->f[j - 1]);
          return ISO_EPARAM;
        }
    }
  return CONT_OK;
}

iso_mount_psd *
iso_mount_psd_parse (const char *spec, char *err, size_t errlen)
{
  size_t n = 1, j;
  const char *c;
  iso_mount_psd *p;
  if (!spec || !*spec)
    {
      iso_mount_errf (err, errlen, "empty PSD specification");
      return NULL;
    }
  for (c = spec; *c; c++)
    if (*c == ',')
      n++;
  p = iso_mount_psd_alloc (n);
  if (!p)
    {
      iso_mount_errf (err, errlen, "out of memory");
      return NULL;
    }
  c = spec;
  for (j = 0; j < n; j++)
    {
      char *end;
      errno = 0;
      p->f[j] = strtod (c, &end);
      if (end == c || *end != ':')
        {
          iso_mount_errf (err, errlen, "PSD breakpoint %zu: expected "
                          "FREQ:LEVEL in \"%s\"", j + 1, spec);
          iso_mount_psd_free (p);
          return NULL;
        }
      c = end + 1;
      p->s[j] = strtod (c, &end);
      if (end == c || (*end != ',' && *end != '\0'))
        {
          iso_mount_errf (err, errlen, "PSD breakpoint %zu: bad level in "
                          "\"%s\"", j + 1, spec);
          iso_mount_psd_free (p);
          return NULL;
        }
      c = *end ? end + 1 : end;
    }
  if (psd_check (p, err, errlen) != CONT_OK)
    {
      iso_mount_psd_free (p);
      return NULL;
    }
  return p;
}

iso_mount_psd *
iso_mount_psd_read (const char *path, char *err, size_t errlen)
{
  char line[512], *text = NULL;
  FILE *fp = iso_input_open (path, (size_t) 16 << 20, &text, err, errlen);
  size_t n = 0, cap = 16, lineno = 0;
  iso_mount_psd *p;
  if (!fp)
    return NULL;
  p = iso_mount_psd_alloc (cap);
  if (!p)
    {
      fclose (fp);
      free (text);
      iso_mount_errf (err, errlen, "out of memory");
      return NULL;
    }
  while (fgets (line, sizeof line, fp))
    {
      char *c = line, *end;
      double f, s;
      lineno++;
      while (*c == ' ' || *c == '\t')
        c++;
      if (*c == '#' || *c == '\n' || *c == '\r' || *c == '\0')
        continue;
      f = strtod (c, &end);
      if (end == c)
        goto bad;
      c = end;
      while (*c == ' ' || *c == '\t' || *c == ',' || *c == ':' || *c == ';')
        c++;
      s = strtod (c, &end);
      if (end == c)
        goto bad;
      if (n == cap)
        {
          double *nf = realloc (p->f, 2 * cap * sizeof (double));
          double *ns;
          if (!nf)
            goto oom;
          p->f = nf;
          ns = realloc (p->s, 2 * cap * sizeof (double));
          if (!ns)
            goto oom;
          p->s = ns;
          cap *= 2;
        }
      p->f[n] = f;
      p->s[n] = s;
      n++;
      continue;
    bad:
      iso_mount_errf (err, errlen, "%s:%zu: expected two numbers "
                      "\"FREQ_HZ LEVEL_G2_PER_HZ\"", path, lineno);
      fclose (fp);
      free (text);
      iso_mount_psd_free (p);
      return NULL;
    }
  fclose (fp);
  free (text);
  p->n = n;
  if (psd_check (p, err, errlen) != CONT_OK)
    {
      char tmp[256];
      snprintf (tmp, sizeof tmp, "%s", err ? err : "");
      iso_mount_errf (err, errlen, "%s: %s", path, tmp);
      iso_mount_psd_free (p);
      return NULL;
    }
  return p;
oom:
  fclose (fp);
  free (text);
  iso_mount_psd_free (p);
  iso_mount_errf (err, errlen, "out of memory");
  return NULL;
}

double
iso_mount_psd_eval (const iso_mount_psd *p, double f)
{
  size_t lo = 0, hi;
  double b;
  if (!p || p->n < 2 || !(f >= p->f[0]) || !(f <= p->f[p->n - 1]))
    return 0.0;
  hi = p->n - 1;
  while (hi - lo > 1)
    {
      size_t mid = (lo + hi) / 2;
      if (p->f[mid] <= f)
        lo = mid;
      else
        hi = mid;
    }
  /* S = S_lo (f/f_lo)^b in logarithms, so that neither the ratio of the
   * levels nor the power overflows for levels far apart (1e-310, 1) */
  b = (log (p->s[hi]) - log (p->s[lo])) / (log (p->f[hi]) - log (p->f[lo]));
  return exp (log (p->s[lo]) + b * (log (f) - log (p->f[lo])));
}

/* integral_{f_j}^{f_j+1} S_j (f/f_j)^b df
 *   = S_j f_j ((f_j+1/f_j)^(b+1) - 1) / (b + 1)
 *   = (S_j+1 f_j+1 - S_j f_j) / (b + 1),           b != -1
 *   = S_j f_j ln(f_j+1/f_j),                        b == -1
 * (the second form: no power that can overflow; expm1 of the first
 * where b is near -1) */
double
iso_mount_psd_grms (const iso_mount_psd *p)
{
  size_t j;
  double s = 0;
  if (!p || p->n < 2)
    return 0.0;
  for (j = 0; j + 1 < p->n; j++)
    {
      double lr = log (p->f[j + 1]) - log (p->f[j]);
      double b = (log (p->s[j + 1]) - log (p->s[j])) / lr;
      if (fabs (b + 1) < 1e-12)
        s += p->s[j] * p->f[j] * lr;
      else if (fabs ((b + 1) * lr) < 1) /* no cancellation near b = -1 */
        s += p->s[j] * p->f[j] * expm1 ((b + 1) * lr) / (b + 1);
      else
        s += (p->s[j + 1] * p->f[j + 1] - p->s[j] * p->f[j]) / (b + 1);
    }
  return sqrt (s);
}

iso_mount_grid_params
iso_mount_grid_default (void)
{
  iso_mount_grid_params gp;
  gp.per_decade = 200;
  gp.band = 10.0;
  gp.per_band = 40;
  return gp;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

int
iso_mount_grid (const iso_mount_modal *modal, const iso_mount_psd *psd,
                double f0, double f1, const iso_mount_grid_params *gp,
                double **fout, size_t *nf)
{
  iso_mount_grid_params g = gp ? *gp : iso_mount_grid_default ();
  size_t nlog, cap, n = 0, j, k;
  double *f;
  if (!fout || !nf || !(f0 > 0) || !(f1 > f0) || !isfinite (f1)
      || g.per_decade < 2 || g.per_band < 1 || !(g.band > 0))
    return CONT_EINVAL;
  nlog = (size_t) ceil ((double) g.per_decade * log10 (f1 / f0)) + 1;
  if (nlog < 2)
    nlog = 2;
  cap = nlog + (psd ? psd->n : 0) + 6 * (size_t) (2 * g.band * (double) g.per_band + 2);
  f = malloc (cap * sizeof (double));
  if (!f)
    return CONT_ENOMEM;
  for (j = 0; j < nlog; j++)
    f[n++] = f0 * pow (f1 / f0, (double) j / (double) (nlog - 1));
  f[nlog - 1] = f1;
  if (psd)
    for (j = 0; j < psd->n; j++)
      if (psd->f[j] > f0 && psd->f[j] < f1)
        f[n++] = psd->f[j];
  if (modal)
    for (k = 0; k < 6; k++)
      {
        double fn = modal->freq_hz[k];
        double bw = fn * (modal->eta[k] > 0.01 ? modal->eta[k] : 0.01);
        double h = bw / (double) g.per_band;
        size_t m = (size_t) (2 * g.band * (double) g.per_band), i;
        double a = fn - g.band * bw;
        if (!isfinite (fn) || fn <= 0)
          continue;
        for (i = 0; i <= m; i++)
          {
            double x = a + h * (double) i;
            if (x > f0 && x < f1)
              f[n++] = x;
          }
      }
  qsort (f, n, sizeof (double), cmp_double);
  /* unique (drop near-duplicates) */
  k = 0;
  for (j = 0; j < n; j++)
    if (k == 0 || f[j] - f[k - 1] > 1e-12 * f[j])
      f[k++] = f[j];
  *fout = f;
  *nf = k;
  return CONT_OK;
}

int
iso_mount_random (const iso_mount *m, int axis, const iso_mount_psd *psd,
                  const double f[], size_t nf, double psd_out[],
                  double grms[])
{
  size_t nloc, k, l;
  double *prev, *cur;
  int st = CONT_OK, a;
  if (!m || !psd || !f || nf < 2 || !grms || axis < 0 || axis > 2)
    return CONT_EINVAL;
  nloc = m->npts + 1;
  prev = malloc (2 * 3 * nloc * sizeof (double));
  if (!prev)
    return CONT_ENOMEM;
  cur = prev + 3 * nloc;
  for (l = 0; l < 3 * nloc; l++)
    grms[l] = 0.0;
  for (k = 0; k < nf; k++)
    {
      double Qr[6], Qi[6], s_in = iso_mount_psd_eval (psd, f[k]);
      st = iso_mount_transmissibility (m, axis, f[k], ISO_MOUNT_HYSTERETIC,
                                       NULL, Qr, Qi);
      if (st != CONT_OK)
        break;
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
            {
              double s = (dr[a] * dr[a] + di[a] * di[a]) * s_in;
              cur[3 * l + (size_t) a] = s;
              if (psd_out)
                psd_out[nf * (3 * l + (size_t) a) + k] = s;
              if (k > 0)
                grms[3 * l + (size_t) a]
                    += 0.5 * (s + prev[3 * l + (size_t) a]) * (f[k] - f[k - 1]);
            }
        }
      {
        double *t = prev;
        prev = cur;
        cur = t;
      }
    }
  for (l = 0; l < 3 * nloc; l++)
    grms[l] = sqrt (grms[l]);
  free (prev < cur ? prev : cur);
  return st;
}
