/* isolators/elements/contact.c -- the unilateral spring with a gap (end
 * stop, snubber): penalty stiffness and optional damping while in
 * contact.
 *
 * Part of isocont.  See elements.h for the law. */
#include "elements.h"

double
elem_contact (double k, double c, double gap, int sides, double r, double v,
              double *dfr, double *dfv)
{
  double d = 0.0;
  int on = 0;
  if (sides != ELEM_CONTACT_NEG && r > gap)
    d = r - gap, on = 1;
  else if (sides != ELEM_CONTACT_POS && r < -gap)
    d = r + gap, on = 1;
  if (dfr)
    *dfr = on ? k : 0.0;
  if (dfv)
    *dfv = on ? c : 0.0;
  return on ? k * d + c * v : 0.0;
}
