/* isolators/models/friction_resolve.h -- what the resolve tables of the two
 * dry-friction isolators share (iso_resolve.h).
 *
 * Part of isocont.  Internal to libiso.  friction1.c and friction2.c
 * both number their table G_DELTA, G_GAMMA, ..., G_XI, G_ZHAT, G_FS
 * (groups), P_M, P_KV, P_KH, P_A, ... (physical) and P_DF, P_FDJAC
 * (options) before including this file; the rows below use those
 * names. */
#ifndef FRICTION_RESOLVE_H
#define FRICTION_RESOLVE_H

#include <stdio.h>
#include "iso_resolve.h"

/* 1 + gamma (1 - delta) >= 0: the stuck spring is not bistable. */
static inline int
fric_check_bistable (const char *model, const double v[], char *err,
                     size_t errlen)
{
  double lin = 1.0 + v[G_GAMMA] * (1.0 - v[G_DELTA]);
  if (!(lin < 0))
    return 0;
  snprintf (err, errlen, "%s: 'gamma' = %g with 'delta' = %g is "
            "bistable (1 + gamma (1 - delta) = %g < 0)", model, v[G_GAMMA],
            v[G_DELTA], lin);
  return 1;
}

/* The options, checked as they are set. */
#define FRIC_CHECK_OPTIONS                                                  \
  { P_DF, ISO_CHECK_SET, ISO_REQ_BOOL,                                      \
    "%s: option 'df' must be 0 or 1 (got %g)", NULL },                      \
  { P_FDJAC, ISO_CHECK_SET, ISO_REQ_BOOL,                                   \
    "%s: option 'fdjac' must be 0 or 1 (got %g)", NULL }

/* The scales m, kv, a. */
#define FRIC_CHECK_SCALES                                                   \
  { P_M, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,                                \
    "%s: mass 'm' must be > 0 (got %g)", NULL },                            \
  { P_KV, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,                               \
    "%s: stiffness 'kv' must be > 0 (got %g)", NULL },                      \
  { P_A, ISO_CHECK_ALWAYS, ISO_REQ_POSITIVE,                                \
    "%s: length 'a' must be > 0 (got %g)", NULL }

#define FRIC_CHECK_KH                                                       \
  { P_KH, ISO_CHECK_ALWAYS, ISO_REQ_NONNEG,                                 \
    "%s: negative stiffness 'kh' = %g", NULL }

/* The groups delta and gamma. */
#define FRIC_CHECK_DELTA_GAMMA                                              \
  { G_DELTA, ISO_CHECK_AFTER, ISO_REQ_ABOVE1,                               \
    "%s: 'delta' = L0/a must be > 1 (compressed horizontal springs; got "   \
    "%g)", NULL },                                                          \
  { G_GAMMA, ISO_CHECK_AFTER, ISO_REQ_NONNEG,                               \
    "%s: 'gamma' must be >= 0 (negative stiffness; got %g)", NULL }

/* The groups xi, Zhat, Fs_hat, then the bistability of the spring. */
#define FRIC_CHECK_XI_ZHAT_FS                                               \
  { G_XI, ISO_CHECK_AFTER, ISO_REQ_NONNEG,                                  \
    "%s: damping ratio 'xi' must be >= 0 (got %g)", NULL },                 \
  { G_ZHAT, ISO_CHECK_AFTER, ISO_REQ_POSITIVE,                              \
    "%s: base amplitude 'Zhat' must be > 0 (got %g)", NULL },               \
  { G_FS, ISO_CHECK_AFTER, ISO_REQ_POSITIVE,                                \
    "%s: slip force 'Fs_hat' must be > 0 (got %g)", NULL },                 \
  { G_GAMMA, ISO_CHECK_AFTER, ISO_REQ_FN, NULL, fric_check_bistable }

/* Derivations of delta = L0/a and Zhat = Z/a after their partners, with
 * the partner's check. */
#define FRIC_DERIVE_DELTA                                                   \
  { G_DELTA, ISO_DERIVE_RATIO, 1.0, 1, 2, { P_L0, P_A }, NULL,              \
    ISO_REQ_POSITIVE, "%s: free length 'L0' must be > 0 (got %g)" }
#define FRIC_DERIVE_ZHAT                                                    \
  { G_ZHAT, ISO_DERIVE_RATIO, 1.0, 1, 2, { P_Z, P_A }, NULL,                \
    ISO_REQ_POSITIVE, "%s: base amplitude 'Z' must be > 0 (got %g)" }

#endif /* FRICTION_RESOLVE_H */
