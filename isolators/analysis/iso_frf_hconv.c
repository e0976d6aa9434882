/* isolators/analysis/iso_frf_hconv.c -- the truncation error of an FRF
 * (see iso_frf.h, iso_frf_hconv; doc/methods.md, "Harmonic convergence").
 *
 * Part of isocont.  Each mark (located peak, fold, stability change) of a
 * trace at H is located again at a higher H' by a short trace: from a
 * point of the same part a little before it (its coefficients padded with
 * zeros for the harmonics above H), in the direction the part moved, until
 * just past it.  The error of H is the largest relative move
 *     e(H) = max over marks of max(|dOmega| / |Omega|, |dA1| / |A1|)
 * against H_ref = 2 H + 1.  If e(H) > tol, e(H_m) against H_ref at an H_m
 * between gives the geometric rate q = (e(H_m) / e(H))^(1 / (H_m - H)), and
 * the recommended H is the smallest H + j step with e(H) q^j <= tol. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "iso_frf.h"

/* Points the short traces may always take (see iso_frf_hconv). */
#define HC_MIN_POINTS 400
/* Marks checked at most. */
#define HC_MAX_MARKS 24
/* Kinds of marks. */
enum
{
  HC_PEAK = 0,  /* a located maximum */
  HC_GRID = 1,  /* the largest grid value (a range end): A1 at its Omega */
  HC_FOLD = 2,
  HC_BIF = 3    /* PD, NS, stab: needs stability at H' */
};

typedef struct
{
  int kind, type;  /* HC_*, cont_event of a bifurcation */
  size_t index;    /* point of r */
  double omega, A1;
  double ref_omega, ref_A1; /* at H_ref (NaN: not found) */
} hc_mark;

typedef struct
{
  const iso_model *m;
  const iso_frf_params *par;
  const iso_frf_result *r;
  hb_plan *hp;     /* the layout of r->X */
  unsigned flags;
  size_t budget, spent; /* points of the short traces, allowed and done */
  int late;        /* the point budget was spent */
  /* the short trace's stop rule */
  size_t maxpts;
  int dir, turned, after;
  double last;
} hc_ctx;

/* Stops the short trace a few points after it turned (a fold passed), at
 * or at its point budget. */
static int
hc_progress (size_t np, double w, double A1, void *data)
{
  hc_ctx *c = data;
  (void) A1;
  if (++c->spent > c->budget)
    {
      c->late = 1;
      return 1;
    }
  if (np > 1 && (w - c->last) * c->dir < 0)
    c->turned = 1;
  c->last = w;
  if (c->turned && ++c->after > 3)
    return 1;
  return np >= c->maxpts;
}

/* The marks of r to check (at most HC_MAX_MARKS): the peak, the folds,
 * the branch points inside the range (W0, W1) and, with stability, the
 * other stability changes. */
static size_t
hc_marks (const iso_frf_result *r, int stab, double W0, double W1,
          hc_mark *mk)
{
  size_t n = 0, i;
  if (r->has_peak)
    {
      mk[n].kind = r->peak_exact ? HC_PEAK : HC_GRID;
      mk[n].type = r->peak.type;
      mk[n].index = r->peak.index;
      mk[n].omega = r->peak.omega;
      mk[n++].A1 = r->peak.A1;
    }
  for (i = 0; i < r->nfolds && n < HC_MAX_MARKS; i++, n++)
    {
      mk[n].kind = HC_FOLD;
      mk[n].type = CONT_EV_FOLD;
      mk[n].index = r->folds[i].index;
      mk[n].omega = r->folds[i].omega;
      mk[n].A1 = r->folds[i].A1;
    }
  for (i = 0; i < r->nbif && n < HC_MAX_MARKS; i++)
    if (r->bif[i].type == CONT_EV_BRANCH
            ? fabs (r->bif[i].omega - W0) > 1e-6 * (W1 - W0)
                  && fabs (r->bif[i].omega - W1) > 1e-6 * (W1 - W0)
            : stab)
      {
        mk[n].kind = HC_BIF;
        mk[n].type = r->bif[i].type;
        mk[n].index = r->bif[i].index;
        mk[n].omega = r->bif[i].omega;
        mk[n++].A1 = r->bif[i].A1;
      }
  return n;
}

/* Point i of r padded into the layout of f (harmonics above H zero). */
static void
hc_pad (const hc_ctx *c, iso_frf *f, size_t i, double *Y)
{
  const hb_plan *hq = iso_frf_plan (f);
  size_t nd = hb_plan_ndof (c->hp), j, d, nq = hb_plan_size (hq);
  const double *X = c->r->X + i * c->r->ncoef;
  memset (Y, 0, nq * sizeof *Y);
  for (j = 0; j < hb_plan_nharm (c->hp); j++)
    {
      size_t k = hb_plan_harmonic (c->hp, j);
      int kinds[2] = { HB_COS, HB_SIN }, kk;
      for (d = 0; d < nd; d++)
        {
          if (k == 0)
            {
              size_t a = hb_plan_index (c->hp, 0, HB_MEAN, d);
              size_t b = hb_plan_index (hq, 0, HB_MEAN, d);
              if (a != (size_t) -1 && b != (size_t) -1)
                Y[b] = X[a];
              continue;
            }
          for (kk = 0; kk < 2; kk++)
            {
              size_t a = hb_plan_index (c->hp, k, kinds[kk], d);
              size_t b = hb_plan_index (hq, k, kinds[kk], d);
              if (a != (size_t) -1 && b != (size_t) -1)
                Y[b] = X[a];
            }
        }
    }
}

/* The start point of a short trace to mark i: along its part (backwards
 * for sgn = -1, forwards for +1) until Omega has moved by 1 %, or halfway
 * to another fold. */
static size_t
hc_side (const iso_frf_result *r, size_t i, int sgn)
{
  double dW = 0.01 * (fabs (r->omega[i]) + 1e-12);
  size_t j = i;
  for (;;)
    {
      size_t k = sgn < 0 ? j - 1 : j + 1;
      if ((sgn < 0 && j == 0) || (sgn > 0 && j + 1 >= r->npoints)
          || (r->segment && r->segment[k] != r->segment[i]))
        return j;
      if (r->event[k] == CONT_EV_FOLD)
        return (k + i) / 2;
      j = k;
      if (fabs (r->omega[j] - r->omega[i]) >= dW)
        return j;
    }
}

/* The mark of kind mk in the short trace s nearest to (w, a), or -1. */
static int
hc_match (const iso_frf_result *s, const hc_mark *mk, double *w, double *a)
{
  const iso_frf_mark *arr = mk->kind == HC_FOLD   ? s->folds
                            : mk->kind == HC_PEAK ? s->maxima
                                                  : s->bif;
  size_t n = mk->kind == HC_FOLD   ? s->nfolds
             : mk->kind == HC_PEAK ? s->nmaxima
                                   : s->nbif, k;
  double best = HUGE_VAL;
  int got = -1;
  for (k = 0; k < n; k++)
    {
      double dw = (arr[k].omega - mk->omega) / (fabs (mk->omega) + 1e-12);
      double da = (arr[k].A1 - mk->A1) / (fabs (mk->A1) + 1e-300);
      double d = dw * dw + da * da;
      if (mk->kind == HC_BIF && arr[k].type != mk->type)
        continue;
      if (d < best)
        {
          best = d;
          got = (int) k;
          *w = arr[k].omega;
          *a = arr[k].A1;
        }
    }
  return got;
}

/* Locates mark mk again with f (at the higher H) into (*w, *a).  Returns
 * CONT_OK, CONT_ENOCONV (not found) or an error. */
static int
hc_locate (hc_ctx *c, iso_frf *f, const hc_mark *mk, double *Y, double *w,
           double *a)
{
  const iso_frf_result *r = c->r;
  double *p = malloc (iso_model_np (c->m) * sizeof *p);
  iso_frf_result *s = NULL;
  size_t j;
  int st;
  if (p == NULL)
    return CONT_ENOMEM;
  memcpy (p, iso_model_p (c->m), iso_model_np (c->m) * sizeof *p);
  if (mk->kind == HC_GRID)
    {
      iso_output out;
      p[0] = mk->omega;
      hc_pad (c, f, mk->index, Y);
      st = iso_frf_solve (f, p, Y);
      if (st == CONT_OK)
        st = iso_frf_point (f, Y, p, &out, NULL);
      *w = mk->omega;
      *a = out.A1;
      free (p);
      return st;
    }
  {
    size_t jb = hc_side (r, mk->index, -1), jf = hc_side (r, mk->index, +1);
    int first = fabs (r->omega[jb] - mk->omega)
                        >= fabs (r->omega[jf] - mk->omega)
                    ? -1
                    : +1,
        side;
    st = CONT_ENOCONV;
    for (side = 0; side < 2 && st == CONT_ENOCONV && !c->late; side++)
      {
        int sg = side == 0 ? first : -first;
        j = sg < 0 ? jb : jf;
        if (j == mk->index)
          continue;
        /* towards the mark along the part */
        c->dir = (r->omega[mk->index] >= r->omega[j]) ? 1 : -1;
        if (r->omega[mk->index] == r->omega[j])
          continue;
        c->turned = 0;
        c->after = 0;
        c->last = r->omega[j];
        c->maxpts = 3 * (sg < 0 ? mk->index - j : j - mk->index) + 40;
        hc_pad (c, f, j, Y);
        p[0] = r->omega[j];
        s = NULL;
        st = iso_frf_trace_from (f, p, Y, r->omega[j], c->dir, hc_progress,
                                 c, &s);
        if (s == NULL)
          break;
        st = (s->npoints > 0 && hc_match (s, mk, w, a) >= 0) ? CONT_OK
                                                              : CONT_ENOCONV;
        iso_frf_result_free (s);
      }
  }
  free (p);
  return c->late ? CONT_ESTOPPED : st;
}

/* An FRF object at harmonic count h (stability if stab), sized like par. */
static iso_frf *
hc_frf (const hc_ctx *c, size_t h, int stab)
{
  iso_frf_params q = *c->par;
  q.nh = h;
  q.flags = (int) c->flags;
  if (q.nt != 0)
    {
      size_t nt = q.nt;
      while (nt < 4 * h + 1)
        nt *= 2;
      q.nt = nt;
    }
  q.store_coeffs = 0;
  q.peaks = 1;
  if (!stab)
    q.stability = ISO_FRF_STAB_NONE;
  return iso_frf_alloc (c->m, &q, NULL);
}

/* Locates the marks at h: into their ref_* fields (set_ref), or the
 * largest relative move from the ref_* values into *e.  Returns CONT_OK,
 * CONT_ESTOPPED (budget spent) or an error. */
static int
hc_pass (hc_ctx *c, size_t h, hc_mark *mk, size_t nm, int set_ref, double *e)
{
  iso_frf *f0 = hc_frf (c, h, 0), *f1 = NULL;
  double *Y;
  size_t k;
  int st = CONT_OK;
  *e = 0.0;
  if (f0 == NULL)
    return CONT_ENOMEM;
  Y = malloc (iso_frf_n (f0) * sizeof *Y);
  for (k = 0; Y && k < nm && st != CONT_ESTOPPED; k++)
    {
      double w = NAN, a = NAN, ew, ea;
      iso_frf *f = f0;
      int s;
      if (mk[k].kind == HC_BIF)
        {
          if (f1 == NULL && (f1 = hc_frf (c, h, 1)) == NULL)
            break;
          f = f1;
        }
      s = hc_locate (c, f, &mk[k], Y, &w, &a);
      if (s == CONT_ESTOPPED || s == CONT_ENOMEM || s == CONT_EMODEL)
        st = s;
      if (set_ref)
        {
          mk[k].ref_omega = (s == CONT_OK) ? w : NAN;
          mk[k].ref_A1 = (s == CONT_OK) ? a : NAN;
          ew = fabs (mk[k].omega - w) / (fabs (mk[k].omega) + 1e-12);
          ea = fabs (mk[k].A1 - a) / (fabs (mk[k].A1) + 1e-300);
        }
      else if (s == CONT_OK && isfinite (mk[k].ref_omega))
        {
          ew = fabs (mk[k].ref_omega - w) / (fabs (w) + 1e-12);
          ea = fabs (mk[k].ref_A1 - a) / (fabs (a) + 1e-300);
        }
      else
        ew = ea = isfinite (mk[k].ref_omega) ? 1.0 : 0.0;
      if (!(ew <= 1.0))
        ew = 1.0; /* lost at h: as wrong as it gets */
      if (!(ea <= 1.0))
        ea = 1.0;
      if (ew > *e)
        *e = ew;
      if (ea > *e)
        *e = ea;
    }
  if (Y == NULL)
    st = CONT_ENOMEM;
  free (Y);
  iso_frf_free (f0);
  iso_frf_free (f1);
  return st;
}

/* The recommended H from e(H) and e(hm) (both against href). */
static size_t
hc_recommend (size_t H, size_t hm, size_t href, size_t step, double e,
              double em, double tol)
{
  double q;
  size_t h;
  if (!(em < e) || !(em > 0))
    return em <= tol ? hm : href;
  q = pow (em / e, 1.0 / (double) (hm - H));
  for (h = H + step; h < href; h += step)
    if (e * pow (q, (double) (h - H)) <= tol)
      break;
  if (em <= tol && h > hm)
    h = hm;
  return h < href ? h : href;
}

int
iso_frf_hconv (const iso_model *m, const iso_frf_params *par,
               const iso_frf_cover_opts *o, iso_frf_result *r)
{
  hc_mark mk[HC_MAX_MARKS];
  hc_ctx c;
  iso_frf_cover_opts O = o ? *o : iso_frf_cover_default ();
  size_t H, href, step, nm, hm;
  double e, em;
  int st;
  if (m == NULL || par == NULL || r == NULL)
    return CONT_EINVAL;
  r->hconv_checked = 0;
  r->hconv_tol = O.hconv_tol;
  if (r->X == NULL || r->npoints < 2)
    return CONT_EINVAL;
  memset (&c, 0, sizeof c);
  c.m = m;
  c.par = par;
  c.r = r;
  c.flags = par->flags < 0 ? iso_model_flags (m) : (unsigned) par->flags;
  H = par->nh;
  step = (c.flags == HB_ODD) ? 2 : 1;
  href = 2 * H + 1;
  if (href > O.hconv_hmax)
    href = O.hconv_hmax;
  nm = hc_marks (r, par->stability != ISO_FRF_STAB_NONE, par->omega_start,
                 par->omega_end, mk);
  if (href <= H || nm == 0)
    return CONT_OK;
  c.hp = hb_plan_alloc (iso_model_system (m)->ndof, H, 0, c.flags, &st);
  if (c.hp == NULL)
    return st;
  /* a budget of points (the cost of a point grows about as n^2 with the
   * harmonics); no wall-clock bound, so the result does not depend on the
   * machine's load */
  c.budget = (size_t) (O.hconv_budget * (double) r->npoints * (double) H
                       * (double) H / ((double) href * (double) href));
  if (c.budget < HC_MIN_POINTS)
    c.budget = HC_MIN_POINTS;
  st = hc_pass (&c, href, mk, nm, 1, &e);
  hm = H + step * ((href - H) / step / 2);
  if (st == CONT_OK && e > O.hconv_tol && hm > H && hm < href)
    st = hc_pass (&c, hm, mk, nm, 0, &em);
  else
    em = e;
  hb_plan_free (c.hp);
  if (st != CONT_OK)
    return st == CONT_ESTOPPED ? CONT_OK : st; /* too costly: unchecked */
  r->hconv_checked = 1;
  r->hconv_estimate = e;
  r->hconv_href = href;
  r->hconv_ok = e <= O.hconv_tol;
  r->hconv_recommended
      = r->hconv_ok ? H : hc_recommend (H, hm, href, step, e, em, O.hconv_tol);
  return CONT_OK;
}
