/* isolators/io/iso_io.h -- the file readers: system files (doc/systems.md)
 * and six-DOF mount files (examples/mount, doc/mount-nonlinear.md).
 *
 * Part of isocont (libiso).  Both JSON readers read their nonlinear
 * elements with one table of element forms (the same types, keys,
 * defaults, ranges and messages; a mount file gives numbers only, as it
 * declares no parameters, and an element on a mount axis holds at most
 * ISO_MOUNT_NL_MAXTERMS polynomial terms).  Every error names the
 * source, line, column and key path of what it refuses:
 *   system files  "FILE:LINE:COL: key PATH: message",
 *   mount files   "FILE:LINE:COL: key 'PATH': message".
 * A reader creates its object, so a failure has no object to keep its
 * message in: the readers write it into the caller's err buffer (size
 * errlen; NULL or 0 writes nothing).  Nothing here prints, exits or
 * aborts.
 */
#ifndef ISO_IO_H
#define ISO_IO_H

#include <stddef.h>

#include "mount6.h"
#include "nsys.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- system files (nsys_json.c) ------------------------------------------ */

/* Reads a system file (see doc/systems.md for the format; a file whose
 * top level has "isolators" is a mount file, read by
 * iso_mount_nsys_read_string).  On error returns ISO_EPARAM (or
 * CONT_ENOMEM) with "FILE:LINE:COL: key PATH: message" in err.  *out
 * owned by the caller (nsys_free). */
int nsys_read_file (const char *path, nsys **out, char *err, size_t errlen);
/* Same from a NUL-terminated text; source names it in messages. */
int nsys_read_string (const char *text, const char *source, nsys **out,
                      char *err, size_t errlen);

/* ---- mount files (mount6_json.c) ----------------------------------------- */

/* Reads a mount system from JSON text (see the files in examples/mount):
 *   {"body": {"mass": M, "inertia": {"Ixx",..,"Ixz"}},
 *    "isolators": [{"name", "position": [3], "stiffness": [3] | k,
 *                   "loss_factor": eta | [3],
 *                   "orientation": {"zyx_deg": [psi, theta, phi]} |
 *                                  {"axes": [[P],[Q],[R]]},
 *                   "table": {"freq_hz": [..], "stiffness": [..],
 *                             "loss_factor": [..]},
 *                   "damping": c | [3] (viscous, N s/m; nonlinear system
 *                              only),
 *                   "nonlinear": {"P"|"Q"|"R": element | [elements]}},
 *                  ...],
 *    "points": [{"name", "position": [3]}, ...]}
 * (elements and the top-level "frf" block: iso_mount_nsys_read_string;
 * an axis with a nonlinear spring gets k = its tangent stiffness) and
 * validates it (iso_mount_validate; a singular K is accepted when
 * nonlinear springs carry the load, e.g. exact QZS).  'source' names the
 * input in messages (file name, may be NULL).  On success *out owns a
 * new system (free with iso_mount_free); on error *out = NULL, err holds
 * a message with line, column and key, and the return is ISO_EPARAM (or
 * CONT_ENOMEM). */
int iso_mount_read_string (const char *text, const char *source,
                           iso_mount **out, char *err, size_t errlen);

/* The same from a file (CONT_EINVAL with a message if unreadable). */
int iso_mount_read_file (const char *path, iso_mount **out, char *err,
                         size_t errlen);

/* Reads a mount file (iso_mount_read_string; per isolator optional
 * "damping": c | [cP, cQ, cR] and "nonlinear": {"P"|"Q"|"R": element |
 * [element, ...]}) with its top-level "frf" block:
 *   {"base_axis": "x"|"y"|"z", "base_amplitude": Z (m, required),
 *    "form": "cos"|"sin", "output": {"point": NAME | "cg", "axis": "z"},
 *    "normalise": true|false, "harmonics": "all"|"odd",
 *    "range_hz": [f0, f1] | "range": [W0, W1] (rad/s)}
 * (see doc/mount-nonlinear.md), and builds the system (iso_mount_nsys).
 * Errors name source:line:col and the key.  *out owned by the caller
 * (nsys_free).  Returns CONT_OK, ISO_EPARAM or CONT_ENOMEM. */
int iso_mount_nsys_read_string (const char *text, const char *source,
                                nsys **out, char *err, size_t errlen);

/* The same from a file (CONT_EINVAL with a message if unreadable). */
int iso_mount_nsys_read_file (const char *path, nsys **out, char *err,
                              size_t errlen);

/* The system-file "type" of element kind NSYS_* ("jenkins", "contact",
 * ...; "qzs" is read as "hslds"), or NULL for an unknown kind.  A static
 * string. */
const char *iso_elem_type_name (int kind);

#ifdef __cplusplus
}
#endif

#endif /* ISO_IO_H */
