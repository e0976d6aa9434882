/* isolators/models/iso_rubber.h -- functions of the rubber isolator model
 * that go beyond the iso_model interface (doc/models.md, "rubber").
 *
 * Part of isocont.
 */
#ifndef ISO_RUBBER_H
#define ISO_RUBBER_H

#include "hb.h"
#include "iso.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Amplitude U = a |u_1| (mm) of the rubber-model solution X on plan hp
 * (m must be a built "rubber" instance) into *U_mm, and the upper end of
 * the fitted range (option U_fit, mm) into *U_fit (either may be NULL).
 * Returns 0 when U <= U_fit, 1 when the solution lies beyond the range of
 * the measurements (the model extrapolates: warn), CONT_EINVAL otherwise. */
int iso_rubber_amplitude_mm (const iso_model *m, const hb_plan *hp,
                             const double X[], double *U_mm, double *U_fit);

#ifdef __cplusplus
}
#endif

#endif /* ISO_RUBBER_H */
