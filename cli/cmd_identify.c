/* cli/cmd_identify.c -- "isocont identify rubber": elastomer properties
 * from measured t, y, F records (doc/methods.md; equations in
 * isolators/analysis/rubber_identify.h).
 *
 * Part of isocont.  CSV input, one or more files (--csv, repeatable):
 * rows "t,y,F" (s, mm, N) or "test,t,y,F"; separators comma, semicolon,
 * tab or blanks; lines that do not start with a number (headers) are
 * skipped; a blank or '#' line, a change of the test column, or a new
 * file ends a test.  Output on stdout: per-test results, the fits with
 * standard errors, the residuals, and the --set options for
 * "isocont frf rubber". */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "cli.h"
#include "out.h"
#include "iso.h"
#include "rubber_identify.h"

static const char usage_text[] =
"usage: isocont identify rubber --csv FILE [--csv FILE ...] [options]\n"
"\n"
"Computes k_stc, k_dyn, h_h and eta of each test from its t, y, F record\n"
"(thesis eqs. 4-24..4-32) and fits k_dyn = A ln U + B and a polynomial\n"
"eta(U) by weighted least squares (U: relative displacement amplitude).\n"
"\n"
"  --csv FILE          rows t,y,F (s, mm, N) or test,t,y,F; blank or '#'\n"
"                      lines separate tests (repeatable)\n"
"  --a MM              elastomer length at the equilibrium (default 47.5)\n"
"  --L0 MM             free length (default 50)\n"
"  --eta-degree N      degree of the eta polynomial, 0..4 (default 4, or\n"
"                      fewer when there are few tests)\n"
"  --harmonics N       harmonics of 2 omega in the per-test fits (default 4)\n";

typedef struct
{
  size_t n, cap;
  double *t, *y, *F;
  char src[96];
} id_rec;

typedef struct
{
  id_rec *r;
  size_t n, cap;
} id_set;

static void
set_free (id_set *s)
{
  size_t i;
  for (i = 0; i < s->n; i++)
    {
      free (s->r[i].t);
      free (s->r[i].y);
      free (s->r[i].F);
    }
  free (s->r);
  memset (s, 0, sizeof *s);
}

/* Starts a new (empty) record unless the last one is empty. */
static id_rec *
set_new (id_set *s, const char *src)
{
  if (s->n > 0 && s->r[s->n - 1].n == 0)
    return &s->r[s->n - 1];
  if (s->n == s->cap)
    {
      size_t c = s->cap ? 2 * s->cap : 8;
      id_rec *nr = realloc (s->r, c * sizeof *nr);
      if (!nr)
        return NULL;
      s->r = nr;
      s->cap = c;
    }
  memset (&s->r[s->n], 0, sizeof s->r[s->n]);
  snprintf (s->r[s->n].src, sizeof s->r[s->n].src, "%s", src);
  return &s->r[s->n++];
}

static int
rec_push (id_rec *r, double t, double y, double F)
{
  if (r->n == r->cap)
    {
      size_t c = r->cap ? 2 * r->cap : 1024;
      double *a = realloc (r->t, c * sizeof *a), *b, *d;
      if (!a)
        return -1;
      r->t = a;
      if (!(b = realloc (r->y, c * sizeof *b)))
        return -1;
      r->y = b;
      if (!(d = realloc (r->F, c * sizeof *d)))
        return -1;
      r->F = d;
      r->cap = c;
    }
  r->t[r->n] = t;
  r->y[r->n] = y;
  r->F[r->n] = F;
  r->n++;
  return 0;
}

/* Reads one CSV file into tests.  Returns 0 or CLI_EUSAGE (unreadable
 * or bad input, message printed). */
static int
read_csv (const char *path, id_set *s)
{
  char line[1024], src[96], *text = NULL, msg[512];
  FILE *fp = iso_input_open (path, 0, &text, msg, sizeof msg);
  id_rec *r;
  double last_id = NAN;
  size_t lineno = 0, k = 1;
  if (!fp)
    {
      fprintf (stderr, "isocont identify: %s\n", msg);
      return CLI_EUSAGE;
    }
  snprintf (src, sizeof src, "%s#%zu", path, k);
  r = set_new (s, src);
  while (r && fgets (line, sizeof line, fp))
    {
      double v[5];
      int nv = 0;
      char *p = line, *end;
      lineno++;
      while (isspace ((unsigned char) *p))
        p++;
      if (*p == '\0' || *p == '#')
        {
          if (r->n > 0)
            {
              snprintf (src, sizeof src, "%s#%zu", path, ++k);
              r = set_new (s, src);
            }
          continue;
        }
      if (!(isdigit ((unsigned char) *p) || *p == '-' || *p == '+'
            || *p == '.'))
        continue; /* header */
      while (nv < 5 && *p)
        {
          errno = 0;
          v[nv] = strtod (p, &end);
          if (end == p)
            break;
          nv++;
          p = end;
          while (*p && (isspace ((unsigned char) *p) || *p == ','
                        || *p == ';'))
            p++;
        }
      if (nv != 3 && nv != 4)
        {
          fprintf (stderr, "isocont identify: %s:%zu: expected t,y,F or "
                           "test,t,y,F\n", path, lineno);
          fclose (fp);
          free (text);
          return CLI_EUSAGE;
        }
      if (nv == 4)
        {
          if (r->n > 0 && v[0] != last_id)
            {
              snprintf (src, sizeof src, "%s#%zu", path, ++k);
              r = set_new (s, src);
              if (!r)
                break;
            }
          last_id = v[0];
          v[0] = v[1];
          v[1] = v[2];
          v[2] = v[3];
        }
      if (rec_push (r, v[0], v[1], v[2]) != 0)
        r = NULL;
    }
  fclose (fp);
  free (text);
  if (!r)
    {
      fprintf (stderr, "isocont identify: out of memory\n");
      return CLI_EIO;
    }
  if (s->n > 0 && s->r[s->n - 1].n == 0)
    s->n--; /* drop a trailing empty record (keeps its buffers: none) */
  return 0;
}

static void
identify_usage (FILE *fp)
{
  fputs (usage_text, fp);
}

/* --csv FILE (repeatable): its tests appended to the set */
typedef struct
{
  id_set *set;
  int *ncsv;
} id_csv;

static int
opt_csv (const cli_args *A, const cli_opt *o, const char *v, const char *word)
{
  id_csv *c = o->dst;
  int st = read_csv (v, c->set);
  (void) A, (void) word;
  if (st == 0)
    (*c->ncsv)++;
  return st;
}

int
cli_identify (int argc, char **argv)
{
  id_set set = { NULL, 0, 0 };
  iso_rubber_test *tests = NULL;
  iso_rubber_fit fit;
  iso_rubber_id *w = NULL;
  double a = 47.5, L0 = 50.0, Umax = 0.0;
  size_t nharm = 4, deg = 4, nmax = 0, i, j;
  int ret = CLI_OK, st, have_deg = 0, ncsv = 0;
  const char *model = NULL;

  {
    id_csv csv = { &set, &ncsv };
    const cli_opt opt[] = {
      { "--csv", NULL, 0, opt_csv, &csv, NULL, 0, 0, NULL, NULL },
      { "--a", NULL, 0, cli_opt_positive, &a, NULL, 0, 0, NULL, NULL },
      { "--L0", NULL, 0, cli_opt_positive, &L0, NULL, 0, 0, NULL, NULL },
      { "--eta-degree", NULL, 0, cli_opt_size, &deg, NULL, 0, 4, NULL,
        &have_deg },
      { "--harmonics", NULL, 0, cli_opt_size, &nharm, NULL, 1, 16, NULL,
        NULL }
    };
    const cli_args A = { "identify", identify_usage, opt,
                         sizeof opt / sizeof opt[0], &model, 1, NULL,
                         CLI_ARGS_DASH,
                         NULL, NULL };
    st = cli_args_parse (&A, argc, argv);
    if (st == CLI_ARGS_HELP)
      {
        set_free (&set);
        return CLI_OK;
      }
    if (st != CLI_OK)
      {
        ret = st;
        goto out;
      }
  }
  if (!model || strcmp (model, "rubber") != 0 || ncsv == 0)
    {
      fprintf (stderr, "%s", model && strcmp (model, "rubber") != 0
                                 ? "isocont identify: only the 'rubber' "
                                   "model can be identified\n"
                                 : usage_text);
      ret = CLI_EUSAGE;
      goto out;
    }
  if (!(L0 > a))
    {
      fprintf (stderr, "isocont identify: need L0 > a (compressed), got "
                       "L0 = %g mm, a = %g mm\n", L0, a);
      ret = CLI_EUSAGE;
      goto out;
    }
  if (set.n < 2)
    {
      fprintf (stderr, "isocont identify: %zu test(s) found; the fits need "
                       "at least 2\n", set.n);
      ret = CLI_EUSAGE;
      goto out;
    }
  if (!have_deg && deg + 2 > set.n)
    deg = set.n >= 3 ? set.n - 2 : 0;
  for (i = 0; i < set.n; i++)
    if (set.r[i].n > nmax)
      nmax = set.r[i].n;
  if (nmax < set.n)
    nmax = set.n;
  if (nmax < 2 * (1 + 2 * nharm) + 2)
    nmax = 2 * (1 + 2 * nharm) + 2;
  w = iso_rubber_id_alloc (nmax, nharm, &st);
  tests = calloc (set.n, sizeof *tests);
  if (!w || !tests)
    {
      fprintf (stderr, "isocont identify: out of memory\n");
      ret = CLI_EIO;
      goto out;
    }
  printf ("# isocont identify rubber: %zu tests, a = %g mm, L0 = %g mm, "
          "%zu harmonics of 2 omega\n", set.n, a, L0, nharm);
  printf ("# test,source,samples,f_Hz,U_mm,Y0_mm,Y2_mm,F0_N,F2c_N,F2s_N,"
          "kstc_Nmm,kdyn_Nmm,hh_Nmm,eta,s_kdyn,s_eta,rms_y_mm,rms_F_N\n");
  for (i = 0; i < set.n; i++)
    {
      iso_rubber_test *T = &tests[i];
      st = iso_rubber_id_test (w, set.r[i].n, set.r[i].t, set.r[i].y,
                               set.r[i].F, a, L0, T);
      if (st != CONT_OK)
        {
          fprintf (stderr, "isocont identify: test %zu (%s, %zu samples): "
                           "%s (need increasing t, finite values and at "
                           "least two periods of y)\n", i + 1, set.r[i].src,
                   set.r[i].n, iso_strerror (st));
          ret = CLI_ENUMERIC;
          goto out;
        }
      if (T->U > Umax)
        Umax = T->U;
      printf ("%zu,%s,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
              "%.6g,%.6g,%.3g,%.3g,%.3g,%.3g\n", i + 1, set.r[i].src,
              T->nsamples, T->freq, T->U, T->Y0, T->Y2, T->F0, T->F2c, T->F2s,
              T->k_stc, T->k_dyn, T->h_h, T->eta, T->sk_dyn, T->seta,
              T->rms_y, T->rms_F);
    }
  st = iso_rubber_id_fit (w, set.n, tests, deg, &fit);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont identify: fit failed: %s\n",
               iso_strerror (st));
      ret = CLI_ENUMERIC;
      goto out;
    }
  printf ("\n# fit: k_dyn = A ln(U/mm) + B  [N/mm]\n");
  printf ("A = %.6g +- %.2g\nB = %.6g +- %.2g\n", fit.A, fit.sA, fit.B,
          fit.sB);
  printf ("# rms residual %.3g N/mm, reduced chi^2 %.3g\n", fit.rms_kdyn,
          fit.chi2_kdyn);
  printf ("\n# fit: eta = sum_i e_i U^i, degree %zu\n", fit.eta_deg);
  for (j = 0; j <= fit.eta_deg; j++)
    printf ("e%zu = %.6g +- %.2g\n", j, fit.eta[j], fit.seta[j]);
  printf ("# rms residual %.3g, reduced chi^2 %.3g\n", fit.rms_eta,
          fit.chi2_eta);
  printf ("\n# k_stc = %.6g N/mm (sample sd %.3g over tests)\n", fit.k_stc,
          fit.sk_stc);
  printf ("\n# residuals: test,U_mm,kdyn,kdyn_fit,kdyn_resid,eta,eta_fit,"
          "eta_resid\n");
  for (i = 0; i < set.n; i++)
    {
      double kf = fit.A * log (tests[i].U) + fit.B, ef = 0.0;
      for (j = fit.eta_deg + 1; j-- > 0;)
        ef = ef * tests[i].U + fit.eta[j];
      printf ("%zu,%.6g,%.6g,%.6g,%.3g,%.6g,%.6g,%.3g\n", i + 1, tests[i].U,
              tests[i].k_dyn, kf, tests[i].k_dyn - kf, tests[i].eta, ef,
              tests[i].eta - ef);
    }
  printf ("\n# for isocont frf rubber (fits valid for U <= %.3g mm):\n",
          Umax);
  printf ("--set kstc=%.6g --set a=%.6g --set L0=%.6g --set kdyn_A=%.6g "
          "--set kdyn_B=%.6g", 1000.0 * fit.k_stc, a / 1000.0, L0 / 1000.0,
          fit.A, fit.B);
  for (j = 0; j <= 4; j++)
    printf (" --set eta%zu=%.6g", j, j <= fit.eta_deg ? fit.eta[j] : 0.0);
  printf (" --set U_fit=%.4g\n", Umax);
out:
  iso_rubber_id_free (w);
  free (tests);
  set_free (&set);
  return ret;
}
