/* isolators/core/iso_resolve.h -- the table-driven resolve of a model's
 * settings: ordered NAME=VALUE settings (from --set and presets) ->
 * dimensionless groups g[] and options opt[].
 *
 * Part of isocont.  Internal to libiso: the interface between the model
 * files and the generic resolver of iso_resolve.c (not installed).
 *
 * A model type describes its resolve with a table (iso_resolve_spec) and
 * points its type_data at it, with resolve_t = iso_resolve_table.  The
 * generic code then
 *   1. starts every table entry from its default (iso_param_info.def),
 *   2. reads the settings in order (a later one overrides an earlier one
 *      of the same name); an unknown name or, if the spec says so, a
 *      non-finite value stops it; ISO_CHECK_SET checks test each value
 *      as it is read,
 *   3. runs the ISO_CHECK_ALWAYS and ISO_CHECK_IF_SET checks, in table
 *      order,
 *   4. derives each group of the derivation table from its physical
 *      parameters when one of its trigger parameters was set after the
 *      group itself ("the latest setting wins") and every dependency has
 *      a value (set, or a finite default), checking the first
 *      dependency first when the entry says so,
 *   5. runs the ISO_CHECK_AFTER checks on the final values,
 *   6. copies the groups (the first ngroups table entries) to g[] and
 *      the options (the ISO_OPTION entries, in table order) to opt[],
 *      and lets the spec's warn callback write a warning.
 * Messages are printf formats of (model name, value).  Errors return
 * ISO_EUNKNOWN (unknown name) or ISO_EPARAM, with the message in err. */
#ifndef ISO_RESOLVE_H
#define ISO_RESOLVE_H

#include <stddef.h>
#include "iso.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most dependencies of one derived group. */
#define ISO_RESOLVE_MAXDEP 4

/* When a check runs. */
enum
{
  ISO_CHECK_SET = 1, /* on each setting of the parameter, while reading  */
  ISO_CHECK_ALWAYS,  /* on the value (default or set), before deriving   */
  ISO_CHECK_IF_SET,  /* on the value before deriving, if it was set      */
  ISO_CHECK_AFTER    /* on the final value, after the derivations        */
};

/* What a check requires of the value x. */
enum
{
  ISO_REQ_NONE = 0,       /* nothing (a derivation without a check)      */
  ISO_REQ_POSITIVE,       /* x > 0                                       */
  ISO_REQ_NONNEG,         /* x >= 0                                      */
  ISO_REQ_ABOVE1,         /* x > 1                                       */
  ISO_REQ_UNIT,           /* 0 < x < 1                                   */
  ISO_REQ_FINITE,         /* x finite                                    */
  ISO_REQ_POSITIVE_FINITE, /* x > 0 and finite                           */
  ISO_REQ_NONNEG_FINITE,  /* x >= 0 and finite                           */
  ISO_REQ_BOOL,           /* x = 0 or x = 1                              */
  ISO_REQ_FN              /* the check's fn decides                      */
};

/* A check the values must pass, else the message is written (fmt, with
 * the model name and the value, or fn's own). */
typedef struct
{
  size_t param; /* table index of the value checked                    */
  int when;     /* ISO_CHECK_*                                         */
  int req;      /* ISO_REQ_*                                           */
  const char *fmt; /* message: printf format of (model name, value)    */
  /* ISO_REQ_FN: tests the table values v[] of model 'model' (its
   * name); returns 0 if they pass, else writes the message into err
   * (size errlen) and returns 1. */
  int (*fn) (const char *model, const double v[], char *err, size_t errlen);
} iso_check;

/* How a derived group is computed from the table values v[]. */
enum
{
  ISO_DERIVE_RATIO = 1, /* coef v[dep0] / v[dep1]                      */
  ISO_DERIVE_ROOT,      /* v[dep0] / (coef sqrt (v[dep1] v[dep2]))     */
  ISO_DERIVE_FN         /* fn (v)                                      */
};

/* A group derived from physical parameters. */
typedef struct
{
  size_t group;  /* table index of the group                           */
  int kind;      /* ISO_DERIVE_*                                       */
  double coef;   /* factor of RATIO and ROOT                           */
  size_t ntrig;  /* dep[0 .. ntrig-1] trigger the derivation           */
  size_t ndep;   /* dependencies (triggers first, then scales)         */
  size_t dep[ISO_RESOLVE_MAXDEP]; /* table indices                     */
  double (*fn) (const double v[]); /* ISO_DERIVE_FN                    */
  int req;       /* ISO_REQ_* on v[dep[0]] before deriving             */
  const char *fmt; /* its message (model name, value)                  */
} iso_derivation;

/* Another name accepted for a parameter (e.g. "zeta" for "xi"): a
 * setting, continuation parameter or variable of that name means the
 * parameter. */
typedef struct
{
  const char *alias; /* the other name                                 */
  const char *name;  /* the parameter's table name                      */
} iso_param_alias;

/* The resolve of one model type (its type_data). */
typedef struct
{
  /* message of a non-finite value, printf format of (model name,
   * parameter name); NULL: values are not tested for finiteness */
  const char *nonfinite;
  int nonfinite_first;  /* 1: tested before the name is looked up      */
  size_t nchecks;
  const iso_check *checks;   /* in the order they run                  */
  size_t nderive;
  const iso_derivation *derive; /* in the order they run               */
  /* Optional warning from the final values v[] (warn of size len holds
   * "" on entry). */
  void (*warn) (const double v[], char *warn, size_t len);
  size_t naliases;
  const iso_param_alias *aliases; /* other names of parameters          */
  /* Optional: where the plausibility check of SI input finds its values
   * (iso_si_fields); its warnings are appended after those of warn. */
  const struct iso_si_fields *si;
} iso_resolve_spec;

/* The table indices (into T->params; groups first, so a group's table
 * index is its index in g[]) of the values the plausibility check of an
 * isolator in SI units reads (iso_si_isolator_warn): the physical m, kv,
 * L0, a and Z, the group Zhat, and the group w_hat or (size_t) -1 when the
 * model has no load deviation. */
typedef struct iso_si_fields
{
  size_t m, kv, L0, a, Z;
  size_t Zhat, w_hat;
} iso_si_fields;

/* Standard gravity (m/s^2) of the static-equilibrium checks. */
#define ISO_G0 9.80665

/* What the plausibility check of an isolator in SI units looks at
 * (iso_si_isolator_warn). */
typedef struct
{
  const char *model;
  double m, kv, L0, a; /* the physical values in effect (kg, N/m, m, m)  */
  int si;              /* 1: m, kv, L0 or a was set and (m, kv, L0, a)
                          are not those of one of the model's presets
                          (the thesis's cases, doc/models.md: they do not
                          satisfy the static equilibrium; exempt)        */
  double Zhat;         /* the final Z/a                                  */
  double Z;            /* Z (m) if it was set, else NaN                  */
  double w_hat;        /* the final w_hat; NaN: the model has none       */
  int w_hat_set;       /* 1: w_hat was set (the user chose the load)     */
} iso_si_isolator;

/* Plausibility warnings of an isolator whose vertical spring kv carries
 * the weight at the equilibrium where the horizontal springs have the
 * length a (doc/models.md, "Plausibility warnings for SI input"):
 *   static equilibrium  kv x0 = m g,  x0 = sqrt(L0^2 - a^2): when the
 *     settings are SI and m g / (kv x0) differs from w_hat (1 for models
 *     without it) by more than 1 %, the load ratio it implies, offered as
 *     "set w_hat=..." (models with w_hat), kv=... or L0=...;
 *   geometry  Zhat >= 1: the base amplitude reaches the spring length a.
 * Each warning is appended to warn (len bytes, "; " between). */
void iso_si_isolator_warn (const iso_si_isolator *s, char *warn, size_t len);

/* 1 if every preset setting of T named in which[] (NULL-terminated) of
 * some preset equals vals[] (same order) and that preset sets them all. */
int iso_preset_matches (const iso_model_type *T, const char *const which[],
                        const double vals[]);

/* 1 if one of the NULL-terminated names which[] is among names[0..nset-1]. */
int iso_settings_have (size_t nset, const char *const names[],
                       const char *const which[]);

/* The resolve_t of a table-driven type T (T->type_data is its
 * iso_resolve_spec); the contract of iso_model_type.resolve.  err and
 * warn may be NULL. */
int iso_resolve_table (const iso_model_type *T, size_t nset,
                       const char *const names[], const double values[],
                       double g[], double opt[], char *err, char *warn,
                       size_t errlen);

/* Index of the parameter called name in params[0..n-1], (size_t) -1 if
 * none or name is NULL (aliases are not looked at: see
 * iso_model_type_param_name). */
size_t iso_param_find (const iso_param_info *params, size_t n,
                       const char *name);

/* The message of an unknown parameter name of type T into err (size
 * errlen): "<prefix>'name'" followed by " (did you mean 'x'?)" when a
 * parameter or alias of T is near it (iso_suggest) and by suffix. */
void iso_param_unknown (const iso_model_type *T, const char *prefix,
                        const char *name, const char *suffix, char *err,
                        size_t errlen);

/* The values the settings leave in the table params[0..n-1]: v[i] is the
 * last value set for params[i], else its default.  Unknown or NULL names
 * are skipped. */
void iso_param_values (const iso_param_info *params, size_t n, size_t nset,
                       const char *const names[], const double values[],
                       double v[]);

#ifdef __cplusplus
}
#endif

#endif /* ISO_RESOLVE_H */
