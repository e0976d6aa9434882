/* tests/tap.h -- a tiny TAP producer for the test programs (header-only).
 *
 * Every check prints one line "ok N - name" or "not ok N - name", with
 * "# got ... want ..." diagnostics on failure; tap_done() prints the plan
 * and returns the exit status. State lives in a caller-owned struct. */
#ifndef ISOCONT_TAP_H
#define ISOCONT_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

typedef struct
{
  int n;      /* checks so far */
  int failed; /* failed checks */
} tap_state;

static tap_state tap_g = { 0, 0 };

static inline void tap_vok (int cond, const char *fmt, va_list ap)
{
  tap_g.n++;
  if (!cond)
    tap_g.failed++;
  printf ("%sok %d - ", cond ? "" : "not ", tap_g.n);
  vprintf (fmt, ap);
  printf ("\n");
  fflush (stdout);
}

#if defined(__GNUC__)
__attribute__ ((format (printf, 2, 3)))
#endif
static inline int tap_ok (int cond, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  tap_vok (cond, fmt, ap);
  va_end (ap);
  return cond;
}

/* |got - want| <= tol (absolute); NaN never passes. */
#if defined(__GNUC__)
__attribute__ ((format (printf, 4, 5)))
#endif
static inline int tap_close (double got, double want, double tol, const char *fmt, ...)
{
  va_list ap;
  int cond = isfinite (got) && fabs (got - want) <= tol;
  va_start (ap, fmt);
  tap_vok (cond, fmt, ap);
  va_end (ap);
  if (!cond)
    printf ("# got %.15g want %.15g diff %.3g tol %.3g\n", got, want,
            got - want, tol);
  return cond;
}

#if defined(__GNUC__)
__attribute__ ((format (printf, 1, 2)))
#endif
static inline void tap_diag (const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  printf ("# ");
  vprintf (fmt, ap);
  printf ("\n");
  va_end (ap);
}

static inline void tap_skip (const char *name, const char *why)
{
  tap_g.n++;
  printf ("ok %d - %s # SKIP %s\n", tap_g.n, name, why);
}

static inline int tap_done (void)
{
  printf ("1..%d\n", tap_g.n);
  return tap_g.failed ? 1 : 0;
}

#endif /* ISOCONT_TAP_H */
