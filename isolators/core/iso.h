/* isolators/core/iso.h -- vibration isolator models for libcont.
 *
 * Part of isocont.  Every model is a type (iso_model_type, one per file,
 * listed in the registry, models/iso_registry.c) that turns user settings --
 * dimensionless groups, SI physical parameters and named presets, in
 * any order, a later setting overriding an earlier one that fixes the
 * same quantity -- into an hb_system whose callbacks read the
 * dimensionless groups from the continuation parameter vector p.
 *
 * Messages: a function on an iso_model that fails records its message
 * in the object (iso_model_errmsg, kept until the next failure or
 * build) and its warning (iso_model_warning); no caller buffer.
 * Functions without an object to hold it -- iso_model_type_resolve,
 * which works on a constant type, and a type's resolve callbacks --
 * write into the caller's err / warn buffers.
 *
 * Parameter vector convention: p[0] = Omega (dimensionless excitation
 * frequency, omega / omega0), p[1..] = the model's dimensionless groups in
 * the order of iso_model_type.groups.  So any group can be the
 * continuation parameter (ip = its index) and the optimiser can change p
 * without rebuilding the model.
 */
#ifndef ISO_H
#define ISO_H

#include <stddef.h>
#include <stdio.h>
#include "cont.h"
#include "hb.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes of libiso, disjoint from libcont's (3 .. -11, also
 * returned by libiso) and libopt's (-201 ..); doc/errors.md lists them. */
enum
{
  ISO_EPARAM = -101,  /* a parameter is invalid: message names it        */
  ISO_EUNKNOWN = -102 /* unknown model, parameter or preset              */
};

/* Text of a status code of libiso or libcont (static; never NULL;
 * "unknown status" for other values). */
const char *iso_strerror (int status);

/* Kinds of parameter. */
enum
{
  ISO_GROUP = 0,    /* dimensionless group, an entry of p[]            */
  ISO_PHYSICAL = 1, /* SI physical parameter, mapped onto groups       */
  ISO_OPTION = 2    /* discrete option (e.g. taylor order), not in p[] */
};

/* Description of one parameter (static, owned by the model type). */
typedef struct
{
  const char *name; /* as used by --set NAME=VALUE                      */
  int kind;         /* ISO_GROUP / ISO_PHYSICAL / ISO_OPTION            */
  const char *unit; /* SI unit ("1" for dimensionless)                  */
  double def;       /* default value (NaN: derived, no default)         */
  const char *doc;  /* one line                                         */
} iso_param_info;

/* A named preset: a list of settings applied in order. */
typedef struct
{
  const char *name;     /* e.g. "table3-6"                                */
  const char *doc;      /* what it reproduces                             */
  const char *settings; /* "m=1,kv=18000,..." applied like --set          */
} iso_preset;

/* Output of a solution, for CSV/JSON and the optimiser. */
typedef struct
{
  double A1;        /* first-harmonic amplitude of the primary response:
                       T_a for base-excited isolators, |x1| for
                       force-excited oscillators                         */
  double phase_deg; /* phase of that harmonic (deg; wrapped to
                       (-180, 180]; callers unwrap along a branch)       */
  double xmax;      /* max over one period of |primary response| (same
                       normalisation as A1)                              */
  double Tr;        /* relative transmissibility |U1| / Zhat (NaN if not
                       base-excited)                                     */
  double mean;      /* harmonic 0 of the primary response (0 if absent) */
} iso_output;

typedef struct iso_model iso_model;

/* The interface every model file implements. */
typedef struct iso_model_type
{
  const char *name;                 /* "qzs", "friction2", ...         */
  const char *doc;                  /* one paragraph                   */
  size_t nparams;
  const iso_param_info *params;     /* groups first, then physical,
                                       then options                    */
  size_t ngroups;                   /* ISO_GROUP entries (= np - 1)    */
  size_t npresets;
  const iso_preset *presets;
  int base_excited;                 /* 1: A1 is T_a (needs "Zhat")     */
  unsigned default_flags;           /* HB_ALL or HB_ODD                */
  size_t default_nt_min;            /* minimum AFT samples (friction)  */
  /* Computes the groups g[0..ngroups-1] and options opt[] (one per
   * ISO_OPTION entry, in table order) from the ordered settings
   * (names[i], values[i]), starting from the defaults; validates them.
   * On error writes a message naming the parameter into err (size
   * errlen) and returns ISO_EPARAM or ISO_EUNKNOWN; warnings (e.g.
   * Fs <= m g) go into warn (size errlen, "" if none).  The built-in
   * types leave this NULL and describe their resolve by a table instead
   * (type_data, resolve_t = iso_resolve_table, iso_resolve.h). */
  int (*resolve) (size_t nset, const char *const names[],
                  const double values[], double g[], double opt[],
                  char *err, char *warn, size_t errlen);
  /* Fills sys for the resolved groups/options; 'data' is a model-owned
   * block of size data_size (allocated by iso_model_alloc) for
   * callbacks' constant data (options, scales). */
  size_t data_size;
  int (*system) (const double g[], const double opt[], void *data,
                 hb_system *sys);
  /* Output of solution X at p on plan hp. */
  int (*output) (const hb_plan *hp, const double X[], const double p[],
                 const void *data, iso_output *out);
  /* Optional time-domain steady state at p (p[0] = Omega) from state y
   * (model-defined length, *ny), for models that td_steady cannot
   * integrate (hysteresis); NULL: td_steady on the hb_system is used. */
  int (*integrate) (const void *data, const double p[], const hb_plan *hp,
                    double y[], double X[]);
  size_t nstate;                    /* length of y for 'integrate'     */
  /* Optional: natural frequency / reference frequency omega0 (rad/s) so
   * physical frequencies can be reported; NaN if not defined. */
  double (*omega0) (size_t nset, const char *const names[],
                    const double values[]);
  /* Default Omega range [W0, W1] of an FRF for this model (where its
   * resonance lies for the presets); {0, 0}: the driver's default. */
  double default_range[2];
  /* ---- run-time types (e.g. system files, nsys.h) ---------------------
   * Trailing fields, so positional initialisers of the built-in types
   * stay valid (they leave these NULL).  type_data is the type's own
   * constant data (e.g. its nsys); when resolve_t / system_t are
   * non-NULL they are used instead of resolve / system (which may then
   * be NULL) and receive the type itself.  Callers dispatch through
   * iso_model_type_resolve / iso_model_type_system. */
  const void *type_data;
  int (*resolve_t) (const struct iso_model_type *T, size_t nset,
                    const char *const names[], const double values[],
                    double g[], double opt[], char *err, char *warn,
                    size_t errlen);
  int (*system_t) (const struct iso_model_type *T, const double g[],
                   const double opt[], void *data, hb_system *sys);
  /* Optional (trailing, NULL: always default_flags): the harmonic set
   * the model needs at the groups g and options opt -- HB_ALL when the
   * response loses the symmetry u -> -u, theta -> theta + pi that the
   * odd set assumes (a constant load such as a load deviation, even
   * powers, a one-sided element), else default_flags.  When it answers
   * HB_ALL for such a reason it writes the reason, one sentence naming
   * the parameter or element, into why (size len; "" otherwise).
   * Dispatched by iso_model_type_flags; doc/methods.md, "The harmonic
   * set a model needs". */
  unsigned (*flags_t) (const struct iso_model_type *T, const double g[],
                       const double opt[], char *why, size_t len);
} iso_model_type;

/* Resolves settings for type T: resolve_t (T, ...) when set, else
 * resolve (...); same contract as iso_model_type.resolve.  CONT_EINVAL
 * if T has neither. */
int iso_model_type_resolve (const iso_model_type *T, size_t nset,
                            const char *const names[], const double values[],
                            double g[], double opt[], char *err, char *warn,
                            size_t errlen);
/* Fills sys for type T: system_t (T, ...) when set, else system (...).
 * CONT_EINVAL if T has neither. */
int iso_model_type_system (const iso_model_type *T, const double g[],
                           const double opt[], void *data, hb_system *sys);
/* The harmonic set (HB_ALL or HB_ODD) type T needs at groups g and
 * options opt: flags_t (T, ...) when set, else T->default_flags (why
 * then ""); why (may be NULL, size len) receives the reason when the
 * model needs all harmonics because its response is asymmetric, else
 * "".  HB_ALL for T == NULL. */
unsigned iso_model_type_flags (const iso_model_type *T, const double g[],
                               const double opt[], char *why, size_t len);

/* The parameter of type T that name stands for: name itself when T has
 * a parameter of that name, else the parameter name is an alias of (e.g.
 * "zeta" for the damping ratio "xi"; `isocont models` lists them), else
 * NULL.  Returns a static string of T or name itself. */
const char *iso_model_type_param_name (const iso_model_type *T,
                                       const char *name);

/* Alias i (0, 1, ...) of a parameter of type T, with *param (if not NULL)
 * set to the parameter it stands for; NULL after the last alias.  Static
 * strings of T. */
const char *iso_model_type_alias (const iso_model_type *T, size_t i,
                                  const char **param);

/* "Did you mean": the entry of cand[0..n-1] nearest to the misspelt word
 * by edit distance (Levenshtein, letters compared without case), if it
 * is within about one edit per three characters of word; NULL if none is
 * (or word is one of them).  Returns an entry of cand. */
const char *iso_suggest (const char *word, const char *const cand[],
                         size_t n);

/* ---- Input files ----------------------------------------------------- */

/* The bound iso_input_read applies when given max_bytes 0 (256 MiB). */
#define ISO_INPUT_MAX_BYTES ((size_t) 256 << 20)

/* Reads the whole input file path into a NUL-terminated buffer *text
 * (*len bytes; the caller frees it with free()).  Refuses directories,
 * devices and sockets, files larger than max_bytes (0: ISO_INPUT_MAX_BYTES;
 * pipes and FIFOs are read up to that bound) and text with a NUL byte, so
 * that no input makes a reader loop or allocate without end.  Returns
 * CONT_OK, CONT_EINVAL (the message, naming path, in err) or
 * CONT_ENOMEM; *text is NULL on error. */
int iso_input_read (const char *path, size_t max_bytes, char **text,
                    size_t *len, char *err, size_t errlen);

/* The file path read as iso_input_read and opened as a stream over the
 * text for line-by-line parsing.  Returns the stream (fclose it, then
 * free *buf), or NULL with the message in err (*buf is then NULL). */
FILE *iso_input_open (const char *path, size_t max_bytes, char **buf,
                      char *err, size_t errlen);

/* ---- Registry -------------------------------------------------------- */
size_t iso_model_count (void);
const iso_model_type *iso_model_nth (size_t i);
/* NULL if no model has that name. */
const iso_model_type *iso_model_lookup (const char *name);

/* ---- Instances ------------------------------------------------------- */

/* Allocates an instance of type T with no settings yet (defaults).
 * Returns NULL on allocation failure. */
iso_model *iso_model_alloc (const iso_model_type *T);
void iso_model_free (iso_model *m); /* NULL-safe */

/* Records a setting NAME=VALUE (applied in order at iso_model_build); an
 * alias (iso_model_type_param_name) is recorded as its parameter.
 * Returns CONT_OK, ISO_EUNKNOWN (no such parameter; the message suggests
 * the nearest name), CONT_EINVAL (value
 * not finite, name too long) or CONT_ENOMEM, with the message in
 * iso_model_errmsg. */
int iso_model_set (iso_model *m, const char *name, double value);

/* Parses "NAME=VALUE" and records it; errors as iso_model_set, and
 * CONT_EINVAL for a malformed assignment. */
int iso_model_set_str (iso_model *m, const char *assignment);

/* Records all settings of a named preset.  ISO_EUNKNOWN if no such;
 * errors of its settings as iso_model_set_str. */
int iso_model_preset (iso_model *m, const char *preset);

/* Resolves the settings and builds the hb_system.  Returns CONT_OK or an
 * error with the message in iso_model_errmsg. */
int iso_model_build (iso_model *m);

const iso_model_type *iso_model_type_of (const iso_model *m);
const hb_system *iso_model_system (const iso_model *m); /* after build */
/* p vector (np = 1 + ngroups): p[0] = Omega (set to 1), then the groups. */
const double *iso_model_p (const iso_model *m);
size_t iso_model_np (const iso_model *m);
/* Names of p[]: "Omega", then the group names. */
const char *const *iso_model_pnames (const iso_model *m);
/* Index of a group in p[] by name or alias ((size_t)-1 if none). */
size_t iso_model_pindex (const iso_model *m, const char *name);
const double *iso_model_options (const iso_model *m);
/* The settings recorded on m, in order (presets expanded, aliases as
 * their parameters): *names and *values (either may be NULL) point at
 * m's arrays, valid until the next setting; returns their count. */
size_t iso_model_settings (const iso_model *m, const char *const **names,
                           const double **values);
/* The message of the last failure of a function on m ("no model" for
 * NULL); owned by m, valid until its next call. */
const char *iso_model_errmsg (const iso_model *m);
/* The warning of the last iso_model_build ("" if none; e.g. a quantity
 * set twice to different values by iso_model_set, by its name or an
 * alias, outside a preset); owned by m. */
const char *iso_model_warning (const iso_model *m);

/* Output of a solution (delegates to the type's 'output'). */
int iso_model_output (const iso_model *m, const hb_plan *hp,
                      const double X[], const double p[], iso_output *out);

/* Time-domain steady state (type's integrate, or td_steady) at p from y;
 * y has iso_model_nstate(m) values. */
int iso_model_integrate (const iso_model *m, const double p[],
                         const hb_plan *hp, double y[], double X[]);
size_t iso_model_nstate (const iso_model *m);

/* The harmonic set the built model m needs at its parameters
 * (iso_model_type_flags at iso_model_p (m) + 1, decided by
 * iso_model_build): what iso_frf_params.flags = -1 uses.  The type's
 * default_flags if m is not built; HB_ALL for m == NULL. */
unsigned iso_model_flags (const iso_model *m);
/* Why m needs all harmonics (one sentence naming the parameter or
 * element that makes its response asymmetric, e.g. a load deviation),
 * "" when nothing does; owned by m, valid until its next build.  Callers
 * compare iso_model_flags with the type's default_flags to tell a set
 * chosen for the user from the default. */
const char *iso_model_flags_reason (const iso_model *m);

/* Static equilibrium as the start of a harmonic-balance solve
 * (doc/methods.md, "The harmonic set a model needs"): on a plan with
 * harmonic 0 (HB_ALL), solves the harmonic-0 rows of R(X, p) = 0,
 *   R_0(c0) = K c0 + mean over theta of f(q(theta)) - F_0 = 0,
 * for the means c0 (one per DOF) with the other coefficients of X held
 * at their values (X = 0: the static deflection under the constant
 * loads), by Newton regularised with mu I, mu adapted to decrease |R_0|
 * (so it also leaves a point of zero stiffness such as an exact QZS
 * spring at rest); skipped when |R_0| is already negligible against |R|.
 * If the mean block of dR/dX is then singular (zero stiffness at rest
 * without a load), one step (dR/dX + mu P_0) d = -R of all coefficients
 * (P_0: the mean rows) is added when it lowers max |R|.  X (hb_plan_size
 * values) is changed only on success.  Returns CONT_OK (also: nothing to
 * do, no harmonic 0 in the plan), CONT_ENOCONV (X unchanged),
 * CONT_ENOMEM, or a callback's status. */
int iso_static_guess (hb_model *hm, const double p[], double X[]);

/* ---- Output helpers for model files ----------------------------------- */

/* Base-excited SDOF model with relative displacement u^ (DOF 0) and base
 * z^ = Zhat sin(theta) (doc/models.md): A1 = T_a = sqrt(a1^2 + (b1 + Zhat)^2) /
 * Zhat, phase_deg = atan2(a1, b1 + Zhat) in degrees, xmax = max |u^ + z^|
 * / Zhat, Tr = sqrt(a1^2 + b1^2) / Zhat, mean = u0 / Zhat.  Returns
 * CONT_OK or CONT_EINVAL (Zhat <= 0, no first harmonic). */
int iso_output_base_excited (const hb_plan *hp, const double X[],
                             double Zhat, iso_output *out);

/* Force-excited SDOF model, force F cos(theta): A1 = sqrt(a1^2 + b1^2),
 * phase_deg = atan2(-b1, a1) in degrees, xmax = max |x|, Tr = NaN,
 * mean = x0. */
int iso_output_force_excited (const hb_plan *hp, const double X[],
                              iso_output *out);

#ifdef __cplusplus
}
#endif

#endif /* ISO_H */
