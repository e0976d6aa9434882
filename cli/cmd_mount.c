/* cli/cmd_mount.c -- "isocont mount ANALYSIS": six-DOF mount analyses
 * (modal, static, harmonic, random, shock) of a rigid body on linear
 * isolators read from a JSON mount file (doc/models.md, Six-DOF mount).
 *
 * Progress goes to stderr, a human-readable summary to stdout (unless
 * --json - sends JSON there), tables to --csv FILE, plots to --plot FILE
 * (.png or .svg: a gnuplot script is written next to the CSV and run when
 * gnuplot was found by configure). */
#ifdef HAVE_CONFIG_H
#include <config.h>
#endif

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <jansson.h>

#include "cli.h"
#include "cont.h"
#include "iso.h"
#include "iso_io.h"
#include "mount6.h"
#include "atomic.h"

/* Highest frequency a mount analysis takes (Hz): beyond any mechanical
 * vibration; the dynamic stiffness would overflow long before 1e300. */
#define MOUNT_F_MAX 1e7
/* Most frequencies of a harmonic or random grid, and most time samples
 * and highest-mode cycles of a shock run. */
#define MOUNT_NF_MAX 1e6
#define MOUNT_CYCLES_MAX 1e6

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef GNUPLOT_PATH
#define GNUPLOT_PATH ""
#endif

enum
{
  AN_MODAL,
  AN_STATIC,
  AN_HARMONIC,
  AN_RANDOM,
  AN_SHOCK
};

static const char *const an_names[] = { "modal", "static", "harmonic",
                                        "random", "shock" };

typedef struct
{
  int analysis;
  const char *model;
  const char *csv;
  const char *json;
  const char *plot;
  const char *psd;
  double accel[3];
  int axis;
  int have_range;
  double f0, f1;
  double amplitude, duration, t_end, zeta;
  size_t npoints;
} opts;

static void
usage (FILE *fp, int an)
{
  fprintf (fp, "usage: isocont mount ANALYSIS --model FILE [options]\n");
  if (an < 0)
    {
      fprintf (fp,
               "Six-degree-of-freedom analysis of a rigid body on linear "
               "isolators.\n"
               "ANALYSIS is one of:\n"
               "  modal     natural frequencies, mass-normalised modes, "
               "effective masses,\n"
               "            elastic centre\n"
               "  static    deflections under a constant acceleration "
               "(--accel)\n"
               "  harmonic  acceleration transmissibility for base motion "
               "(--axis, --range)\n"
               "  random    response PSD and grms for a base PSD (--axis, "
               "--psd)\n"
               "  shock     half-sine base pulse (--axis, --amplitude, "
               "--duration)\n"
               "Run 'isocont mount ANALYSIS --help' for its options.\n");
      return;
    }
  fprintf (fp, "isocont mount %s --model FILE", an_names[an]);
  switch (an)
    {
    case AN_STATIC:
      fprintf (fp, " [--accel GX,GY,GZ]");
      break;
    case AN_HARMONIC:
      fprintf (fp, " [--axis X|Y|Z] [--range F0:F1] [--npoints N]");
      break;
    case AN_RANDOM:
      fprintf (fp, " --psd FILE|F1:S1,F2:S2,... [--axis X|Y|Z] "
                   "[--range F0:F1]");
      break;
    case AN_SHOCK:
      fprintf (fp, " [--axis X|Y|Z] [--amplitude G] [--duration S]\n"
                   "      [--time T_END] [--npoints N] [--zeta Z]");
      break;
    default:
      break;
    }
  fprintf (fp, "\n      [--csv FILE] [--json FILE|-]%s\n",
           (an == AN_HARMONIC || an == AN_RANDOM || an == AN_SHOCK)
               ? " [--plot FILE.png|FILE.svg]"
               : "");
  fprintf (fp, "  --model FILE     mount file (JSON; see examples/mount)\n");
  switch (an)
    {
    case AN_MODAL:
      fprintf (fp, "Prints the natural frequencies (Hz), modal loss "
                   "factors, mode shapes\n(mass-normalised, "
                   "[x y z alpha beta gamma] at the C.G.), effective "
                   "mass\nfractions per axis and the elastic centre.\n");
      break;
    case AN_STATIC:
      fprintf (fp, "  --accel GX,GY,GZ constant acceleration in g, global "
                   "axes (default 0,0,-1:\n"
                   "                   gravity along -Z); deflections of "
                   "the C.G., isolators\n"
                   "                   (global and local axes) and points\n");
      break;
    case AN_HARMONIC:
      fprintf (fp, "  --axis X|Y|Z     base excitation axis (default Z)\n"
                   "  --range F0:F1    frequency range in Hz (default: a "
                   "decade around the modes)\n"
                   "  --hz             accepted: frequencies are in Hz "
                   "already\n"
                   "  --npoints N      log-spaced points per decade (default "
                   "100; the grid is\n"
                   "                   refined around the modes)\n");
      break;
    case AN_RANDOM:
      fprintf (fp, "  --psd SPEC       base acceleration PSD: a two-column "
                   "file (Hz, g^2/Hz) or\n"
                   "                   F1:S1,F2:S2,... breakpoints, log-log "
                   "interpolated\n"
                   "  --axis X|Y|Z     base excitation axis (default Z)\n"
                   "  --range F0:F1    integration range in Hz (default: "
                   "the PSD's)\n");
      break;
    case AN_SHOCK:
      fprintf (fp, "  --axis X|Y|Z     pulse axis (default Z)\n"
                   "  --amplitude G    half-sine peak in g (default 20)\n"
                   "  --duration S     half-sine duration in s (default "
                   "0.011)\n"
                   "  --time T_END     simulated time in s (default: the "
                   "pulse + 5 periods of\n"
                   "                   the lowest mode)\n"
                   "  --npoints N      time samples (default 2000)\n"
                   "  --zeta Z         damping ratio of the shock response "
                   "spectrum (default 0.05)\n"
                   "Damping: viscous equivalent C = M Phi diag(eta_n "
                   "omega_n) Phi^T M.\n");
      break;
    default:
      break;
    }
  fprintf (fp, "  --csv FILE       write the table as CSV\n"
               "  --json FILE|-    write the results as JSON ('-': "
               "stdout)\n");
  if (an == AN_HARMONIC || an == AN_RANDOM || an == AN_SHOCK)
    fprintf (fp, "  --plot FILE      plot (.png or .svg) via gnuplot; the "
                 "script FILE.gp is written\n"
                 "                   next to the CSV\n");
  fprintf (fp, "  --help           this help\n");
}

/* ---- option parsing ---------------------------------------------------- */

static int
parse_double (const char *s, const char *opt, double *x)
{
  char *end;
  const char *why;
  errno = 0;
  *x = strtod (s, &end);
  why = (end == s || *end != '\0') ? "is not a number"
        : !isfinite (*x) ? "is not a finite number"
        : errno != ERANGE ? NULL
        : fabs (*x) < 1.0 ? "is too small to be represented in full "
                            "precision (below 2.2e-308 in magnitude; write 0 "
                            "for zero)"
                          : "is too large (beyond 1.8e308 in magnitude)";
  if (why != NULL)
    {
      fprintf (stderr, "isocont mount: %s: '%s' %s\n", opt, s, why);
      return CLI_EUSAGE;
    }
  return CLI_OK;
}

static int
parse_list (const char *s, const char *opt, double *x, size_t n, char sep)
{
  size_t i;
  const char *c = s;
  for (i = 0; i < n; i++)
    {
      char *end;
      errno = 0;
      x[i] = strtod (c, &end);
      if (end == c || !isfinite (x[i])
          || (i + 1 < n ? *end != sep : *end != '\0'))
        {
          fprintf (stderr, "isocont mount: %s: expected %zu numbers "
                           "separated by '%c', got '%s'\n",
                   opt, n, sep, s);
          return CLI_EUSAGE;
        }
      c = end + 1;
    }
  return CLI_OK;
}

static int
parse_axis (const char *s, int *axis)
{
  if (strlen (s) == 1)
    switch (s[0])
      {
      case 'X':
      case 'x':
        *axis = ISO_MOUNT_X;
        return CLI_OK;
      case 'Y':
      case 'y':
        *axis = ISO_MOUNT_Y;
        return CLI_OK;
      case 'Z':
      case 'z':
        *axis = ISO_MOUNT_Z;
        return CLI_OK;
      default:
        break;
      }
  fprintf (stderr, "isocont mount: --axis: expected X, Y or Z, got '%s'\n",
           s);
  return CLI_EUSAGE;
}

static int
is_known_option (const char *a)
{
  static const char *const known[] = { "--model", "--csv", "--json",
                                       "--plot", "--accel", "--axis",
                                       "--range", "--psd", "--amplitude",
                                       "--duration", "--time", "--zeta",
                                       "--npoints", "--hz" };
  size_t i;
  for (i = 0; i < sizeof known / sizeof known[0]; i++)
    if (strcmp (a, known[i]) == 0)
      return 1;
  return 0;
}

static int
parse_args (int argc, char **argv, opts *o, int *help)
{
  int i;
  *help = 0;
  for (i = 2; i < argc; i++)
    {
      const char *a = argv[i];
      const char *v = i + 1 < argc ? argv[i + 1] : NULL;
      int st = CLI_OK, takes = 1;
      if (strcmp (a, "--help") == 0 || strcmp (a, "-h") == 0)
        {
          *help = 1;
          return CLI_OK;
        }
      if (strncmp (a, "--", 2) != 0)
        {
          fprintf (stderr, "isocont mount %s: unexpected argument '%s'\n",
                   an_names[o->analysis], a);
          return CLI_EUSAGE;
        }
      if (strcmp (a, "--hz") == 0)
        continue; /* the mount commands are in Hz already (as frf --hz) */
      if (!v)
        {
          fprintf (stderr, "isocont mount %s: %s needs a value\n",
                   an_names[o->analysis], a);
          return CLI_EUSAGE;
        }
      if (strcmp (a, "--model") == 0)
        o->model = v;
      else if (strcmp (a, "--csv") == 0)
        o->csv = v;
      else if (strcmp (a, "--json") == 0)
        o->json = v;
      else if (strcmp (a, "--plot") == 0 && o->analysis != AN_MODAL
               && o->analysis != AN_STATIC)
        o->plot = v;
      else if (strcmp (a, "--accel") == 0 && o->analysis == AN_STATIC)
        st = parse_list (v, a, o->accel, 3, ',');
      else if (strcmp (a, "--axis") == 0 && o->analysis >= AN_HARMONIC)
        st = parse_axis (v, &o->axis);
      else if (strcmp (a, "--range") == 0
               && (o->analysis == AN_HARMONIC || o->analysis == AN_RANDOM))
        {
          double r[2];
          st = parse_list (v, a, r, 2, ':');
          if (st == CLI_OK && !(r[0] > 0 && r[1] > r[0]))
            {
              fprintf (stderr, "isocont mount: --range: need 0 < F0 < F1, "
                               "got '%s'\n", v);
              st = CLI_EUSAGE;
            }
          else if (st == CLI_OK && r[1] > MOUNT_F_MAX)
            {
              fprintf (stderr, "isocont mount: --range: %g Hz is beyond "
                       "%g Hz, no mechanical vibration\n", r[1], MOUNT_F_MAX);
              st = CLI_EUSAGE;
            }
          o->f0 = r[0];
          o->f1 = r[1];
          o->have_range = 1;
        }
      else if (strcmp (a, "--psd") == 0 && o->analysis == AN_RANDOM)
        o->psd = v;
      else if (strcmp (a, "--amplitude") == 0 && o->analysis == AN_SHOCK)
        st = parse_double (v, a, &o->amplitude);
      else if (strcmp (a, "--duration") == 0 && o->analysis == AN_SHOCK)
        {
          st = parse_double (v, a, &o->duration);
          if (st == CLI_OK && !(o->duration > 0))
            {
              fprintf (stderr, "isocont mount: --duration must be > 0\n");
              st = CLI_EUSAGE;
            }
        }
      else if (strcmp (a, "--time") == 0 && o->analysis == AN_SHOCK)
        {
          st = parse_double (v, a, &o->t_end);
          if (st == CLI_OK && !(o->t_end > 0))
            {
              fprintf (stderr, "isocont mount: --time must be > 0\n");
              st = CLI_EUSAGE;
            }
        }
      else if (strcmp (a, "--zeta") == 0 && o->analysis == AN_SHOCK)
        {
          st = parse_double (v, a, &o->zeta);
          if (st == CLI_OK && !(o->zeta >= 0 && o->zeta < 1))
            {
              fprintf (stderr, "isocont mount: --zeta must be in [0, 1)\n");
              st = CLI_EUSAGE;
            }
        }
      else if (strcmp (a, "--npoints") == 0
               && (o->analysis == AN_HARMONIC || o->analysis == AN_SHOCK))
        {
          double n;
          st = parse_double (v, a, &n);
          if (st == CLI_OK && !(n >= 2 && n <= 1e7 && n == floor (n)))
            {
              fprintf (stderr, "isocont mount: --npoints must be an integer "
                               "from 2 to 10000000\n");
              st = CLI_EUSAGE;
            }
          o->npoints = (size_t) n;
        }
      else if (is_known_option (a))
        {
          fprintf (stderr, "isocont mount %s: option '%s' does not apply to "
                           "this analysis (see 'isocont mount %s --help')\n",
                   an_names[o->analysis], a, an_names[o->analysis]);
          return CLI_EUSAGE;
        }
      else
        {
          fprintf (stderr, "isocont mount %s: unknown option '%s' (see "
                           "'isocont mount %s --help')\n",
                   an_names[o->analysis], a, an_names[o->analysis]);
          return CLI_EUSAGE;
        }
      if (st != CLI_OK)
        return st;
      i += takes;
    }
  if (!o->model)
    {
      fprintf (stderr, "isocont mount %s: --model FILE is required\n",
               an_names[o->analysis]);
      return CLI_EUSAGE;
    }
  if (o->analysis == AN_RANDOM && !o->psd)
    {
      fprintf (stderr, "isocont mount random: --psd FILE|F1:S1,F2:S2,... is "
                       "required\n");
      return CLI_EUSAGE;
    }
  if (o->plot)
    {
      const char *dot = strrchr (o->plot, '.');
      if (!dot || (strcmp (dot, ".png") != 0 && strcmp (dot, ".svg") != 0))
        {
          fprintf (stderr, "isocont mount: --plot: the file name must end "
                           "in .png or .svg, got '%s'\n", o->plot);
          return CLI_EUSAGE;
        }
    }
  return CLI_OK;
}

/* ---- output helpers ---------------------------------------------------- */

static const char *const axis_names[3] = { "x", "y", "z" };

static json_t *
jarr (const double *v, size_t n)
{
  json_t *a = json_array ();
  size_t i;
  for (i = 0; i < n; i++)
    json_array_append_new (a, json_real (v[i]));
  return a;
}

static json_t *
jxyz (const double v[3])
{
  json_t *o = json_object ();
  int a;
  for (a = 0; a < 3; a++)
    json_object_set_new (o, axis_names[a], json_real (v[a]));
  return o;
}

static int
write_json (const opts *o, json_t *root)
{
  int st = CLI_OK;
  if (!o->json)
    return CLI_OK;
  {
    char err[512];
    if (atomic_json_write (root, o->json,
                        JSON_INDENT (2) | JSON_REAL_PRECISION (12), err,
                        sizeof err) != 0)
      {
        st = CLI_EIO;
        fprintf (stderr, "isocont mount: cannot write JSON to '%s': %s\n",
                 o->json, err);
      }
  }
  return st;
}

/* Summary stream: stdout unless JSON goes there. */
static FILE *
summary (const opts *o)
{
  return (o->json && strcmp (o->json, "-") == 0) ? stderr : stdout;
}

/* CSV file name: --csv, or derived from --plot (FILE.png -> FILE.csv). */
static char *
csv_name (const opts *o, const char *suffix)
{
  const char *base = o->csv;
  char *s;
  size_t n;
  if (!base && !o->plot)
    return NULL;
  if (!base)
    {
      const char *dot = strrchr (o->plot, '.');
      n = (size_t) (dot - o->plot);
      s = malloc (n + strlen (suffix) + 5);
      if (!s)
        return NULL;
      memcpy (s, o->plot, n);
      strcpy (s + n, suffix);
      strcat (s, ".csv");
      return s;
    }
  if (!*suffix)
    {
      s = malloc (strlen (base) + 1);
      if (s)
        strcpy (s, base);
      return s;
    }
  {
    const char *dot = strrchr (base, '.');
    const char *slash = strrchr (base, '/');
    n = (dot && (!slash || dot > slash)) ? (size_t) (dot - base)
                                         : strlen (base);
    s = malloc (n + strlen (suffix) + 5);
    if (!s)
      return NULL;
    memcpy (s, base, n);
    strcpy (s + n, suffix);
    strcat (s, ".csv");
  }
  return s;
}

/* Output files are atomic (atomic_open): written to a temporary
 * beside path and renamed onto it by close_out when complete. */
static FILE *
open_out (const char *path, cli_atomic *a)
{
  char err[512];
  FILE *fp = atomic_open (path, a, err, sizeof err);
  if (!fp)
    fprintf (stderr, "isocont mount: %s\n", err);
  return fp;
}

static int
close_out (cli_atomic *a, const char *path)
{
  if (atomic_commit (a, 1) != 0)
    {
      fprintf (stderr, "isocont mount: error writing '%s': %s\n", path,
               a->err);
      return CLI_EIO;
    }
  return CLI_OK;
}

/* Writes PLOT.gp next to the CSV and runs gnuplot on it if available.
 * 'body' is the gnuplot plot command(s) with %1$s = the CSV file. */
static int
make_plot (const opts *o, const char *csv, const char *title,
           const char *xlabel, const char *ylabel, int logx, int logy,
           const char *plotcmd)
{
  char *gp;
  cli_atomic ga;
  FILE *fp;
  const char *dot;
  size_t n;
  int svg;
  if (!o->plot)
    return CLI_OK;
  if (strchr (csv, '\'') || strchr (o->plot, '\''))
    {
      fprintf (stderr, "isocont mount: --plot: file names with a quote (') "
                       "cannot be passed to gnuplot\n");
      return CLI_EUSAGE;
    }
  dot = strrchr (csv, '.');
  n = dot ? (size_t) (dot - csv) : strlen (csv);
  gp = malloc (n + 4);
  if (!gp)
    return CLI_EIO;
  memcpy (gp, csv, n);
  strcpy (gp + n, ".gp");
  fp = open_out (gp, &ga);
  if (!fp)
    {
      free (gp);
      return CLI_EIO;
    }
  svg = strcmp (strrchr (o->plot, '.'), ".svg") == 0;
  fprintf (fp, "# gnuplot script written by isocont mount %s\n",
           an_names[o->analysis]);
  fprintf (fp, "set terminal %s noenhanced size 1000,650\n",
           svg ? "svg" : "pngcairo");
  atomic_gp_output (fp, o->plot);
  fprintf (fp, "set datafile separator ','\nset key outside right\n");
  fprintf (fp, "set grid\nset title '%s'\nset xlabel '%s'\nset ylabel '%s'\n",
           title, xlabel, ylabel);
  if (logx)
    fprintf (fp, "set logscale x\nset format x '%%g'\n");
  if (logy)
    fprintf (fp, "set logscale y\nset format y '%%g'\n");
  fprintf (fp, "%s\n", plotcmd);
  if (close_out (&ga, gp) != CLI_OK)
    {
      free (gp);
      return CLI_EIO;
    }
  if (!atomic_gp_available ())
    {
      fprintf (stderr, "mount: gnuplot not found at configure time; wrote "
                       "%s (run: gnuplot %s)\n", gp, gp);
      free (gp);
      return CLI_OK;
    }
  {
    char err[512];
    int rendered = 0;
    if (atomic_gp_render (gp, o->plot, &rendered, err, sizeof err) != 0)
      {
        fprintf (stderr, "isocont mount: %s\n", err);
        free (gp);
        return CLI_EIO;
      }
    fprintf (stderr, "mount: plot written to %s\n", o->plot);
  }
  free (gp);
  return CLI_OK;
}

/* Location names: "cg", then the points. */
static const char *
loc_name (const iso_mount *m, size_t l)
{
  return l == 0 ? "cg" : m->pts[l - 1].name;
}

/* gnuplot "plot" over columns first..last step 'step' (1-based), one
 * per location of m in order, each titled with the location's name (the
 * legend names the place, not the CSV column). */
static char *
plot_columns (const char *csv, size_t first, size_t last, size_t step,
              const char *with, const iso_mount *m)
{
  size_t len = 64, used, c, l;
  char *s;
  for (c = first, l = 0; c <= last; c += step, l++)
    len += 48 + strlen (csv) + strlen (with) + 2 * strlen (loc_name (m, l));
  if ((s = malloc (len)) == NULL)
    return NULL;
  used = (size_t) snprintf (s, len, "plot");
  for (c = first, l = 0; c <= last && used < len; c += step, l++)
    {
      const char *nm = l == 0 ? "C.G." : loc_name (m, l), *q;
      used += (size_t) snprintf (s + used, len - used,
                                 "%s '%s' using 1:%zu with %s title '",
                                 l ? "," : "", l ? "" : csv, c, with);
      for (q = nm; *q && used + 3 < len; q++)
        {
          if (*q == '\'')
            s[used++] = '\'';
          s[used++] = *q;
        }
      if (used + 1 < len)
        s[used++] = '\'';
      s[used] = '\0';
    }
  return s;
}


/* 1 (with a message) if per_decade log-spaced frequencies on [f0, f1] Hz
 * are more than MOUNT_NF_MAX: the run would take minutes and gigabytes. */
static int
grid_too_big (const char *an, size_t per_decade, double f0, double f1)
{
  double nf = (double) per_decade * log10 (f1 / f0);
  if (!(nf <= MOUNT_NF_MAX))
    {
      fprintf (stderr, "isocont mount %s: %zu points per decade on %g:%g Hz "
               "are %.3g frequencies, more than the %g allowed; lower "
               "--npoints or narrow --range\n", an, per_decade, f0, f1, nf,
               MOUNT_NF_MAX);
      return 1;
    }
  return 0;
}

/* ---- the analyses ------------------------------------------------------ */

static int
run_modal (const opts *o, iso_mount *m)
{
  iso_mount_modal r;
  FILE *out = summary (o);
  json_t *root, *modes, *eff, *ec;
  char *csv;
  int st, j, d;
  fprintf (stderr, "mount: modal analysis (%zu isolators)\n", m->niso);
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount modal: %s\n",
               iso_mount_message (m));
      return st == ISO_EPARAM ? CLI_EUSAGE : CLI_ENUMERIC;
    }
  fprintf (out, "mode  freq_Hz      eta     eff.mass fraction  x      y      "
                "z    rotX   rotY   rotZ\n");
  for (j = 0; j < 6; j++)
    {
      fprintf (out, "%4d  %11.5f  %6.4f  ", j + 1, r.freq_hz[j], r.eta[j]);
      for (d = 0; d < 6; d++)
        fprintf (out, " %6.4f", r.eff_frac[6 * j + d]);
      fprintf (out, "\n");
    }
  fprintf (out, "elastic centre (m, w.r.t. C.G.): %.6g %.6g %.6g; "
                "coupling there %.3g, at the C.G. %.3g\n",
           r.elastic_centre[0], r.elastic_centre[1], r.elastic_centre[2],
           r.coupling, r.coupling_cg);
  csv = csv_name (o, "");
  if (csv)
    {
      cli_atomic ca;
      FILE *fp = open_out (csv, &ca);
      if (!fp)
        {
          free (csv);
          return CLI_EIO;
        }
      fprintf (fp, "mode,freq_hz,eta,phi_x,phi_y,phi_z,phi_alpha,phi_beta,"
                   "phi_gamma,eff_x,eff_y,eff_z,eff_alpha,eff_beta,"
                   "eff_gamma\n");
      for (j = 0; j < 6; j++)
        {
          fprintf (fp, "%d,%.10g,%.10g", j + 1, r.freq_hz[j], r.eta[j]);
          for (d = 0; d < 6; d++)
            fprintf (fp, ",%.10g", r.phi[6 * d + j]);
          for (d = 0; d < 6; d++)
            fprintf (fp, ",%.10g", r.eff_frac[6 * j + d]);
          fprintf (fp, "\n");
        }
      st = close_out (&ca, csv);
      free (csv);
      if (st != CLI_OK)
        return st;
    }
  root = json_object ();
  json_object_set_new (root, "frequencies_hz", jarr (r.freq_hz, 6));
  modes = json_array ();
  eff = json_array ();
  for (j = 0; j < 6; j++)
    {
      double v[6];
      for (d = 0; d < 6; d++)
        v[d] = r.phi[6 * d + j];
      json_array_append_new (modes, jarr (v, 6));
      json_array_append_new (eff, jarr (r.eff_frac + 6 * j, 6));
    }
  json_object_set_new (root, "modes", modes);
  json_object_set_new (root, "effective_mass_fraction", eff);
  {
    json_t *em = json_array ();
    for (j = 0; j < 6; j++)
      json_array_append_new (em, jarr (r.eff_mass + 6 * j, 6));
    json_object_set_new (root, "effective_mass", em);
  }
  json_object_set_new (root, "loss_factors", jarr (r.eta, 6));
  ec = json_object ();
  json_object_set_new (ec, "position", jarr (r.elastic_centre, 3));
  json_object_set_new (ec, "coupling", json_real (r.coupling));
  json_object_set_new (ec, "coupling_at_cg", json_real (r.coupling_cg));
  json_object_set_new (root, "elastic_centre", ec);
  json_object_set_new (root, "dofs",
                       json_pack ("[ssssss]", "x", "y", "z", "alpha", "beta",
                                  "gamma"));
  st = write_json (o, root);
  json_decref (root);
  return st;
}

static int
run_static (const opts *o, iso_mount *m)
{
  double q[6];
  FILE *out = summary (o), *fp = NULL;
  cli_atomic ca;
  json_t *root, *pts, *isos;
  char *csv;
  size_t i;
  int st;
  fprintf (stderr, "mount: static deflection under (%g, %g, %g) g\n",
           o->accel[0], o->accel[1], o->accel[2]);
  st = iso_mount_static (m, o->accel, q);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount static: %s\n",
               iso_mount_message (m));
      return st == ISO_EPARAM ? CLI_EUSAGE : CLI_ENUMERIC;
    }
  csv = csv_name (o, "");
  if (csv)
    {
      fp = open_out (csv, &ca);
      if (!fp)
        {
          free (csv);
          return CLI_EIO;
        }
      fprintf (fp, "location,kind,dx_m,dy_m,dz_m,rx_rad,ry_rad,rz_rad\n");
      fprintf (fp, "cg,cg,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", q[0], q[1],
               q[2], q[3], q[4], q[5]);
    }
  fprintf (out, "C.G.: translation (mm) %.5g %.5g %.5g, rotation (mrad) "
                "%.5g %.5g %.5g\n",
           1e3 * q[0], 1e3 * q[1], 1e3 * q[2], 1e3 * q[3], 1e3 * q[4],
           1e3 * q[5]);
  root = json_object ();
  json_object_set_new (root, "cg", jarr (q, 6));
  json_object_set_new (root, "accel_g", jarr (o->accel, 3));
  isos = json_object ();
  for (i = 0; i < m->niso; i++)
    {
      double dg[3], dl[3];
      json_t *e = json_object ();
      iso_mount_isolator_deflection (m, i, q, dg, dl);
      json_object_set_new (e, "global", jarr (dg, 3));
      json_object_set_new (e, "local", jarr (dl, 3));
      json_object_set_new (isos, m->iso[i].name, e);
      fprintf (out, "isolator %s: global (mm) %.5g %.5g %.5g, local P Q R "
                    "(mm) %.5g %.5g %.5g\n",
               m->iso[i].name, 1e3 * dg[0], 1e3 * dg[1], 1e3 * dg[2],
               1e3 * dl[0], 1e3 * dl[1], 1e3 * dl[2]);
      if (fp)
        {
          fprintf (fp, "%s,isolator_global,%.10g,%.10g,%.10g,,,\n",
                   m->iso[i].name, dg[0], dg[1], dg[2]);
          fprintf (fp, "%s,isolator_local_PQR,%.10g,%.10g,%.10g,,,\n",
                   m->iso[i].name, dl[0], dl[1], dl[2]);
        }
    }
  pts = json_object ();
  for (i = 0; i < m->npts; i++)
    {
      double d[3];
      iso_mount_point_motion (m->pts[i].pos, q, d);
      json_object_set_new (pts, m->pts[i].name, jarr (d, 3));
      fprintf (out, "point %s: (mm) %.5g %.5g %.5g\n", m->pts[i].name,
               1e3 * d[0], 1e3 * d[1], 1e3 * d[2]);
      if (fp)
        fprintf (fp, "%s,point,%.10g,%.10g,%.10g,,,\n", m->pts[i].name, d[0],
                 d[1], d[2]);
    }
  json_object_set_new (root, "points", pts);
  json_object_set_new (root, "isolators", isos);
  st = CLI_OK;
  if (fp)
    st = close_out (&ca, csv);
  free (csv);
  if (st == CLI_OK)
    st = write_json (o, root);
  json_decref (root);
  return st;
}

static int
run_harmonic (const opts *o, iso_mount *m)
{
  iso_mount_modal r;
  iso_mount_grid_params gp = iso_mount_grid_default ();
  double *f = NULL, *mag = NULL, *ph = NULL, f0, f1;
  size_t nf = 0, nloc = m->npts + 1, k, l;
  FILE *out = summary (o);
  json_t *root, *pts;
  char *csv;
  int st, a;
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount harmonic: %s\n",
               iso_mount_message (m));
      return st == ISO_EPARAM ? CLI_EUSAGE : CLI_ENUMERIC;
    }
  f0 = o->have_range ? o->f0 : r.freq_hz[0] / 10;
  f1 = o->have_range ? o->f1 : r.freq_hz[5] * 10;
  gp.per_decade = o->npoints ? o->npoints : 100;
  gp.per_band = 10;
  gp.band = 3;
  if (grid_too_big ("harmonic", gp.per_decade, f0, f1))
    return CLI_EUSAGE;
  st = iso_mount_grid (&r, NULL, f0, f1, &gp, &f, &nf);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount harmonic: cannot build the frequency "
                       "grid on %g:%g Hz\n", f0, f1);
      return CLI_EUSAGE;
    }
  fprintf (stderr, "mount: harmonic base excitation along %c, %g to %g Hz, "
                   "%zu frequencies\n", "XYZ"[o->axis], f0, f1, nf);
  mag = malloc (nf * 3 * nloc * sizeof (double));
  ph = malloc (nf * 3 * nloc * sizeof (double));
  if (!mag || !ph)
    {
      free (f);
      free (mag);
      free (ph);
      fprintf (stderr, "isocont mount: out of memory\n");
      return CLI_ENUMERIC;
    }
  for (k = 0; k < nf; k++)
    {
      double Qr[6], Qi[6];
      st = iso_mount_transmissibility (m, o->axis, f[k], ISO_MOUNT_HYSTERETIC,
                                       NULL, Qr, Qi);
      if (st != CONT_OK)
        {
          fprintf (stderr, "isocont mount harmonic: singular dynamic "
                           "stiffness at %g Hz (%s)\n", f[k],
                   iso_strerror (st));
          free (f);
          free (mag);
          free (ph);
          return CLI_ENUMERIC;
        }
      for (l = 0; l < nloc; l++)
        {
          double dr[3], di[3];
          if (l == 0)
            {
              memcpy (dr, Qr, sizeof dr);
              memcpy (di, Qi, sizeof di);
            }
          else
            {
              iso_mount_point_motion (m->pts[l - 1].pos, Qr, dr);
              iso_mount_point_motion (m->pts[l - 1].pos, Qi, di);
            }
          for (a = 0; a < 3; a++)
            {
              size_t idx = nf * (3 * l + (size_t) a) + k;
              double p = atan2 (di[a], dr[a]) * 180 / M_PI;
              mag[idx] = hypot (dr[a], di[a]);
              if (k > 0)
                {
                  /* unwrap along the sweep */
                  double prev = ph[idx - 1];
                  while (p - prev > 180)
                    p -= 360;
                  while (p - prev < -180)
                    p += 360;
                }
              ph[idx] = p;
            }
        }
    }
  /* summary: peak transmissibility along the excitation axis */
  for (l = 0; l < nloc; l++)
    {
      size_t kmax = 0;
      const double *mm = mag + nf * (3 * l + (size_t) o->axis);
      for (k = 1; k < nf; k++)
        if (mm[k] > mm[kmax])
          kmax = k;
      fprintf (out, "%-12s peak %c transmissibility %.4g at %.4g Hz; at "
                    "%.4g Hz: %.4g\n",
               loc_name (m, l), "xyz"[o->axis], mm[kmax], f[kmax], f[nf - 1],
               mm[nf - 1]);
    }
  csv = csv_name (o, "");
  if (csv)
    {
      cli_atomic ca;
      FILE *fp = open_out (csv, &ca);
      if (!fp)
        st = CLI_EIO;
      else
        {
          fprintf (fp, "freq_hz");
          for (l = 0; l < nloc; l++)
            for (a = 0; a < 3; a++)
              fprintf (fp, ",%s_%s_mag,%s_%s_phase_deg", loc_name (m, l),
                       axis_names[a], loc_name (m, l), axis_names[a]);
          fprintf (fp, "\n");
          for (k = 0; k < nf; k++)
            {
              fprintf (fp, "%.10g", f[k]);
              for (l = 0; l < nloc; l++)
                for (a = 0; a < 3; a++)
                  {
                    size_t idx = nf * (3 * l + (size_t) a) + k;
                    fprintf (fp, ",%.8g,%.8g", mag[idx], ph[idx]);
                  }
              fprintf (fp, "\n");
            }
          st = close_out (&ca, csv);
          if (st == CLI_OK && o->plot)
            {
              /* the magnitudes along the excitation axis */
              char *cmd = plot_columns (csv, 2 + 2 * (size_t) o->axis,
                                        1 + 6 * nloc, 6, "lines", m);
              char title[128];
              snprintf (title, sizeof title,
                        "Acceleration transmissibility, base along %c",
                        "XYZ"[o->axis]);
              st = cmd ? make_plot (o, csv, title, "frequency f (Hz)",
                                    "acceleration transmissibility |a/a0| (1)",
                                    1, 1, cmd)
                       : CLI_EIO;
              free (cmd);
            }
        }
      free (csv);
    }
  root = json_object ();
  pts = json_object ();
  for (l = 0; l < nloc; l++)
    {
      json_t *e = json_object ();
      json_object_set_new (e, "freq_hz", jarr (f, nf));
      for (a = 0; a < 3; a++)
        {
          json_t *c = json_object ();
          json_object_set_new (c, "mag",
                               jarr (mag + nf * (3 * l + (size_t) a), nf));
          json_object_set_new (c, "phase_deg",
                               jarr (ph + nf * (3 * l + (size_t) a), nf));
          json_object_set_new (e, axis_names[a], c);
        }
      json_object_set_new (pts, loc_name (m, l), e);
    }
  json_object_set_new (root, "axis", json_string (axis_names[o->axis]));
  json_object_set_new (root, "points", pts);
  if (st == CLI_OK)
    st = write_json (o, root);
  json_decref (root);
  free (f);
  free (mag);
  free (ph);
  return st;
}

static int
file_exists (const char *path)
{
  FILE *fp = fopen (path, "r");
  if (!fp)
    return 0;
  fclose (fp);
  return 1;
}

/* 1 (with a message naming the PSD) if the input grms or a response
 * (grms, PSD at a frequency) is not finite: a PSD so large that its
 * results overflow cannot be meant, and JSON has no inf. */
static int
random_overflows (const iso_mount *m, const iso_mount_psd *psd,
                  const double *so, size_t nf, const double *grms)
{
  size_t nloc = m->npts + 1, i, bad = (size_t) -1;
  double gin = iso_mount_psd_grms (psd);
  for (i = 0; i < 3 * nloc && bad == (size_t) -1; i++)
    if (!isfinite (grms[i]))
      bad = i / 3;
  for (i = 0; i < nf * 3 * nloc && bad == (size_t) -1; i++)
    if (!isfinite (so[i]))
      bad = i / (3 * nf);
  if (isfinite (gin) && bad == (size_t) -1)
    return 0;
  fprintf (stderr, "isocont mount random: --psd: the levels are too large, "
           "%s overflows (input %g grms); scale the PSD down\n",
           isfinite (gin) ? "the response" : "the input grms", gin);
  if (bad != (size_t) -1)
    fprintf (stderr, "isocont mount random: first at %s\n",
             loc_name (m, bad));
  return 1;
}

static int
run_random (const opts *o, iso_mount *m)
{
  iso_mount_modal r;
  iso_mount_psd *psd;
  char err[512];
  double *f = NULL, *so = NULL, *grms = NULL, f0, f1;
  size_t nf = 0, nloc = m->npts + 1, k, l;
  FILE *out = summary (o);
  json_t *root, *g;
  char *csv;
  int st, a;
  if (strchr (o->psd, ':') && !file_exists (o->psd))
    psd = iso_mount_psd_parse (o->psd, err, sizeof err);
  else
    psd = iso_mount_psd_read (o->psd, err, sizeof err);
  if (!psd)
    {
      fprintf (stderr, "isocont mount random: --psd: %s\n", err);
      return CLI_EUSAGE;
    }
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount random: %s\n",
               iso_mount_message (m));
      iso_mount_psd_free (psd);
      return st == ISO_EPARAM ? CLI_EUSAGE : CLI_ENUMERIC;
    }
  f0 = psd->f[0];
  f1 = psd->f[psd->n - 1];
  if (o->have_range)
    {
      f0 = fmax (f0, o->f0);
      f1 = fmin (f1, o->f1);
      if (!(f1 > f0))
        {
          fprintf (stderr, "isocont mount random: --range %g:%g does not "
                           "overlap the PSD (%g to %g Hz)\n",
                   o->f0, o->f1, psd->f[0], psd->f[psd->n - 1]);
          iso_mount_psd_free (psd);
          return CLI_EUSAGE;
        }
    }
  st = iso_mount_grid (&r, psd, f0, f1, NULL, &f, &nf);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount random: cannot build the grid\n");
      iso_mount_psd_free (psd);
      return CLI_ENUMERIC;
    }
  fprintf (stderr, "mount: random base excitation along %c, %g to %g Hz "
                   "(input %.4g grms), %zu frequencies\n",
           "XYZ"[o->axis], f0, f1, iso_mount_psd_grms (psd), nf);
  so = malloc (nf * 3 * nloc * sizeof (double));
  grms = malloc (3 * nloc * sizeof (double));
  if (!so || !grms)
    {
      fprintf (stderr, "isocont mount: out of memory\n");
      st = CLI_ENUMERIC;
      goto done;
    }
  st = iso_mount_random (m, o->axis, psd, f, nf, so, grms);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount random: %s\n", iso_strerror (st));
      st = CLI_ENUMERIC;
      goto done;
    }
  if (random_overflows (m, psd, so, nf, grms))
    {
      st = CLI_EUSAGE; /* nothing written: no key may go missing */
      goto done;
    }
  fprintf (out, "input: %.5g grms along %c\n", iso_mount_psd_grms (psd),
           "XYZ"[o->axis]);
  for (l = 0; l < nloc; l++)
    fprintf (out, "%-12s grms x %.5g  y %.5g  z %.5g\n", loc_name (m, l),
             grms[3 * l], grms[3 * l + 1], grms[3 * l + 2]);
  csv = csv_name (o, "");
  if (csv)
    {
      cli_atomic ca;
      FILE *fp = open_out (csv, &ca);
      if (!fp)
        st = CLI_EIO;
      else
        {
          fprintf (fp, "freq_hz,input_g2_per_hz");
          for (l = 0; l < nloc; l++)
            for (a = 0; a < 3; a++)
              fprintf (fp, ",%s_%s_g2_per_hz", loc_name (m, l),
                       axis_names[a]);
          fprintf (fp, "\n");
          for (k = 0; k < nf; k++)
            {
              fprintf (fp, "%.10g,%.8g", f[k], iso_mount_psd_eval (psd, f[k]));
              for (l = 0; l < nloc; l++)
                for (a = 0; a < 3; a++)
                  fprintf (fp, ",%.8g", so[nf * (3 * l + (size_t) a) + k]);
              fprintf (fp, "\n");
            }
          st = close_out (&ca, csv);
          if (st == CLI_OK && o->plot)
            {
              /* the input and the responses along the excitation axis */
              char *cmd = plot_columns (csv, 3 + (size_t) o->axis,
                                        2 + 3 * nloc, 3, "lines", m);
              if (cmd)
                {
                  size_t len = strlen (cmd) + strlen (csv) + 64;
                  char *c2 = malloc (len);
                  if (c2)
                    snprintf (c2, len, "%s, '%s' using 1:2 with lines lw 2 "
                                       "title 'input'", cmd, csv);
                  free (cmd);
                  cmd = c2;
                }
              char title[128];
              snprintf (title, sizeof title,
                        "Acceleration PSD, base along %c", "XYZ"[o->axis]);
              st = cmd ? make_plot (o, csv, title, "frequency f (Hz)",
                                    "acceleration PSD (g^2/Hz)", 1, 1, cmd)
                       : CLI_EIO;
              free (cmd);
            }
        }
      free (csv);
    }
  root = json_object ();
  g = json_object ();
  for (l = 0; l < nloc; l++)
    json_object_set_new (g, loc_name (m, l), jxyz (grms + 3 * l));
  json_object_set_new (root, "grms", g);
  json_object_set_new (root, "axis", json_string (axis_names[o->axis]));
  json_object_set_new (root, "input_grms",
                       json_real (iso_mount_psd_grms (psd)));
  json_object_set_new (root, "range_hz", json_pack ("[ff]", f0, f1));
  if (st == CLI_OK)
    st = write_json (o, root);
  json_decref (root);
done:
  free (f);
  free (so);
  free (grms);
  iso_mount_psd_free (psd);
  return st;
}

static int
run_shock (const opts *o, iso_mount *m)
{
  iso_mount_modal r;
  iso_mount_halfsine pulse;
  double C[36], *t = NULL, *u = NULL, *acc = NULL, t_end;
  double fn[100], srs[100];
  size_t nt = o->npoints ? o->npoints : 2000, nloc = m->npts + 1, k, l;
  FILE *out = summary (o);
  json_t *root, *pa, *pd;
  char *csv;
  int st, a;
  st = iso_mount_modal_solve (m, &r);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount shock: %s\n",
               iso_mount_message (m));
      return st == ISO_EPARAM ? CLI_EUSAGE : CLI_ENUMERIC;
    }
  pulse.amp_g = o->amplitude;
  pulse.dur = o->duration;
  t_end = o->t_end > 0 ? o->t_end : pulse.dur + 5.0 / r.freq_hz[0];
  if (!(t_end * r.freq_hz[5] <= MOUNT_CYCLES_MAX) || nt > MOUNT_NF_MAX)
    {
      fprintf (stderr, "isocont mount shock: %g s simulated (--duration, "
               "--time) are %.3g cycles of the highest mode at %g Hz and %zu "
               "samples (--npoints); at most %g of each\n", t_end,
               t_end * r.freq_hz[5], r.freq_hz[5], nt, MOUNT_NF_MAX);
      return CLI_EUSAGE;
    }
  iso_mount_viscous (m, &r, C);
  fprintf (stderr, "mount: shock, half-sine %g g / %g ms along %c, %g s "
                   "simulated\n",
           pulse.amp_g, 1e3 * pulse.dur, "XYZ"[o->axis], t_end);
  t = malloc (nt * sizeof (double));
  u = malloc (6 * nt * sizeof (double));
  acc = malloc (6 * nt * sizeof (double));
  if (!t || !u || !acc)
    {
      fprintf (stderr, "isocont mount: out of memory\n");
      st = CLI_ENUMERIC;
      goto done;
    }
  for (k = 0; k < nt; k++)
    t[k] = t_end * (double) k / (double) (nt - 1);
  st = iso_mount_integrate (m, C, o->axis, iso_mount_halfsine_accel, &pulse,
                            pulse.dur, t, nt, u, acc, NULL);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount shock: time integration failed: %s\n",
               iso_strerror (st));
      st = CLI_ENUMERIC;
      goto done;
    }
  for (k = 0; k < 100; k++)
    fn[k] = 5.0 * pow (2000.0 / 5.0, (double) k / 99.0);
  fprintf (stderr, "mount: shock response spectrum (zeta %g), 5 to 2000 Hz\n",
           o->zeta);
  st = iso_mount_srs (&pulse, o->zeta, fn, 100, srs, NULL);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount shock: SRS failed: %s\n",
               iso_strerror (st));
      st = CLI_ENUMERIC;
      goto done;
    }
  root = json_object ();
  pa = json_object ();
  pd = json_object ();
  for (l = 0; l < nloc; l++)
    {
      double peak_a[3] = { 0, 0, 0 }, peak_u[3] = { 0, 0, 0 };
      for (k = 0; k < nt; k++)
        {
          double da[3], du[3];
          if (l == 0)
            {
              memcpy (da, acc + 6 * k, sizeof da);
              memcpy (du, u + 6 * k, sizeof du);
            }
          else
            {
              iso_mount_point_motion (m->pts[l - 1].pos, acc + 6 * k, da);
              iso_mount_point_motion (m->pts[l - 1].pos, u + 6 * k, du);
            }
          for (a = 0; a < 3; a++)
            {
              double ag = da[a] / ISO_MOUNT_G0;
              if (fabs (ag) > fabs (peak_a[a]))
                peak_a[a] = ag;
              if (fabs (du[a]) > fabs (peak_u[a]))
                peak_u[a] = du[a];
            }
        }
      json_object_set_new (pa, loc_name (m, l), jxyz (peak_a));
      json_object_set_new (pd, loc_name (m, l), jxyz (peak_u));
      fprintf (out, "%-12s peak accel (g) x %.4g  y %.4g  z %.4g;  peak "
                    "rel. displ. (mm) x %.4g  y %.4g  z %.4g\n",
               loc_name (m, l), peak_a[0], peak_a[1], peak_a[2],
               1e3 * peak_u[0], 1e3 * peak_u[1], 1e3 * peak_u[2]);
    }
  json_object_set_new (root, "peak_accel_g", pa);
  json_object_set_new (root, "peak_rel_disp_m", pd);
  json_object_set_new (root, "axis", json_string (axis_names[o->axis]));
  json_object_set_new (root, "pulse",
                       json_pack ("{sfsfss}", "amplitude_g", pulse.amp_g,
                                  "duration_s", pulse.dur, "shape",
                                  "half-sine"));
  {
    json_t *s = json_object ();
    json_object_set_new (s, "zeta", json_real (o->zeta));
    json_object_set_new (s, "freq_hz", jarr (fn, 100));
    json_object_set_new (s, "accel_g", jarr (srs, 100));
    json_object_set_new (root, "srs", s);
  }
  st = CLI_OK;
  csv = csv_name (o, "");
  if (csv)
    {
      cli_atomic ca;
      FILE *fp = open_out (csv, &ca);
      if (!fp)
        st = CLI_EIO;
      else
        {
          fprintf (fp, "t_s,base_g");
          for (l = 0; l < nloc; l++)
            for (a = 0; a < 3; a++)
              fprintf (fp, ",%s_%s_accel_g", loc_name (m, l), axis_names[a]);
          for (l = 0; l < nloc; l++)
            for (a = 0; a < 3; a++)
              fprintf (fp, ",%s_%s_rel_disp_m", loc_name (m, l),
                       axis_names[a]);
          fprintf (fp, "\n");
          for (k = 0; k < nt; k++)
            {
              double da[3], du[3];
              fprintf (fp, "%.8g,%.8g", t[k],
                       iso_mount_halfsine_accel (t[k], &pulse) / ISO_MOUNT_G0);
              for (l = 0; l < nloc; l++)
                {
                  if (l == 0)
                    memcpy (da, acc + 6 * k, sizeof da);
                  else
                    iso_mount_point_motion (m->pts[l - 1].pos, acc + 6 * k,
                                            da);
                  for (a = 0; a < 3; a++)
                    fprintf (fp, ",%.8g", da[a] / ISO_MOUNT_G0);
                }
              for (l = 0; l < nloc; l++)
                {
                  if (l == 0)
                    memcpy (du, u + 6 * k, sizeof du);
                  else
                    iso_mount_point_motion (m->pts[l - 1].pos, u + 6 * k, du);
                  for (a = 0; a < 3; a++)
                    fprintf (fp, ",%.8g", du[a]);
                }
              fprintf (fp, "\n");
            }
          st = close_out (&ca, csv);
        }
      if (st == CLI_OK)
        {
          char *scsv = csv_name (o, "_srs");
          cli_atomic sa;
          FILE *sp = scsv ? open_out (scsv, &sa) : NULL;
          if (!sp)
            st = CLI_EIO;
          else
            {
              fprintf (sp, "freq_hz,srs_accel_g\n");
              for (k = 0; k < 100; k++)
                fprintf (sp, "%.8g,%.8g\n", fn[k], srs[k]);
              st = close_out (&sa, scsv);
            }
          free (scsv);
        }
      if (st == CLI_OK && o->plot)
        {
          /* base pulse and the absolute accelerations along the axis */
          size_t len = 256 + 64 * (nloc + 1) + strlen (csv) * (nloc + 1);
          for (l = 1; l < nloc; l++)
            len += strlen (loc_name (m, l));
          char *cmd = malloc (len), title[128];
          if (!cmd)
            st = CLI_EIO;
          else
            {
              /* the whole pulse in view: the time axis from a little
               * before its start and head room above its peak */
              size_t used = (size_t) snprintf (
                  cmd, len, "set xrange [%.6g:*]\nset offsets 0, 0, "
                  "graph 0.08, graph 0.08\n"
                  "plot '%s' using 1:2 with lines lw 2 title 'base pulse'",
                  -0.02 * t_end, csv);
              for (l = 0; l < nloc && used < len; l++)
                used += (size_t) snprintf (
                    cmd + used, len - used,
                    ", '' using 1:%zu with lines title '%s'",
                    3 + 3 * l + (size_t) o->axis,
                    l == 0 ? "C.G." : loc_name (m, l));
              snprintf (title, sizeof title,
                        "Half-sine %g g / %g ms along %c: absolute "
                        "acceleration",
                        pulse.amp_g, 1e3 * pulse.dur, "XYZ"[o->axis]);
              st = make_plot (o, csv, title, "time t (s)",
                              "absolute acceleration (g)", 0, 0, cmd);
              free (cmd);
            }
        }
      free (csv);
    }
  if (st == CLI_OK)
    st = write_json (o, root);
  json_decref (root);
done:
  free (t);
  free (u);
  free (acc);
  return st;
}

int
cli_mount (int argc, char **argv)
{
  opts o;
  iso_mount *m = NULL;
  char err[1024];
  int help, st, i;
  gsl_set_error_handler_off ();
  if (argc < 2 || strcmp (argv[1], "--help") == 0
      || strcmp (argv[1], "-h") == 0 || strcmp (argv[1], "help") == 0)
    {
      usage (argc < 2 ? stderr : stdout, -1);
      return argc < 2 ? CLI_EUSAGE : CLI_OK;
    }
  memset (&o, 0, sizeof o);
  o.analysis = -1;
  for (i = 0; i < 5; i++)
    if (strcmp (argv[1], an_names[i]) == 0)
      o.analysis = i;
  if (o.analysis < 0)
    {
      fprintf (stderr, "isocont mount: unknown analysis '%s' (modal, static, "
                       "harmonic, random or shock)\n", argv[1]);
      return CLI_EUSAGE;
    }
  o.accel[2] = -1.0;
  o.axis = ISO_MOUNT_Z;
  o.amplitude = 20.0;
  o.duration = 0.011;
  o.zeta = 0.05;
  st = parse_args (argc, argv, &o, &help);
  if (help)
    {
      usage (stdout, o.analysis);
      return CLI_OK;
    }
  if (st != CLI_OK)
    return st;
  st = iso_mount_read_file (o.model, &m, err, sizeof err);
  if (st != CONT_OK)
    {
      fprintf (stderr, "isocont mount: %s\n", err);
      return CLI_EUSAGE;
    }
  fprintf (stderr, "mount: %s: %zu isolators, %zu output points, mass %g "
                   "kg\n", o.model, m->niso, m->npts, m->mass);
  switch (o.analysis)
    {
    case AN_MODAL:
      st = run_modal (&o, m);
      break;
    case AN_STATIC:
      st = run_static (&o, m);
      break;
    case AN_HARMONIC:
      st = run_harmonic (&o, m);
      break;
    case AN_RANDOM:
      st = run_random (&o, m);
      break;
    default:
      st = run_shock (&o, m);
      break;
    }
  iso_mount_free (m);
  return st;
}
