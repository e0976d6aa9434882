/* cli/out.h -- output writers of the isocont tool (private to cli/).
 *
 * Part of isocont.  CSV (one row per continuation point), a JSON summary
 * (jansson) and a gnuplot plot script rendered when gnuplot is present.
 * Every writer returns 0 on success or -1 with a message in err (size
 * errlen). */
#ifndef ISOCONT_CLI_OUT_H
#define ISOCONT_CLI_OUT_H

#include <stddef.h>
#include <stdio.h>
#include <jansson.h>
#include "atomic.h"
#include "iso.h"
#include "iso_frf.h"

/* What was run, for the JSON summary and plot titles. */
typedef struct
{
  const iso_model *model;
  const iso_frf_params *par;
  const hb_plan *hp;
  const char *stability; /* "hill", "monodromy" or "none" */
  const char *model_file; /* the system file of --model, or NULL */
  const iso_frf_auto_info *range_auto; /* --range auto: what it did; NULL */
} cli_run_info;

/* Where a peak lies, for the outputs: "maximum", "grid", "range end", or
 * for the end of a stable part "fold", "stability change", the event's
 * name ("NS", "PD", "BP") or "stability boundary" (between two points).
 * where: ISO_FRF_PEAK_*, type: the mark's cont_event. */
const char *cli_peak_where (int where, int type);

/* Event label of point i: "" (regular), "peak" (a located maximum),
 * "fold", "PD", "NS", "BP", "stab", "user" (a located minimum). */
const char *cli_point_label (const iso_frf_result *r, size_t i);

/* CSV: header Omega,A1,phase_deg,xmax,stable,event, then, if coeffs, one
 * column per harmonic coefficient (c0, a1, b1, ... for one DOF; c0_i,
 * a1_i, ... for more).  stable is 1, 0, or -1 (not computed). */
int cli_write_csv (const char *path, const iso_frf_result *r,
                   const hb_plan *hp, int coeffs, char *err, size_t errlen);

/* The same with, when m is a system model (nsys_of_type) and r has the
 * coefficients, the first harmonic of every DOF after the event column:
 * A1_<dof>,phase_<dof> (nsys_dof_amplitudes, normalised like A1).  m NULL
 * is cli_write_csv. */
int cli_write_csv_dofs (const char *path, const iso_frf_result *r,
                        const hb_plan *hp, int coeffs, const iso_model *m,
                        char *err, size_t errlen);

/* JSON summary to path ("-" = stdout); for a system model it also names
 * the output ("output") and the file ("model_file"). */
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

/* ---- Omega ranges (doc/methods.md, "Ranges") ----------------------- */

/* "W0:W1" with finite 0 < W0 < W1: an Omega range (at Omega = 0 there is
 * no vibration to balance).  Returns 0 or -1 (message on stderr). */
int cli_parse_omega_range (const char *s, double *w0, double *w1);

/* Destination of cli_opt_omega_range: W0, W1 and, when "auto" is
 * accepted, the flag it sets (NULL: "auto" is refused). */
typedef struct
{
  double *w0, *w1;
  int *is_auto;
} cli_omega_range;

/* Option handler (cli_opt_fn of args.h) of --range W0:W1|auto: dst is a
 * cli_omega_range; "W0:W1" by cli_parse_omega_range clears *is_auto. */
struct cli_args;
struct cli_opt;
int cli_opt_omega_range (const struct cli_args *A, const struct cli_opt *o,
                         const char *val, const char *word);

/* The model type's default Omega range (iso_model_type.default_range)
 * into *w0, *w1 when it has one (0 < W0 < W1): returns 1; else 0 and the
 * values untouched. */
int cli_model_range (const iso_model_type *T, double *w0, double *w1);

/* ---- models from system files (model_file.c) --------------------------- */

/* The model type of "MODEL [--model FILE]": with file (name NULL or
 * "system"), the run-time type of the system file (nsys_read_file, also
 * six-DOF mount files; nsys_model_type), stored in *owned for the caller
 * to release with cli_model_type_close after its models; without, the
 * registry's type of name (*owned = NULL).  "system" without a file, a
 * file with another model name, unknown names and bad files print
 * "isocont CMD: message" on stderr and give NULL. */
const iso_model_type *cli_model_type_open (const char *cmd, const char *name,
                                           const char *file,
                                           iso_model_type **owned);
void cli_model_type_close (iso_model_type *owned); /* NULL-safe */

/* The model of "MODEL [--model FILE]": the type as above, then the
 * settings in order and the build; a warning of the model is printed.
 * NULL on error ("isocont CMD: message" on stderr, *owned released).
 * Release with cli_close_model (m, *owned). */
iso_model *cli_open_model (const char *cmd, const char *name,
                           const char *file, const cli_setting *set,
                           size_t nset, iso_model_type **owned);
void cli_close_model (iso_model *m, iso_model_type *owned); /* NULL-safe */

/* Continuation in the physical units of a system file: for a base-excited
 * system model (nsys) whose natural scales are far from 1 (a six-DOF mount
 * in metres and rad/s), scales the step sizes ds, ds_min, ds_max,
 * ds_corner and eps_event by a reference displacement x_ref = 10 Z (Z the
 * base amplitude: the response near resonance is several Z), sets
 * lambda_scale = x_ref / w_ref with w_ref = sqrt(W0 W1) (W1 / 2 if W0 = 0)
 * and the corrector tolerances epsabs_r = 1e-10 max M_ii w_ref^2 x_ref,
 * epsrel_x = 1e-10 x_ref.  Does nothing (returns 0) for built-in models,
 * force-excited systems and systems with x_ref and w_ref both in
 * [0.1, 10]; returns 1 when it scaled and stores x_ref and w_ref. */
int cli_system_scale (const iso_model *m, iso_frf_params *par, double *xref,
                      double *wref);

/* cli_system_scale for commands that build their models later (sweep,
 * optimise): a temporary model of T with the settings set[0..nset-1]
 * gives the base amplitude.  Returns 1 when par was scaled (x_ref, w_ref
 * stored), 0 otherwise, also when the settings do not build (the command
 * reports that itself when it builds its models); prints nothing. */
int cli_system_scale_type (const iso_model_type *T, const cli_setting *set,
                           size_t nset, iso_frf_params *par, double *xref,
                           double *wref);

/* Creates the directory part of path if missing (one level, like mkdir).
 * Returns 0 or -1. */
int cli_ensure_dir (const char *path);

/* ---- output safety (common.c) ------------------------------------------
 *
 * Every file the tool writes goes to a temporary DIR/.NAME.XXXXXX in the
 * directory of the final name (mkstemp, then mode 0666 & ~umask as fopen
 * "w" would give) and is renamed onto NAME only when it was written
 * completely (fflush, fsync, fclose all succeeded): an interrupted or
 * failing run never leaves a truncated file under the final name, and an
 * older file of that name stays until the new one is complete.  "-" is
 * stdout, and an existing non-regular file (/dev/null, /dev/stdout, a
 * FIFO) is written in place; for a symbolic link the file it points to
 * is replaced. */
/* (cli_atomic: see atomic.h) */

/* Opens the temporary for path ("-" = stdout) and fills *a.  Returns the
 * stream, or NULL with a message in err (errlen) and nothing created. */
FILE *cli_open_atomic (const char *path, cli_atomic *a, char *err,
                       size_t errlen);

/* Finishes a: with ok != 0 flushes, syncs and closes the temporary and
 * renames it onto the final name; with ok == 0, or on any write error,
 * removes the temporary.  Returns 0 when the file is in place, -1
 * otherwise (a->err says why when it was a write error). */
int cli_commit_atomic (cli_atomic *a, int ok);

/* json_dumpf of root (flags as for jansson) plus a newline into path
 * ("-" = stdout) through cli_open_atomic.  Returns 0 or -1 (message in
 * err). */
int cli_json_write (json_t *root, const char *path, size_t flags, char *err,
                    size_t errlen);

/* cli_json_write of root, then json_decref (root).  Returns 0 or -1. */
int cli_json_save (json_t *root, const char *path, size_t flags, char *err,
                   size_t errlen);

/* Ends a gnuplot script opened with cli_open_atomic: commits a (its
 * error into err on failure) and renders script into image
 * (cli_gnuplot_render).  Returns 0 or -1; script stays the caller's. */
int cli_plot_finish (cli_atomic *a, const char *script, const char *image,
                     int *rendered, char *err, size_t errlen);

/* Writes the "set output" of a gnuplot script for image: the variable
 * isocont_output when it is defined (cli_gnuplot_render sets it to a
 * temporary name), else image itself, so the script also renders by hand. */
void cli_gnuplot_output (FILE *fp, const char *image);

/* 1 if gnuplot (GNUPLOT_PATH from configure) can be run. */
int cli_gnuplot_available (void);

/* Renders script (already written, its output set by cli_gnuplot_output)
 * into a temporary DIR/.IMAGE.XXXXXX and renames it onto image when
 * gnuplot succeeded.  *rendered = 1 when the image was produced; when
 * gnuplot is not installed returns 0 with *rendered = 0.  Returns -1 with
 * a message in err on failure (then no image and no temporary is left). */
int cli_gnuplot_render (const char *script, const char *image, int *rendered,
                        char *err, size_t errlen);

/* ---- SIGINT / SIGTERM (common.c) ----------------------------------------
 *
 * main() installs one-shot handlers (SA_RESETHAND: a second signal kills
 * at once) that only record the signal.  Long runs poll cli_interrupted()
 * in their progress callbacks, stop, write what they finished and return
 * cli_interrupt_status() = 128 + signal number (130 SIGINT, 143 SIGTERM). */

/* Installs the handlers for SIGINT and SIGTERM.  Returns 0 or -1. */
int cli_signals_install (void);
/* The signal number caught (SIGINT, SIGTERM) or 0. */
int cli_interrupted (void);
/* 1 if a signal was caught: the return value for progress callbacks that
 * stop the library run (CONT_ESTOPPED) on a signal. */
int cli_progress_stop (void);
/* CLI_EINTR / CLI_ETERM for the signal caught (CLI_OK if none). */
int cli_interrupt_status (void);
/* Prints "isocont CMD: interrupted by signal, wrote N WHAT" on stderr
 * (WHAT NULL = "points") and returns cli_interrupt_status(). */
int cli_interrupt_exit (const char *cmd, size_t npoints, const char *what);

#endif /* ISOCONT_CLI_OUT_H */
