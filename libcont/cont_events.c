/* libcont/cont_events.c -- event location of the continuation stepper.
 *
 * Events between y_k and y_{k+1}: sign changes of the test functions
 * (cont_testfn.c), located by Illinois-secant (bisection for BP, and for
 * a stability count that changes while |mu| - 1 does not) in the
 * arclength sigma of the secondary predictor y_k + sigma t_k, each trial
 * point corrected on the hyperplane <t_k, y - y_k - sigma t_k> = 0; the
 * count of unstable multipliers decides the side of a stability bracket.
 * Labels: a fold only where t_lambda changes sign; a real multiplier
 * through +1 without it is a branch point (BP); an event that cannot be
 * located, or lies across a corner, is reported at the point after it; at
 * most CONT_MAX_EVENTS_STEP events between two regular points.  The first
 * event is delivered as a point of its own, the regular point queued
 * behind it (the next cont_step searches between the two again).
 * Loop check: a step whose test functions change sign must not have
 * jumped over a loop (sharp resonance): its midpoint and event points
 * must lie near the chord, else it is retried shorter; it is retried
 * shorter, too, when t_lambda at one of them has the opposite sign to both
 * ends (two folds hidden in the step, e.g. a small S-bend). */
#include <math.h>
#include <string.h>

#include "cont_internal.h"

/* What the scan of one step found. */
typedef struct
{
  int chg[4];          /* test function w changes sign in the step      */
  double ga[4], gb[4]; /* its values at the ends (for the stability: the
                          continuous test, or -1 / 1 to bisect the count) */
  int any;             /* some test function changes                    */
  int fold_here;       /* a fold in the step (explains all the rest)    */
  int rstab;           /* r of the continuous stability test            */
  int stab_bisect;     /* locate the stability change on the count      */
  int nolocate;        /* report the changes at the new point           */
  int check;           /* check the step for a loop or hidden folds     */
  double sigma1, qn;   /* secondary arclength of the new point, chord   */
  double *ysave;       /* the new point set aside (pend_copy layout)    */
  double *mrs, *mis;   /* its multipliers                               */
  double sig_best;     /* sigma of the first event located              */
  int found;           /* its test function, -1 if none                 */
  int unloc;           /* first change not located, -1 if none          */
} ev_scan;

/* Corrects the trial point at secondary arclength sigma from (y0, t0) and
 * evaluates test function 'which' there.  Result in s->ytry, s->ttry,
 * s->Jpend (J), mu in mupend.  Returns 0, > 0 (failure), < 0 fatal. */
static int
trial_point (cont_stepper *s, const double y0[], const double t0[],
             double sigma, int which, int rstab, double *g)
{
  size_t nit;
  int st, sg = 1, nu;
  cont_predict (s->N, y0, t0, sigma, s->ytry);
  memcpy (s->tw, s->ytry, s->N * sizeof (double)); /* predictor */
  st = cont_correct (s, s->ytry, s->tw, t0, s->ttry, s->Jpend, &sg, &nit);
  if (st)
    return st;
  switch (which)
    {
    case CONT_G_FOLD:
      *g = s->ttry[s->n];
      break;
    case CONT_G_BP:
      *g = sg;
      break;
    case CONT_G_STAB:
      st = cont_stability_at (s, s->ytry, s->Jpend, s->mupend_re,
                              s->mupend_im, &nu);
      if (st)
        return st;
      *g = cont_stab_test (s, s->mupend_re, s->mupend_im, rstab);
      /* The count of unstable multipliers decides the side of the
       * bracket (the continuous test only sets the magnitude): with
       * inaccurate multipliers the two can disagree, and an event must
       * never be located where the reported stability does not change. */
      if (nu >= 0 && s->loc_nu0 >= 0)
        *g = (nu == s->loc_nu0 ? s->loc_sg0 : -s->loc_sg0)
             * (s->loc_bisect ? 1.0 : fmax (fabs (*g), 1e-300));
      break;
    default:
      st = cont_user_test (s, s->ytry, s->ttry, g);
      if (st)
        return st;
      break;
    }
  return 0;
}

/* Locates a zero of test 'which' between sigma = 0 (value g0) and sigma1
 * (value g1) along (y0, t0).  On success the event point is in s->ytry /
 * s->ttry / s->Jpend.  Returns 0, > 0 if it could not be located
 * (bracket kept), < 0 fatal. */
static int
locate (cont_stepper *s, const double y0[], const double t0[], double sigma1,
        int which, int rstab, double g0, double g1, double *sig_out)
{
  double a = 0.0, b = sigma1, ga = g0, gb = g1, c = b, gc;
  size_t it;
  int side = 0, st;
  /* bisection for sign tests (BP: sign det A; a stability count) */
  int bis = which == CONT_G_BP || (which == CONT_G_STAB && s->loc_bisect);
  for (it = 0; it < s->par.max_event_iter; it++)
    {
      if (bis)
        c = 0.5 * (a + b);
      else
        {
          c = (a * gb - b * ga) / (gb - ga);
          if (!(c > a && c < b))
            c = 0.5 * (a + b);
        }
      st = trial_point (s, y0, t0, c, which, rstab, &gc);
      if (st < 0)
        return st;
      if (st > 0)
        {
          /* could not correct there: bisect instead */
          c = 0.5 * (a + b);
          st = trial_point (s, y0, t0, c, which, rstab, &gc);
          if (st)
            return st;
        }
      if (gc == 0.0 || fabs (b - a) <= s->par.eps_event
          || (!bis && fabs (gc) < 1e-14)
          || (bis && which != CONT_G_BP && fabs (b - a) <= 1e-7 * fabs (sigma1)))
        break;
      if ((gc > 0) == (gb > 0))
        {
          b = c;
          gb = gc;
          if (side == 1)
            ga *= 0.5;
          side = 1;
        }
      else
        {
          a = c;
          ga = gc;
          if (side == -1)
            gb *= 0.5;
          side = -1;
        }
    }
  *sig_out = c;
  return 0;
}

/* locate along (y_k, t_k) with the stability bracket set up: the count at
 * y_k, the sign of the test there (ga, for w = CONT_G_STAB), bisection on
 * the count if 'bisect'. */
static int
locate_event (cont_stepper *s, int w, double sigma1, int rstab, double ga,
              double gb, int bisect, double *sig)
{
  int st;
  s->loc_nu0 = (int) s->gcur[CONT_G_STAB];
  s->loc_sg0 = ga > 0.0 ? 1.0 : -1.0;
  s->loc_bisect = bisect;
  st = locate (s, s->y, s->t, sigma1, w, rstab, ga, gb, sig);
  s->loc_bisect = 0;
  return st;
}

/* The bracket of a change of the unstable count from nu0 (at y_k) to nu1
 * (multipliers mre1, mim1): *r = max(nu0, nu1) and the continuous test at
 * both ends into *ga, *gb.  Returns 1 (then *ga = -1, *gb = 1: bisect on
 * the count) if the test does not change sign (a multiplier within the
 * count's tolerance of the unit circle), else 0. */
static int
stab_bracket (const cont_stepper *s, double nu0, double nu1,
              const double mre1[], const double mim1[], int *r, double *ga,
              double *gb)
{
  int bisect;
  *r = (int) fmax (nu0, nu1);
  *ga = cont_stab_test (s, s->mu_re, s->mu_im, *r);
  *gb = cont_stab_test (s, mre1, mim1, *r);
  bisect = !(*ga * *gb < 0);
  if (bisect)
    {
      *ga = -1.0;
      *gb = 1.0;
    }
  return bisect;
}

/* Copies the pending point (ypend, tpend, Jpend, mupend) into the save
 * area 'save' laid out as y (N), t (N), J (n n), mu_re (nmu + 1), mu_im
 * -- or back into the pending point when restore != 0. */
static void
pend_copy (cont_stepper *s, double save[], int restore)
{
  size_t N = s->N, n = s->n, nmu = s->m.nmu, k;
  double *pend[5], *area[5];
  size_t len[5];
  pend[0] = s->ypend, pend[1] = s->tpend, pend[2] = s->Jpend;
  pend[3] = s->mupend_re, pend[4] = s->mupend_im;
  area[0] = save, area[1] = save + N, area[2] = save + 2 * N;
  area[3] = area[2] + n * n, area[4] = area[3] + nmu + 1;
  len[0] = len[1] = N, len[2] = n * n, len[3] = len[4] = nmu;
  for (k = 0; k < 5; k++)
    if (len[k] > 0)
      memcpy (restore ? pend[k] : area[k], restore ? area[k] : pend[k],
              len[k] * sizeof (double));
}

/* The trial point (ytry, ttry, Jpend) as the best event so far, in
 * s->evbest (pend_copy layout). */
static void
keep_event_point (cont_stepper *s)
{
  size_t N = s->N;
  memcpy (s->evbest, s->ytry, N * sizeof (double));
  memcpy (s->evbest + N, s->ttry, N * sizeof (double));
  memcpy (s->evbest + 2 * N, s->Jpend, s->n * s->n * sizeof (double));
}

/* Which test functions change sign between y_k (gcur) and the new point
 * (tr->g), in the order of priority; a fold explains all the others. */
static void
scan_changes (cont_stepper *s, const cont_trial *tr, ev_scan *sc)
{
  unsigned det = s->par.detect;
  int w;
  sc->fold_here = (det & CONT_DETECT_FOLD)
                  && s->gcur[CONT_G_FOLD] * tr->g[CONT_G_FOLD] < 0;
  sc->any = 0;
  sc->rstab = 1;
  sc->stab_bisect = 0;
  for (w = 0; w < 4; w++)
    {
      int change = 0;
      double ga = s->gcur[w], gb = tr->g[w];
      switch (w)
        {
        case CONT_G_FOLD:
          change = sc->fold_here;
          break;
        case CONT_G_BP:
          change = (det & CONT_DETECT_BRANCH) && ga * gb < 0 && !sc->fold_here;
          break;
        case CONT_G_STAB:
          change = (det & CONT_DETECT_STAB) && s->par.stability && ga >= 0
                   && gb >= 0 && ga != gb && !sc->fold_here;
          if (change)
            sc->stab_bisect = stab_bracket (s, ga, gb, sc->mrs, sc->mis,
                                            &sc->rstab, &ga, &gb);
          break;
        default:
          change = (det & CONT_DETECT_USER) && s->m.user && ga * gb < 0;
          break;
        }
      sc->chg[w] = change;
      sc->ga[w] = ga;
      sc->gb[w] = gb;
      sc->any |= change;
    }
}

/* 1 if the trial point's t_lambda has the opposite sign to both ends of a
 * step without a fold: the step hides two folds (an S-bend shorter than
 * the step), which the end values cannot see; shorter steps separate
 * them. */
static int
hides_folds (const cont_stepper *s, const cont_trial *tr, const ev_scan *sc)
{
  return !sc->fold_here && (s->par.detect & CONT_DETECT_FOLD)
         && s->ttry[s->n] * tr->g[CONT_G_FOLD] < 0;
}

/* The loop check at half the step: the corrected midpoint must lie near
 * the chord (within CONT_CHORD_DEV of its length; a smooth arc whose
 * tangent turns by theta deviates by about theta / 8) and must not hide
 * two folds.  Returns 0, or the rejection (cont_reject_step). */
static int
midpoint_check (cont_stepper *s, cont_trial *tr, const ev_scan *sc)
{
  size_t N = s->N, i;
  double gd, dev = 0.0;
  int st = trial_point (s, s->y, s->t, 0.5 * sc->sigma1, CONT_G_FOLD, 1, &gd);
  if (st < 0)
    return st;
  if (st == 0)
    {
      for (i = 0; i < N; i++)
        s->yw[i] = s->ytry[i] - 0.5 * (s->y[i] + sc->ysave[i]);
      dev = sqrt (cont_wdot (s, s->yw, s->yw));
    }
  if (st != 0 || dev > CONT_CHORD_DEV * sc->qn || hides_folds (s, tr, sc))
    return cont_reject_step (s, tr, 0);
  return 0;
}

/* 1 if the event point (ytry, ttry) at sigma fails the loop check: off the
 * chord, a tangent more than 2 max_angle from t_k, or two hidden folds. */
static int
event_off_chord (cont_stepper *s, const cont_trial *tr, const ev_scan *sc,
                 double sig)
{
  size_t N = s->N, i;
  double dev;
  for (i = 0; i < N; i++)
    s->yw[i] = s->ytry[i] - s->y[i]
               - sig / sc->sigma1 * (sc->ysave[i] - s->y[i]);
  dev = sqrt (cont_wdot (s, s->yw, s->yw));
  return dev > CONT_CHORD_DEV * sc->qn
         || !(cont_wdot (s, s->ttry, s->t) >= cos (2.0 * s->par.max_angle))
         || hides_folds (s, tr, sc);
}

/* Locates every change of the scan; keeps the first event in s->evbest.
 * Returns 0, or the rejection of a step that fails the loop check. */
static int
locate_events (cont_stepper *s, cont_trial *tr, ev_scan *sc)
{
  double sig = 0.0;
  int w, st;
  for (w = 0; w < 4; w++)
    {
      if (!sc->chg[w])
        continue;
      if (tr->corner_step || sc->nolocate)
        {
          /* across a corner the secondary predictor along t_k does not
           * follow the branch: the event is reported at the new point */
          if (sc->unloc < 0)
            sc->unloc = w;
          continue;
        }
      st = locate_event (s, w, sc->sigma1, sc->rstab, sc->ga[w], sc->gb[w],
                         sc->stab_bisect, &sig);
      if (st < 0)
        return st;
      /* an event not locatable in a checked step: try a shorter step */
      if (sc->check && (st > 0 || event_off_chord (s, tr, sc, sig)))
        return cont_reject_step (s, tr, 0);
      if (st > 0)
        {
          if (sc->unloc < 0)
            sc->unloc = w;
          continue;
        }
      if (sig < sc->sig_best)
        {
          sc->sig_best = sig;
          sc->found = w;
          keep_event_point (s);
        }
    }
  return 0;
}

/* The stability already changed before the located event (the stability
 * test may change more than once in the step, e.g. with multipliers near
 * the unit circle): locate that change between y_k and the event and make
 * it the event (*nu_ev updated); if it cannot be located the event found
 * stays.  Returns 0 or < 0. */
static int
earlier_stab_change (cont_stepper *s, ev_scan *sc, double mre_ev[],
                     double mim_ev[], int *nu_ev)
{
  double ga, gb, sg2 = 0.0;
  int r2, bisect, st;
  bisect = stab_bracket (s, s->gcur[CONT_G_STAB], *nu_ev, mre_ev, mim_ev, &r2,
                         &ga, &gb);
  st = locate_event (s, CONT_G_STAB, sc->sig_best, r2, ga, gb, bisect, &sg2);
  if (st)
    return st < 0 ? st : 0; /* not located: the first event stays */
  sc->found = CONT_G_STAB;
  sc->sig_best = sg2;
  keep_event_point (s);
  return cont_stability_at (s, s->evbest, s->evbest + 2 * s->N, mre_ev,
                            mim_ev, nu_ev);
}

/* Delivers the first located event as the new point and queues the
 * regular point (tr) behind it.  Returns CONT_EVENT or < 0. */
static int
deliver_event (cont_stepper *s, ev_scan *sc, const cont_trial *tr)
{
  size_t n = s->n, N = s->N;
  double gev[4];
  double *ybest = s->evbest, *tbest = ybest + N, *Jev = tbest + N;
  double *mre_ev = Jev + n * n, *mim_ev = mre_ev + s->m.nmu + 1;
  int nu_ev = -1, st;
  cont_event ev;
  st = cont_stability_at (s, ybest, Jev, mre_ev, mim_ev, &nu_ev);
  if (st)
    return st;
  if (sc->found != CONT_G_STAB && sc->found != CONT_G_FOLD
      && (s->par.detect & CONT_DETECT_STAB) && s->par.stability
      && nu_ev >= 0 && s->gcur[CONT_G_STAB] >= 0
      && nu_ev != (int) s->gcur[CONT_G_STAB])
    {
      st = earlier_stab_change (s, sc, mre_ev, mim_ev, &nu_ev);
      if (st)
        return st;
    }
  gev[CONT_G_FOLD] = tbest[n];
  gev[CONT_G_BP] = s->gcur[CONT_G_BP];
  gev[CONT_G_STAB] = nu_ev;
  st = cont_user_test (s, ybest, tbest, &gev[CONT_G_USER]);
  if (st)
    return st;
  /* queue the regular point */
  pend_copy (s, sc->ysave, 1);
  s->nunst_pend = tr->nunst;
  memcpy (s->gpend, tr->g, sizeof s->gpend);
  /* event test values: make the located function "crossed" so that it is
   * not detected again between event and regular point; a stability
   * change at a fold is explained by the fold: do not report it again
   * between the fold and the next point */
  if (sc->found != CONT_G_STAB)
    gev[sc->found] = tr->g[sc->found];
  if (sc->found == CONT_G_STAB || sc->found == CONT_G_FOLD)
    gev[CONT_G_STAB] = tr->nunst;
  ev = cont_event_type (s, sc->found, sc->mrs, sc->mis);
  cont_accept_point (s, ybest, tbest, Jev, mre_ev, mim_ev, nu_ev, gev, ev);
  s->have_pend = 1;
  s->nev_step++;
  return CONT_EVENT;
}

int
cont_event_pass (cont_stepper *s, cont_trial *tr)
{
  size_t n = s->n, N = s->N, i;
  cont_event ev = CONT_EV_NONE;
  ev_scan sc;
  int st;
  /* secondary arclength of the new point along t_k, and the chord */
  for (i = 0; i < N; i++)
    s->yw[i] = s->ypend[i] - s->y[i];
  sc.sigma1 = cont_wdot (s, s->t, s->yw);
  sc.qn = sqrt (cont_wdot (s, s->yw, s->yw));
  /* the new point set aside: locating overwrites Jpend and mupend */
  sc.ysave = s->evsave;
  sc.mrs = sc.ysave + 2 * N + n * n;
  sc.mis = sc.mrs + s->m.nmu + 1;
  pend_copy (s, sc.ysave, 0);
  scan_changes (s, tr, &sc);
  /* Between an event point and its queued regular point: locate no more
   * after a few events, or when the two coincide (no ping-pong between
   * test functions that flip on a vanishing interval); a change left is
   * reported at the regular point (a fold first). */
  sc.nolocate = sc.any && tr->pend_path
                && (s->nev_step >= CONT_MAX_EVENTS_STEP
                    || !(fabs (sc.sigma1) > s->par.eps_event));
  /* The loop check of a step with a sign change (its ends look smooth, but
   * the test functions may have changed on a loop passed in between): not
   * for the queued point, a corner step, a step of ds_min or one shorter
   * than ds_corner. */
  sc.check = sc.any && !tr->pend_path && !tr->corner_step
             && tr->ds_used > s->par.ds_min * 1.0000001
             && sc.qn > s->par.ds_corner;
  sc.sig_best = HUGE_VAL;
  sc.found = sc.unloc = -1;
  if (sc.check)
    {
      st = midpoint_check (s, tr, &sc);
      if (st)
        return st;
    }
  st = locate_events (s, tr, &sc);
  if (st)
    return st;
  if (sc.found >= 0)
    return deliver_event (s, &sc, tr);
  /* restore the regular point (locating clobbered Jpend and mupend); an
   * event that could not be located (or lies across a corner) is reported
   * at it */
  pend_copy (s, sc.ysave, 1);
  if (sc.unloc >= 0)
    ev = cont_event_type (s, sc.unloc, sc.mrs, sc.mis);
  cont_accept_point (s, s->ypend, s->tpend, s->Jpend, s->mupend_re,
                     s->mupend_im, tr->nunst, tr->g, ev);
  return sc.unloc >= 0 ? CONT_EVENT : CONT_POINT;
}
