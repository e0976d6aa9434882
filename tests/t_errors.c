/* tests/t_errors.c -- the error contract (doc/errors.md): provokes every
 * status code of libcont (cont_*), the isolator layer (iso_*), libopt
 * (opt_*) and every exit code of the isocont tool, and checks that each
 * comes with its documented meaning (its own text from opt_strerror, the
 * top strerror that knows the codes of all three libraries; a non-empty
 * message where one is promised).  Codes that no public call can produce
 * on purpose (CONT_ELAPACK: an illegal LAPACK argument, i.e. a bug) are
 * TAP SKIPs with the reason.
 *
 * The tool is $ISOCONT, else ./cli/isocont (run from the build dir). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "iso.h"
#include "iso_frf.h"
#include "opt.h"
#include "tap.h"

/* ---- tiny continuation models -------------------------------------- */

/* R = x - lambda (the line x = lambda), or a failing/NaN variant. */
enum
{
  M_LINE,
  M_FAIL,      /* residual returns -1 (fatal)            */
  M_NOROOT,    /* x^2 + 1 (no real root)                 */
  M_FLAT,      /* R = lambda - 2 (dR/dx = 0: singular)   */
  M_NAN        /* R = NaN                                */
};

static int
resid (size_t n, const double x[], size_t np, const double p[], double r[],
       void *params)
{
  int kind = *(const int *) params;
  (void) n;
  (void) np;
  switch (kind)
    {
    case M_FAIL:
      return -1;
    case M_NOROOT:
      r[0] = x[0] * x[0] + 1.0;
      return 0;
    case M_FLAT:
      r[0] = p[0] - 2.0;
      return 0;
    case M_NAN:
      r[0] = NAN;
      return 0;
    default:
      r[0] = x[0] - p[0];
      return 0;
    }
}

/* User event g = lambda - 0.5. */
static int
user (size_t n, const double x[], size_t np, const double p[],
      const double t[], double *g, void *params)
{
  (void) n;
  (void) x;
  (void) np;
  (void) t;
  (void) params;
  *g = p[0] - 0.5;
  return 0;
}

static cont_model
line_model (int *kind)
{
  cont_model m;
  memset (&m, 0, sizeof m);
  m.n = 1;
  m.np = 1;
  m.residual = resid;
  m.user = user;
  m.params = kind;
  return m;
}

static int
stop_now (size_t npoints, double omega, double A1, void *data)
{
  (void) omega;
  (void) A1;
  (void) data;
  return npoints >= 3;
}

static int
run (const char *cmd)
{
  int st = system (cmd);
  return (st != -1 && WIFEXITED (st)) ? WEXITSTATUS (st) : -1;
}

static void
check_code (int got, int want, const char *what)
{
  if (!tap_ok (got == want, "%s: %d (%s)", what, want, opt_strerror (want)))
    tap_diag ("got %d (%s)", got, opt_strerror (got));
}

/* ---- every status code of the three libraries ---------------------- */

/* All codes of cont.h, iso.h and opt.h, with the library whose strerror
 * first knows them (0 libcont, 1 libiso, 2 libopt). */
static const struct
{
  int code, lib;
  const char *name;
} codes[] = {
  { CONT_OK, 0, "CONT_OK" },           { CONT_POINT, 0, "CONT_POINT" },
  { CONT_DONE, 0, "CONT_DONE" },       { CONT_EVENT, 0, "CONT_EVENT" },
  { CONT_EINVAL, 0, "CONT_EINVAL" },   { CONT_ENOMEM, 0, "CONT_ENOMEM" },
  { CONT_EMODEL, 0, "CONT_EMODEL" },   { CONT_ENOCONV, 0, "CONT_ENOCONV" },
  { CONT_ESING, 0, "CONT_ESING" },     { CONT_ESTOPPED, 0, "CONT_ESTOPPED" },
  { CONT_ELAPACK, 0, "CONT_ELAPACK" }, { CONT_ENOTSUP, 0, "CONT_ENOTSUP" },
  { CONT_EGSL, 0, "CONT_EGSL" },       { CONT_ENAN, 0, "CONT_ENAN" },
  { CONT_EMAXITER, 0, "CONT_EMAXITER" },
  { ISO_EPARAM, 1, "ISO_EPARAM" },     { ISO_EUNKNOWN, 1, "ISO_EUNKNOWN" },
  { OPT_ESPEC, 2, "OPT_ESPEC" },       { OPT_EEVAL, 2, "OPT_EEVAL" },
  { OPT_ENLOPT, 2, "OPT_ENLOPT" }
};
#define NCODES (sizeof codes / sizeof codes[0])

/* Every code has its own text from the strerror of its library and of
 * every library above it (the same text), "unknown status" from those
 * below; the codes are distinct; no other value in -1000..1000 has a
 * text (so this table is complete for opt_strerror). */
static void
check_code_table (void)
{
  const char *unknown = opt_strerror (-9999);
  size_t i, j, nbad = 0, ndup = 0, nsame = 0, ntext = 0;
  int v;
  for (i = 0; i < NCODES; i++)
    {
      const char *t = opt_strerror (codes[i].code);
      const char *ti = iso_strerror (codes[i].code);
      const char *tc = cont_strerror (codes[i].code);
      if (t == NULL || t[0] == '\0' || strcmp (t, unknown) == 0
          || strcmp (t, "unknown") == 0)
        nbad++, tap_diag ("%s (%d): generic text '%s'", codes[i].name,
                          codes[i].code, t ? t : "(null)");
      if ((codes[i].lib <= 1 && strcmp (ti, t) != 0)
          || (codes[i].lib == 1 && strcmp (tc, unknown) != 0)
          || (codes[i].lib == 0 && strcmp (tc, t) != 0)
          || (codes[i].lib == 2 && strcmp (ti, unknown) != 0))
        nbad++, tap_diag ("%s (%d): texts of the levels disagree: cont '%s'"
                          ", iso '%s', opt '%s'", codes[i].name,
                          codes[i].code, tc, ti, t);
      for (j = 0; j < i; j++)
        {
          if (codes[j].code == codes[i].code)
            ndup++, tap_diag ("%s and %s share the value %d", codes[j].name,
                              codes[i].name, codes[i].code);
          if (strcmp (opt_strerror (codes[j].code), t) == 0)
            nsame++, tap_diag ("%s and %s share the text '%s'",
                               codes[j].name, codes[i].name, t);
        }
    }
  tap_ok (strcmp (unknown, "unknown status") == 0
              && strcmp (iso_strerror (-9999), unknown) == 0
              && strcmp (cont_strerror (-9999), unknown) == 0,
          "a value that is no code: '%s' at every level", unknown);
  tap_ok (nbad == 0, "all %zu codes of libcont, libiso and libopt have a "
          "real text from opt_strerror, the same from iso_strerror and "
          "cont_strerror where they know the code", (size_t) NCODES);
  tap_ok (ndup == 0, "the %zu codes are distinct", (size_t) NCODES);
  tap_ok (nsame == 0, "the %zu texts are distinct", (size_t) NCODES);
  for (v = -1000; v <= 1000; v++)
    if (strcmp (opt_strerror (v), unknown) != 0)
      ntext++;
  tap_ok (ntext == NCODES, "opt_strerror knows exactly these %zu codes in "
          "-1000..1000 (%zu have a text)", (size_t) NCODES, ntext);
  nbad = 0;
  for (i = 0; i < NCODES; i++)
    if (codes[i].code < 0)
      {
        int lo = codes[i].lib == 0 ? -100 : codes[i].lib == 1 ? -200 : -300;
        int hi = codes[i].lib == 0 ? 100 : codes[i].lib == 1 ? -101 : -201;
        if (codes[i].code < lo || codes[i].code > hi)
          tap_diag ("%s (%d) outside its library's range", codes[i].name,
                    codes[i].code), nbad++;
      }
  tap_ok (nbad == 0, "each error code lies in its library's range "
          "(libcont > -100, libiso -101..-200, libopt -201..-300)");
}

int
main (void)
{
  int kind = M_LINE, st, seen_point = 0, seen_event = 0, seen_done = 0;
  cont_model cm = line_model (&kind);
  cont_params cp = cont_params_default ();
  cont_stepper *s;
  double x[1] = { 0.0 }, p[1] = { 0.0 };
  const char *tool = getenv ("ISOCONT") ? getenv ("ISOCONT")
                                        : "./cli/isocont";
  char cmd[1024];
  size_t i;
  check_code_table ();

  /* Every code has its own cont_strerror text. */
  {
    const int cont_codes[] = { CONT_OK, CONT_POINT, CONT_DONE, CONT_EVENT,
                          CONT_EINVAL, CONT_ENOMEM, CONT_EMODEL,
                          CONT_ENOCONV, CONT_ESING, CONT_ESTOPPED,
                          CONT_ELAPACK, CONT_ENOTSUP, CONT_EGSL, CONT_ENAN,
                          CONT_EMAXITER };
    size_t j, n = sizeof cont_codes / sizeof cont_codes[0], dup = 0;
    for (i = 0; i < n; i++)
      for (j = 0; j < i; j++)
        if (strcmp (cont_strerror (cont_codes[i]),
                    cont_strerror (cont_codes[j])) == 0
            || strcmp (cont_strerror (cont_codes[i]), "unknown status") == 0)
          dup++;
    tap_ok (dup == 0, "cont_strerror: %zu codes, distinct texts", n);
    tap_ok (strcmp (cont_strerror (12345), "unknown status") == 0,
            "cont_strerror: an unknown code says so");
  }

  /* CONT_OK, CONT_POINT, CONT_EVENT, CONT_DONE: x = lambda from 0 to 1
   * with a user event at 0.5. */
  cp.lambda_min = -1;
  cp.lambda_max = 1;
  cp.ds = 0.1;
  cp.ds_max = 0.1;
  cp.detect = CONT_DETECT_USER;
  s = cont_stepper_alloc (&cm, &cp, &st);
  check_code (st == CONT_OK && s != NULL ? CONT_OK : st, CONT_OK,
              "cont_stepper_alloc on a valid model");
  st = cont_stepper_init (s, x, p, +1);
  check_code (st, CONT_OK, "cont_stepper_init");
  for (i = 0; i < 1000; i++)
    {
      st = cont_step (s);
      seen_point |= st == CONT_POINT;
      seen_event |= st == CONT_EVENT;
      if (st != CONT_POINT && st != CONT_EVENT)
        break;
    }
  seen_done = st == CONT_DONE;
  tap_ok (seen_point, "cont_step: CONT_POINT (%d) for regular points",
          CONT_POINT);
  tap_ok (seen_event, "cont_step: CONT_EVENT (%d) at the user zero",
          CONT_EVENT);
  tap_ok (seen_done, "cont_step: CONT_DONE (%d) beyond lambda_max",
          CONT_DONE);
  cont_stepper_free (s);

  /* CONT_EINVAL */
  {
    cont_params bad = cont_params_default ();
    bad.ds_min = -1;
    s = cont_stepper_alloc (&cm, &bad, &st);
    check_code (s == NULL ? st : CONT_OK, CONT_EINVAL,
                "cont_stepper_alloc with ds_min < 0");
    cont_stepper_free (s);
  }
  /* CONT_EMODEL */
  kind = M_FAIL;
  x[0] = 0;
  check_code (cont_newton (&cm, &cp, x, p), CONT_EMODEL,
              "cont_newton, residual returns -1");
  /* CONT_ENOCONV */
  kind = M_NOROOT;
  x[0] = 1;
  check_code (cont_newton (&cm, &cp, x, p), CONT_ENOCONV,
              "cont_newton on x^2 + 1 = 0");
  /* CONT_ESING */
  kind = M_FLAT;
  x[0] = 1;
  check_code (cont_newton (&cm, &cp, x, p), CONT_ESING,
              "cont_newton with dR/dx = 0");
  /* CONT_ENAN: Hill matrices with a NaN */
  {
    hb_plan *hp = hb_plan_alloc (1, 1, 0, HB_ALL, &st);
    flq_workspace *w = flq_workspace_alloc (1, 1, &st);
    double J[9] = { 1, 0, 0, 0, 1, 0, 0, 0, NAN }, D1[9] = { 0 },
           D2[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    flq_result fr;
    st = (hp && w) ? flq_hill (w, hp, J, D1, D2, 1.0, FLQ_IMAG, 1e-9, &fr)
                   : CONT_ENOMEM;
    check_code (st, CONT_ENAN, "flq_hill with a NaN in the Jacobian");
    flq_workspace_free (w);
    hb_plan_free (hp);
  }
  /* CONT_ENOTSUP: no analytic Jacobian to check */
  {
    double maxerr;
    kind = M_LINE;
    check_code (cont_check_jacobian (&cm, x, p, 0, &maxerr), CONT_ENOTSUP,
                "cont_check_jacobian without a Jacobian");
  }
  /* CONT_ENOMEM needs a failing allocator: a huge request is refused as
   * CONT_EINVAL by the size checks (hb_plan: nh <= 1e5), and a cap on the
   * address space would break ASan and valgrind, under which this test
   * also runs. */
  {
    hb_plan *hp = hb_plan_alloc (1, (size_t) 1 << 40, 0, HB_ALL, &st);
    check_code (hp == NULL ? st : CONT_OK, CONT_EINVAL,
                "hb_plan_alloc with nh = 2^40 (size check, not malloc)");
    hb_plan_free (hp);
  }
  tap_skip ("CONT_ENOMEM (-2)", "needs a failing malloc; every _alloc "
            "checks its allocations (valgrind/ASan runs cover the paths "
            "taken)");
  tap_skip ("CONT_ELAPACK (-7)", "an illegal LAPACK argument is a library "
            "bug; no valid call produces it");

  /* isolator layer and driver statuses */
  {
    iso_model *m = iso_model_alloc (iso_model_lookup ("qzs"));
    iso_frf_params fp = iso_frf_params_default ();
    iso_frf_result *res = NULL;
    iso_frf *f;
    check_code (iso_model_set (m, "nosuch", 1.0), ISO_EUNKNOWN,
                "iso_model_set of an unknown parameter");
    check_code (iso_model_preset (m, "nosuch"), ISO_EUNKNOWN,
                "iso_model_preset of an unknown preset");
    check_code (iso_model_set (m, "xi", NAN), CONT_EINVAL,
                "iso_model_set with a NaN value");
    check_code (iso_model_set (m, "delta", 0.5), CONT_OK,
                "iso_model_set delta = 0.5 (recorded)");
    st = iso_model_build (m);
    check_code (st, ISO_EPARAM, "iso_model_build with delta = 0.5");
    tap_ok (strstr (iso_model_errmsg (m), "delta") != NULL,
            "the ISO_EPARAM message names the parameter: '%s'",
            iso_model_errmsg (m));
    iso_model_free (m);

    m = iso_model_alloc (iso_model_lookup ("linear"));
    iso_model_build (m);
    fp.nh = 3;
    fp.cont.max_points = 5;
    st = iso_frf_run (m, &fp, NULL, NULL, &res);
    check_code (st, CONT_EMAXITER, "iso_frf_run with max_points = 5");
    tap_ok (res != NULL && res->status == st && res->message[0] != '\0'
                && res->npoints > 0,
            "the EMAXITER result keeps its %zu points and says why: '%s'",
            res ? res->npoints : 0, res ? res->message : "");
    iso_frf_result_free (res);
    res = NULL;
    fp.cont.max_points = 2000;
    st = iso_frf_run (m, &fp, stop_now, NULL, &res);
    check_code (st, CONT_ESTOPPED, "iso_frf_run stopped by its callback");
    tap_ok (res != NULL && res->npoints >= 3,
            "the ESTOPPED result keeps the finished points (%zu)",
            res ? res->npoints : 0);
    iso_frf_result_free (res);
    iso_model_free (m);

    m = iso_model_alloc (iso_model_lookup ("friction1"));
    iso_model_build (m);
    fp = iso_frf_params_default ();
    fp.stability = ISO_FRF_STAB_MONODROMY;
    f = iso_frf_alloc (m, &fp, &st);
    check_code (f == NULL ? st : CONT_OK, CONT_ENOTSUP,
                "iso_frf_alloc: monodromy of a hysteretic model");
    iso_frf_free (f);
    iso_model_free (m);
  }

  /* CONT_EGSL: the rubber identification's GSL fit on degenerate data is
   * caught earlier as CONT_EINVAL; GSL failures are not reachable with
   * validated inputs. */
  tap_skip ("CONT_EGSL (-9)", "GSL is only called on validated inputs; "
            "degenerate data is rejected first as CONT_EINVAL");

  /* libopt */
  {
    int ost;
    opt_problem *op = opt_problem_alloc (iso_model_lookup ("qzs"), NULL,
                                         &ost);
    tap_ok (op != NULL, "opt_problem_alloc");
    if (op != NULL)
      {
        check_code (opt_problem_add_var (op, "xi", 0.5, 0.1), OPT_ESPEC,
                    "opt_problem_add_var with lo > hi");
        check_code (opt_problem_set_objective (op, "peak+("), OPT_ESPEC,
                    "opt_problem_set_objective with a syntax error");
        tap_ok (opt_problem_errmsg (op)[0] != '\0',
                "OPT_ESPEC message: '%s'", opt_problem_errmsg (op));
        check_code (opt_problem_add_var (op, "nosuch", 0, 1), ISO_EUNKNOWN,
                    "opt_problem_add_var of an unknown parameter");
        tap_ok (opt_problem_result (op) == NULL,
                "no result before a solve (NULL, not a stale one)");
        check_code (opt_problem_add_var (op, "delta", 1.5, 3.0), CONT_OK,
                    "opt_problem_add_var delta in [1.5, 3]");
        check_code (opt_problem_set (op, "xi=0.01"), CONT_OK,
                    "opt_problem_set xi = 0.01");
        check_code (opt_problem_set (op, "gamma=50"), CONT_OK,
                    "opt_problem_set gamma = 50 (bistable for delta > 1.02)");
        check_code (opt_problem_set_objective (op, "peak"), CONT_OK,
                    "opt_problem_set_objective peak");
        {
          double xv[1] = { 2.0 }, fv;
          ost = opt_problem_evaluate (op, xv, &fv, NULL);
          tap_ok (ost == OPT_EEVAL || ost == ISO_EPARAM,
                  "opt_problem_evaluate of a bistable design: %d "
                  "(OPT_EEVAL %d or ISO_EPARAM %d), '%s'", ost, OPT_EEVAL,
                  ISO_EPARAM, opt_problem_errmsg (op));
        }
      }
    opt_problem_free (op);
  }
  {
    /* OPT_ENLOPT: a gradient algorithm (the objectives are
     * derivative-free); refused before any evaluation, no result */
    opt_params par = opt_params_default ();
    int ost;
    opt_problem *op;
    par.algorithm = NLOPT_LD_MMA;
    op = opt_problem_alloc (iso_model_lookup ("linear"), &par, NULL);
    if (op != NULL && opt_problem_add_vars (op, "xi:0.02:0.2") == CONT_OK
        && opt_problem_set_objective (op, "peak") == CONT_OK)
      {
        check_code (opt_problem_solve (op, NULL), OPT_ENLOPT,
                    "opt_problem_solve with LD_MMA");
        tap_ok (opt_problem_result (op) == NULL
                    && strstr (opt_problem_errmsg (op), "gradients") != NULL,
                "no result, message '%s'", opt_problem_errmsg (op));
      }
    else
      tap_ok (0, "set up the LD_MMA problem");
    opt_problem_free (op);
    /* a solve without an objective: OPT_ESPEC, message */
    op = opt_problem_alloc (iso_model_lookup ("linear"), NULL, &ost);
    if (op != NULL && opt_problem_add_vars (op, "xi:0.02:0.2") == CONT_OK)
      {
        check_code (opt_problem_solve (op, NULL), OPT_ESPEC,
                    "opt_problem_solve without an objective");
        tap_ok (strcmp (opt_problem_errmsg (op), "no objective") == 0,
                "message '%s'", opt_problem_errmsg (op));
      }
    else
      tap_ok (0, "set up the problem without objective");
    opt_problem_free (op);
  }

  /* isocont exit codes */
  snprintf (cmd, sizeof cmd, "%s models > /dev/null 2>&1", tool);
  tap_ok (run (cmd) == 0, "isocont models: exit 0 (CLI_OK)");
  snprintf (cmd, sizeof cmd, "%s frf nosuch > /dev/null 2>&1", tool);
  tap_ok (run (cmd) == 1, "isocont frf nosuch: exit 1 (CLI_EUSAGE)");
  snprintf (cmd, sizeof cmd, "%s frf linear --set xi=abc > /dev/null 2>&1",
            tool);
  tap_ok (run (cmd) == 1, "isocont frf --set xi=abc: exit 1 (CLI_EUSAGE)");
  snprintf (cmd, sizeof cmd, "%s frf linear --harmonics 3 --max-points 5 "
                             "--quiet --csv t_errors.csv > /dev/null 2>&1",
            tool);
  st = run (cmd);
  tap_ok (st == 2, "isocont frf --max-points 5: exit 2 (CLI_ENUMERIC), "
          "got %d", st);
  {
    FILE *fp = fopen ("t_errors.csv", "r");
    int lines = 0, c;
    while (fp && (c = fgetc (fp)) != EOF)
      lines += c == '\n';
    if (fp)
      fclose (fp);
    tap_ok (lines >= 3, "the CLI_ENUMERIC run still wrote its %d points "
            "(CSV lines incl. header: %d)", lines - 1, lines);
    remove ("t_errors.csv");
  }
  snprintf (cmd, sizeof cmd, "%s frf linear --harmonics 3 --quiet --csv "
                             "/nonexistent-dir/sub/x.csv > /dev/null 2>&1",
            tool);
  st = run (cmd);
  tap_ok (st == 3, "isocont frf --csv in a missing directory: exit 3 "
          "(CLI_EIO), got %d", st);
  return tap_done ();
}
