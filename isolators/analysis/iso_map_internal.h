/* isolators/analysis/iso_map_internal.h -- helpers shared by the iso_map_*.c and
 * iso_sweep.c sources (not installed).
 *
 * Part of isocont.  Licence: GPL (as GSL). */
#ifndef ISO_MAP_INTERNAL_H
#define ISO_MAP_INTERNAL_H

/* Monotonic wall-clock time in seconds. */
double iso_map_now (void);

#endif /* ISO_MAP_INTERNAL_H */
