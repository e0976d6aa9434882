/* cli/out.h -- output writers of the isocont tool (private to cli/).
 *
 * Part of isocont.  CSV (one row per continuation point), a JSON summary
 * (jansson) and a gnuplot plot script rendered when gnuplot is present.
 * Every writer returns 0 on success or -1 with a message in err (size
 * errlen). */
#ifndef ISOCONT_CLI_OUT_H
#define ISOCONT_CLI_OUT_H

#include <stddef.h>
#include "iso.h"
#include "iso_frf.h"

/* What was run, for the JSON summary and plot titles. */
typedef struct
{
  const iso_model *model;
  const iso_frf_params *par;
  const hb_plan *hp;
  const char *stability; /* "hill", "monodromy" or "none" */
} cli_run_info;

/* Event label of point i: "" (regular), "peak" (a located maximum),
 * "fold", "PD", "NS", "BP", "stab", "user" (a located minimum). */
const char *cli_point_label (const iso_frf_result *r, size_t i);

/* CSV: header Omega,A1,phase_deg,xmax,stable,event, then, if coeffs, one
 * column per harmonic coefficient (c0, a1, b1, ... for one DOF; c0_i,
 * a1_i, ... for more).  stable is 1, 0, or -1 (not computed). */
int cli_write_csv (const char *path, const iso_frf_result *r,
                   const hb_plan *hp, int coeffs, char *err, size_t errlen);

/* JSON summary to path ("-" = stdout). */
int cli_write_json (const char *path, const cli_run_info *info,
                    const iso_frf_result *r, char *err, size_t errlen);

/* Writes the gnuplot script beside the image (FILE.png -> FILE.gp; the
 * terminal follows the extension, .png or .svg) with the branch inline
 * (stable solid, unstable dashed, folds and peak marked), then renders it
 * with GNUPLOT_PATH if that is executable.  *rendered is set to 1 when the
 * image was produced.  Returns 0, or -1 on error (bad extension, I/O,
 * gnuplot failure). */
int cli_write_plot (const char *image, const cli_run_info *info,
                    const iso_frf_result *r, int *rendered, char *err,
                    size_t errlen);

/* ---- shared argument helpers (common.c) -------------------------------- */

/* One --set NAME=VALUE or --preset NAME, in command-line order. */
typedef struct
{
  int is_preset;
  const char *arg;
} cli_setting;

/* Option value: "--opt VALUE" (advances *i) or "--opt=VALUE".  Returns the
 * value, or NULL if arg is not opt (or the value is missing: then *missing
 * is set to 1). */
const char *cli_optval (int argc, char **argv, int *i, const char *opt,
                        int *missing);

/* Strict number parsers: return 0 and the value, or -1 (message printed
 * on stderr naming what). */
int cli_parse_double (const char *s, const char *what, double *v);
int cli_parse_size (const char *s, const char *what, size_t *v);
/* "W0:W1" with finite W0 < W1, W0 >= 0. */
int cli_parse_range (const char *s, double *w0, double *w1);

/* Looks up the model, applies the settings in order and builds it; on
 * error prints "isocont CMD: message" on stderr and returns NULL.  A
 * warning of the model is printed too. */
iso_model *cli_make_model (const char *cmd, const char *name,
                           const cli_setting *set, size_t nset);

/* Creates the directory part of path if missing (one level, like mkdir).
 * Returns 0 or -1. */
int cli_ensure_dir (const char *path);

#endif /* ISOCONT_CLI_OUT_H */
