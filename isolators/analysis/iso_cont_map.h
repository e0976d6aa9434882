/* isolators/analysis/iso_cont_map.h -- (private) the map q -> p(q) of a
 * continuation in a model parameter and the cont_model that continues
 * R(X, p(q)) = 0 in q (see iso_cont.h).
 *
 * Part of isocont. */
#ifndef ISO_CONT_MAP_H
#define ISO_CONT_MAP_H

#include <stddef.h>
#include "cont.h"
#include "flq.h"
#include "hb.h"
#include "iso.h"

/* The map and the wrapped model.  The wrapped model has the np model
 * parameters and q as p[np] (ip = np); its callbacks map p[np] to the
 * model's p and call the harmonic-balance model's. */
typedef struct
{
  const iso_model *m;
  const iso_model_type *T;
  const hb_plan *hp;
  cont_model base;       /* R of the model (hb_model_cont)              */
  size_t n, np, iq;      /* iq: index of the group, (size_t) -1 for a
                            physical parameter                           */
  double omega, omega_phys, w0; /* w0: omega0 of a group continuation    */
  size_t nset;           /* settings of the model (physical: + NAME = q) */
  const char **names;
  double *values;
  double *g, *opt, *opt0; /* resolved groups and options, model options  */
  double qlast;          /* the last q mapped (NaN: none)                */
  double *plast;         /* its p (np values)                            */
  double *xs, *ps, *pe;  /* scratch: n, np, np + 1                       */
  flq_ctx fctx;          /* stability of the model                       */
  char err[256];         /* why the last map failed                      */
} iso_cont_map;

/* Sets c up for m (built), its hb model hm and the parameter name at
 * (omega, omega_phys).  Returns CONT_OK, ISO_EUNKNOWN, ISO_EPARAM (an
 * option or Omega) or CONT_ENOMEM; message in c->err.  Free with
 * iso_cont_map_close (also after a failure). */
int iso_cont_map_open (iso_cont_map *c, const iso_model *m, hb_model *hm,
                       const char *name, double omega, double omega_phys);
void iso_cont_map_close (iso_cont_map *c);

/* The model's parameter vector at q: a view valid until the next call.
 * NULL when q is outside the type's domain (resolve failed, or an option
 * changed; message in c->err). */
const double *iso_cont_map_p (iso_cont_map *c, double q);

/* The wrapped model (stability and the A1 maximum test set when stab /
 * peaks). */
void iso_cont_map_model (iso_cont_map *c, int stab, int peaks,
                         cont_model *cm);

#endif /* ISO_CONT_MAP_H */
