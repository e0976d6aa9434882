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

/* Physical units of the outputs (cli_units_of; doc/models.md, "Physical
 * units in the output"). */
typedef struct
{
  int on;         /* 1: add the physical values                          */
  int hz;         /* 1: --hz (the range was given in Hz)                  */
  double w_scale; /* rad/s per unit of Omega (omega0 of a built-in model,
                     1 for a system file)                                */
  double x_scale; /* metres (units of the file) per unit of A1: Z for
                     base-normalised outputs, 1 for a system output in
                     the file's units; NaN: none                         */
} cli_units;

/* What was run, for the JSON summary and plot titles. */
typedef struct
{
  const iso_model *model;
  const iso_frf_params *par;
  const hb_plan *hp;
  const char *stability; /* "hill", "monodromy" or "none" */
  const char *model_file; /* the system file of --model, or NULL */
  const cli_units *units; /* physical units, or NULL (none) */
  int plot_phase; /* 1: the plot has a phase panel below (--plot-phase) */
  const iso_frf_auto_info *range_auto; /* --range auto: what it did; NULL */
  const struct cli_branches *branches; /* frf --switch: the branches traced
                                          (cli/branches.h), or NULL */
} cli_run_info;

/* Where a peak lies, for the outputs: "maximum", "grid", "range end", or
 * for the end of a stable part "fold", "stability change", the event's
 * name ("NS", "PD", "BP") or "stability boundary" (between two points).
 * where: ISO_FRF_PEAK_*, type: the mark's cont_event. */
const char *cli_peak_where (int where, int type);

/* Event label of point i: "" (regular), "peak" (a located maximum),
 * "fold", "PD", "NS", "BP", "stab", "user" (a located minimum). */
const char *cli_point_label (const iso_frf_result *r, size_t i);

/* The travel of element ie of a system model over the points of r
 * (which has the coefficients): *rmin, *rmax the least and largest
 * relative displacement r_e (nsys_element_travel), *amax = max |r_e| and
 * *wmax the Omega where it occurs.  Returns 0, or -1 if the model is no
 * system, r has no coefficients or a point fails. */
int cli_element_travel (const cli_run_info *info, const iso_frf_result *r,
                        size_t ie, double *rmin, double *rmax, double *amax,
                        double *wmax);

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

/* cli_write_csv_dofs with, when u is on, the columns omega_rad_s
 * (Omega w_scale), f_Hz and, with a finite x_scale, x_m (A1 x_scale)
 * after all the others.  u NULL: cli_write_csv_dofs. */
int cli_write_csv_units (const char *path, const iso_frf_result *r,
                         const hb_plan *hp, int coeffs, const iso_model *m,
                         const cli_units *u, char *err, size_t errlen);

/* The JSON summary of r as a new jansson object (the caller owns it);
 * for a system model it also names the output ("output") and the file
 * ("model_file").  Written with CLI_FRF_JSON_FLAGS. */
json_t *cli_frf_json (const cli_run_info *info, const iso_frf_result *r);
#define CLI_FRF_JSON_FLAGS                                                   \
  (JSON_INDENT (2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION (12))

/* cli_frf_json written to path ("-" = stdout). */
int cli_write_json (const char *path, const cli_run_info *info,
                    const iso_frf_result *r, char *err, size_t errlen);

/* cli_write_json with the Floquet multipliers (nmu per point, point i at
 * [i nmu ...]; frf --multipliers): "multipliers" [[re, im], ...] per point
 * and a "critical_multiplier" {re, im, abs} (nearest the unit circle) on
 * every fold and bifurcation.  mu_re NULL: cli_write_json. */
int cli_write_json_mult (const char *path, const cli_run_info *info,
                         const iso_frf_result *r, size_t nmu,
                         const double *mu_re, const double *mu_im, char *err,
                         size_t errlen);

/* cli_write_csv_units with the multipliers as the last columns
 * mu<k>_re,mu<k>_im (k = 1 .. nmu); mu_re NULL: cli_write_csv_units. */
int cli_write_csv_mult (const char *path, const iso_frf_result *r,
                        const hb_plan *hp, int coeffs, const iso_model *m,
                        const cli_units *u, size_t nmu, const double *mu_re,
                        const double *mu_im, char *err, size_t errlen);

/* Writes the gnuplot script beside the image (FILE.png -> FILE.gp; the
 * terminal follows the extension, .png or .svg) with the branch inline
 * (stable solid, unstable dashed, folds and peak marked), then renders it
 * with GNUPLOT_PATH if that is executable.  *rendered is set to 1 when the
 * image was produced.  Returns 0, or -1 on error (bad extension, I/O,
 * gnuplot failure). */
int cli_write_plot (const char *image, const cli_run_info *info,
                    const iso_frf_result *r, int *rendered, char *err,
                    size_t errlen);

/* What cli_write_plot_ex adds to the plot of cli_write_plot: the x axis
 * a model parameter instead of Omega (xname: its label; isocont cont),
 * a curve overlaid on the amplitude panel (over_x, over_y, nover points,
 * NaN breaks the line; e.g. the backbone of frf --backbone), a title
 * suffix, and the command named in the script.  NULL members: none. */
typedef struct
{
  const char *cmd;         /* "cont": the script's comment; NULL: "frf"  */
  const char *xname;       /* x-axis label; NULL: the frequency          */
  const char *title_extra; /* appended to the title, or NULL             */
  size_t nover;
  const double *over_x, *over_y;
  const char *over_title;  /* its legend entry                          */
} cli_plot_extra;

/* cli_write_plot with the additions of ex (NULL: cli_write_plot). */
int cli_write_plot_ex (const char *image, const cli_run_info *info,
                       const iso_frf_result *r, const cli_plot_extra *ex,
                       int *rendered, char *err, size_t errlen);

/* The backbone of model m (iso_backbone_run, mode 1, H = nh) up to 1.2
 * amax (amax in A1's units) as the overlay of ex (cmd_backbone.c; frf
 * --backbone), its points outside Omega w0..w1 left out; *buf receives
 * the arrays (free it after the plot).  Returns the status of the run
 * (the overlay is set when it has points). */
int cli_backbone_overlay (const iso_model *m, size_t nh, double amax,
                          double w0, double w1, cli_plot_extra *ex,
                          double **buf);

/* The axis labels of an FRF of model m, as gnuplot enhanced text with
 * units: x the frequency (Omega = omega/omega0, dimensionless, or omega in
 * rad/s for a system file), y the amplitude A1 (T_a for base-excited
 * models; the output's name for a system file, in m unless normalised by
 * the base).  Each is written into a buffer of len bytes. */
void cli_frf_labels (const iso_model *m, char *xlabel, char *ylabel,
                     size_t len);

/* ---- shared argument helpers (common.c) -------------------------------- */

/* One --set NAME=VALUE or --preset NAME, in command-line order. */
typedef struct
{
  int is_preset;
  const char *arg;
} cli_setting;

/* The units of model m built from the settings set[0..nset-1]: on for a
 * built-in model when a setting (or a preset's) names a physical
 * parameter or hz is 1, and the type has a finite omega0 (then w_scale =
 * omega0; x_scale = Zhat a for base-excited models with a length 'a');
 * on for a system file only with hz (w_scale 1, x_scale Z or 1).
 * Returns u->on. */
int cli_units_of (const iso_model *m, const cli_setting *set, size_t nset,
                  int hz, cli_units *u);

/* Option value: "--opt VALUE" (advances *i) or "--opt=VALUE".  Returns the
 * value, or NULL if arg is not opt (or the value is missing: then *missing
 * is set to 1). */
const char *cli_optval (int argc, char **argv, int *i, const char *opt,
                        int *missing);

/* Strict number parsers: return 0 and the value, or -1 (message printed
 * on stderr naming what). */
/* The largest --harmonics any command takes (the Hill matrix of a
 * one-DOF model is then 4002 x 4002 complex numbers, 256 MB). */
#define CLI_MAX_HARMONICS 1000

int cli_parse_double (const char *s, const char *what, double *v);
/* Why text S, read by strtod up to END with errno ERR into V, is no
 * usable number ("is not a number", "is too small ...", ...), or NULL. */
const char *cli_number_why (const char *s, const char *end, int err,
                            double v);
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
/* The harmonic set of a run (doc/methods.md, "The harmonic set a model
 * needs"), flags as iso_frf_params.flags: without --harmonic-set (flags
 * -1) and a set chosen for m other than its type's default, an info line
 * on stderr saying so and why; with --harmonic-set odd on a model that
 * needs all harmonics, a warning naming why (the user's choice is kept).
 * Nothing otherwise. */
void cli_harmonic_set_note (const char *cmd, const iso_model *m, int flags);

/* Continuation in the physical units of a system file (doc/systems.md,
 * "Automatic continuation scaling"): the AFT samples as
 * cli_system_samples, then, when the system's scales (nsys_scales_get:
 * x_ref = 10 Z with base motion, else 10 times the linear response at
 * the range start; w_ref = sqrt(W0 W1)) are far from 1, scales the step
 * sizes ds, ds_min, ds_max, ds_corner and eps_event by x_ref, sets
 * lambda_scale = x_ref / w_ref and the corrector tolerances epsabs_r =
 * 1e-10 max M_ii w_ref^2 x_ref, epsrel_x = 1e-10 x_ref
 * (iso_frf_params_scale).  Does nothing to the steps (returns 0) for
 * built-in models and systems with unit scales; returns 1 when it
 * scaled and stores x_ref and w_ref. */
int cli_system_scale (const iso_model *m, iso_frf_params *par, double *xref,
                      double *wref);

/* AFT samples of a hysteretic system file chosen from H when the user
 * gave none (par->nt == 0): nsys_hyst_nt.  Returns 1 when it set
 * par->nt, 0 otherwise (built-in models keep their defaults). */
int cli_system_samples (const iso_model *m, iso_frf_params *par);

/* cli_system_scale for commands that build their models later (sweep,
 * optimise): a temporary model of T with the settings set[0..nset-1]
 * gives the base amplitude.  Returns 1 when par was scaled (x_ref, w_ref
 * stored), 0 otherwise, also when the settings do not build (the command
 * reports that itself when it builds its models); prints nothing. */
int cli_system_scale_type (const iso_model_type *T, const cli_setting *set,
                           size_t nset, iso_frf_params *par, double *xref,
                           double *wref);

/* 0 if the directory part of path exists (or path has none); -1 with
 * "the directory 'D' does not exist ..." in err otherwise.  Outputs
 * never create directories the user did not ask for. */
int cli_parent_dir_ok (const char *path, char *err, size_t errlen);

/* Creates the directory part of path if missing (one level, like mkdir):
 * only for the built-in demo run, which chose the path itself.  Returns
 * 0 or -1. */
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

/* ---- progress of long runs (common.c) ----------------------------------
 *
 * Shown on stderr when it is a terminal, or when the environment variable
 * ISOCONT_PROGRESS is 1 (then from the first update, one line each, for a
 * log), never with --quiet. */

/* 1 if progress is to be shown (not quiet, and a terminal or forced). */
int cli_progress_wanted (int quiet);
/* 1 if the environment forces progress (ISOCONT_PROGRESS=1). */
int cli_progress_forced (void);
/* One progress line: "  WHAT: DONE / TOTAL UNIT (P %)[, EXTRA], E s
 * elapsed, about R s left", the time left estimated at the mean rate so
 * far, elapsed / done * (total - done) ("time left unknown" before any
 * progress).  On a terminal it overwrites the previous line (\r). */
void cli_progress_line (const char *what, double done, double total,
                        const char *unit, const char *extra, double elapsed);
/* Clears the progress line of a terminal (nothing for a log). */
void cli_progress_clear (void);
/* A monotonic clock (s) for the elapsed time of progress lines. */
double cli_progress_clock (void);
/* CLI_EINTR / CLI_ETERM for the signal caught (CLI_OK if none). */
int cli_interrupt_status (void);
/* The exit status of command cmd that returned ret, once its stdout is
 * flushed: a write error on stdout (now or earlier: ferror) prints
 * "isocont CMD: error writing to stdout: REASON" and gives CLI_EIO
 * (unless ret is CLI_EUSAGE), so no command exits 0 with its output lost
 * (doc/errors.md, "isocont exit codes"). */
int cli_stdout_status (const char *cmd, int ret);
/* Prints "isocont CMD: interrupted by signal, wrote N WHAT" on stderr
 * (WHAT NULL = "points") and returns cli_interrupt_status(). */
int cli_interrupt_exit (const char *cmd, size_t npoints, const char *what);

#endif /* ISOCONT_CLI_OUT_H */
