/* isolators/mount6/mount6.h -- linear six-degree-of-freedom mount analysis.
 *
 * Part of isocont (libiso).  A rigid body on linear isolators (thesis
 * chapter 2, "VIASoft"; doc/models.md, Six-DOF mount): modal, static, harmonic,
 * random and shock analysis.  Independent of the continuation core.
 *
 * Coordinates and conventions (SI units throughout):
 *   q = [x, y, z, alpha, beta, gamma] at the C.G.: translations (m) and
 *   small rotations (rad) about the global X, Y, Z axes.
 *   A point at a (w.r.t. the C.G.) moves by d = T(a) q with
 *     T(a) = [ I3 | -[a]x ],   [a]x v = a x v.
 *   Isolator i: principal stiffnesses k_i = (kP, kQ, kR) (N/m), loss
 *   factors eta_i, orientation R_i whose columns are the P, Q, R axes in
 *   body coordinates;  k_i(global) = R_i diag(k) R_i^T,
 *     K = sum_i T_i^T R_i diag(k)     R_i^T T_i,
 *     H = sum_i T_i^T R_i diag(eta k) R_i^T T_i   (hysteretic part).
 *   M = diag(m, m, m, J),  J = [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],
 *   [-Ixz,-Iyz,Izz]] (products of inertia enter with a minus sign).
 *   All 6x6 matrices are row-major double[36].
 *
 * Nothing here prints, exits or aborts; functions return CONT_OK (0) or a
 * negative status (CONT_EINVAL, CONT_ENOMEM, CONT_ESING, CONT_ELAPACK,
 * CONT_EGSL, ISO_EPARAM).  No input reaches GSL's error handler, so callers
 * need not replace it.
 *
 * Messages: each object keeps its last message (no caller buffers).  A
 * function that operates on an existing mount (iso_mount_validate, the
 * analyses, iso_mount_nsys) clears the mount's message when it starts and
 * on failure records there a message naming the problem, read with
 * iso_mount_message.  A function that creates an object and fails before
 * one exists (the readers of iso_io.h, iso_mount_psd_parse and
 * iso_mount_psd_read) writes its message into the caller's err buffer
 * instead (size errlen; NULL or 0 writes nothing).
 */
#ifndef ISO_MOUNT6_H
#define ISO_MOUNT6_H

#include <stddef.h>

#include "nsys.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Standard gravity (m/s^2) used to convert g to SI. */
#define ISO_MOUNT_G0 9.80665

/* Size of the message a mount keeps (iso_mount_message), with the NUL. */
#define ISO_MOUNT_MSG_MAX 512

/* Maximum length of isolator / point names, including the NUL. */
#define ISO_MOUNT_NAME_MAX 64

/* Axes of base excitation / output. */
enum
{
  ISO_MOUNT_X = 0,
  ISO_MOUNT_Y = 1,
  ISO_MOUNT_Z = 2
};

/* Terms of a polynomial element of an isolator axis (iso_mount_nl). */
#define ISO_MOUNT_NL_MAXTERMS 8

/* Nonlinear elements per principal axis of an isolator. */
#define ISO_MOUNT_NL_PER_AXIS 3

/* A nonlinear element on one principal axis of an isolator (plain data;
 * kind 0 = unused slot).  The law is that of the nsys element of the same
 * kind (nsys.h: NSYS_POLY_SPRING, NSYS_POLY_DAMPER, NSYS_HSLDS,
 * NSYS_GEOM_DAMPER, NSYS_JENKINS, NSYS_HSLDS_SLIDER), in SI units, acting
 * on the axial relative displacement r = n . (T(a) q - e_base z) of the
 * mount point (n the axis, small rotations).  The elements of an axis act
 * in parallel; if one of them is of a spring type (all kinds but the two
 * dampers), they REPLACE the linear spring k of the axis in the nonlinear
 * system (add a POLY_SPRING with r^1 to keep a linear spring in parallel,
 * e.g. with a JENKINS element); dampers alone add to the linear spring. */
typedef struct
{
  int kind;                            /* NSYS_* or 0 (none)            */
  size_t nterms;                       /* polynomial terms (<= MAXTERMS) */
  int powers[ISO_MOUNT_NL_MAXTERMS];   /* integer powers >= 0            */
  double coef[ISO_MOUNT_NL_MAXTERMS];  /* N/m^p (spring), N (s/m)^p     */
  int signed_powers;                   /* POLY_DAMPER: |r'|^{p-1} r'     */
  double k;      /* stiffness scale (N/m): HSLDS vertical spring k_v,
                    JENKINS / HSLDS_SLIDER spring                        */
  double a;      /* length scale (m) > 0                                 */
  double gamma;  /* HSLDS stiffness ratio 2 k_h / k_v                    */
  double delta;  /* HSLDS L0 / a > 1                                     */
  double c;      /* GEOM_DAMPER coefficient of each horizontal damper
                    (N s/m)                                              */
  double fs;     /* slip force (N) > 0                                   */
  int lin;       /* HSLDS: 1 includes the vertical spring k_v            */
  int taylor;    /* HSLDS: 0 exact law, odd 1..15 Taylor order           */
} iso_mount_nl;

/* One isolator (plain data). */
typedef struct
{
  char name[ISO_MOUNT_NAME_MAX];
  double pos[3];   /* position w.r.t. the C.G., body axes (m)          */
  double k[3];     /* stiffness along P, Q, R (N/m), >= 0               */
  double eta[3];   /* loss factors along P, Q, R (1), >= 0              */
  double R[9];     /* row-major rotation; column j = axis j (P, Q, R)
                      in body coordinates; orthonormal, det +1          */
  /* Optional frequency table (ntab = 0: none).  Arrays owned by the
   * isolator (freed by iso_mount_free), f strictly increasing (Hz),
   * tab_k[3 j + a] / tab_eta[3 j + a] = stiffness / loss factor of axis a
   * at f[j]; linearly interpolated, constant outside the table. */
  size_t ntab;
  double *tab_f;
  double *tab_k;
  double *tab_eta;
  /* Optional viscous dampers along P, Q, R (N s/m, >= 0, default 0):
   * used by the nonlinear system (iso_mount_nsys) only; the linear
   * analyses keep their loss-factor (or modal viscous) damping. */
  double c[3];
  /* Optional nonlinear elements per axis (kind 0: none).  An axis with a
   * spring-type element has its linear spring replaced by the element in
   * iso_mount_nsys; k[axis] is then the small-amplitude tangent stiffness
   * (the sum of iso_mount_nl_tangent over the axis's elements) used by the
   * linear analyses and by the loss term eta k of that axis (the mount
   * file reader sets it). */
  iso_mount_nl nl[3][ISO_MOUNT_NL_PER_AXIS];
} iso_mount_isolator;

/* One output point (plain data). */
typedef struct
{
  char name[ISO_MOUNT_NAME_MAX];
  double pos[3]; /* position w.r.t. the C.G. (m) */
} iso_mount_point;

/* The mount system (plain data, owned arrays). */
typedef struct
{
  double mass;       /* kg, > 0                                          */
  double inertia[6]; /* Ixx, Iyy, Izz, Ixy, Iyz, Ixz about the C.G.
                        (kg m^2); products as in the thesis tables       */
  size_t niso;
  iso_mount_isolator *iso; /* niso entries                               */
  size_t npts;
  iso_mount_point *pts;    /* npts entries                               */
  char message[ISO_MOUNT_MSG_MAX]; /* last failure message of a function
                              on the mount ("" if none; see the top)    */
} iso_mount;

/* ---- Model (mount6_model.c) ----------------------------------------- */

/* Allocates a system with niso isolators and npts points, all zero
 * except identity orientations and empty tables.  NULL on failure. */
iso_mount *iso_mount_alloc (size_t niso, size_t npts);

/* Frees m and every table it owns.  NULL-safe. */
void iso_mount_free (iso_mount *m);

/* The message of the last function on m that failed since it started
 * ("" when it succeeded; see the top).  Owned by m, valid until the next
 * function on m.  "" for NULL. */
const char *iso_mount_message (const iso_mount *m);

/* Deep copy of m (its message not included; NULL on allocation
 * failure). */
iso_mount *iso_mount_clone (const iso_mount *m);

/* R = Rz(psi) Ry(theta) Rx(phi), angles in degrees, row-major R[9]:
 * the columns are the isolator's P, Q, R axes in body coordinates. */
void iso_mount_rotation_zyx (double psi_deg, double theta_deg,
                             double phi_deg, double R[9]);

/* Point kinematics: T(a) = [I3 | -[a]x], row-major 3x6 T[18]. */
void iso_mount_point_matrix (const double a[3], double T[18]);

/* d = T(a) q: displacement (or velocity, acceleration) of the point a for
 * the C.G. motion q[6]. */
void iso_mount_point_motion (const double a[3], const double q[6],
                             double d[3]);

/* Mass matrix M (row-major 6x6) from mass and inertia (see top). */
void iso_mount_mass (const iso_mount *m, double M[36]);

/* Stiffness K and hysteretic matrix H (row-major 6x6), at frequency
 * f_hz when an isolator has a table (f_hz < 0 or NaN: the nominal k,
 * eta).  Either output may be NULL.  Returns CONT_OK or CONT_EINVAL. */
int iso_mount_stiffness (const iso_mount *m, double f_hz, double K[36],
                         double H[36]);

/* Checks the model: mass > 0 and finite, J positive definite, k, eta
 * >= 0 and finite, R orthonormal with det +1, tables increasing and
 * non-negative, and K non-singular (no free rigid-body direction).
 * Returns CONT_OK, CONT_EINVAL (m NULL) or ISO_EPARAM with a message
 * naming the problem in m (iso_mount_message). */
int iso_mount_validate (iso_mount *m);

/* ---- Modal analysis (mount6_modal.c) -------------------------------- */

/* Modal results. */
typedef struct
{
  double omega[6];    /* natural angular frequencies (rad/s), ascending */
  double freq_hz[6];  /* omega / 2 pi                                   */
  double phi[36];     /* mass-normalised shapes: phi[6 i + j] = DOF i of
                         mode j (phi^T M phi = I)                       */
  double eff_mass[36];/* modal effective mass: eff_mass[6 j + d] =
                         (phi_j^T M e_d)^2 (kg for d < 3, kg m^2 else);
                         sum over j equals M[d][d]                      */
  double eff_frac[36];/* eff_mass / M[d][d]                             */
  double eta[6];      /* modal loss factor phi_j^T H phi_j / omega_j^2  */
  double elastic_centre[3]; /* point c (m, w.r.t. C.G.) minimising the
                         translation-rotation coupling of K about c:
                         Ktr(c) = Ktt [c]x + Ktr                        */
  double coupling;    /* || Ktr(c) ||_F / sqrt(||Ktt||_F ||Krr||_F),
                         0 when the elastic centre decouples exactly    */
  double coupling_cg; /* the same about the C.G. (c = 0)                */
} iso_mount_modal;

/* Solves K phi = omega^2 M phi (LAPACKE dsygv) with the nominal K.
 * Returns CONT_OK, CONT_EINVAL, ISO_EPARAM (K not positive definite: the
 * message in m names the free direction) or CONT_ELAPACK. */
int iso_mount_modal_solve (iso_mount *m, iso_mount_modal *res);

/* ---- Static analysis (mount6_static.c) ------------------------------ */

/* Static deflection under a constant acceleration field accel_g (in g,
 * global axes): K q = F, F = [m g0 accel_g; 0, 0, 0] (the inertial load
 * m a acts at the C.G.; accel_g = (0, 0, -1) is gravity along -Z).
 * q[6] = C.G. translation (m) and rotation (rad).
 * Returns CONT_OK, CONT_EINVAL, ISO_EPARAM (singular K) or CONT_ELAPACK,
 * with a message in m (iso_mount_message). */
int iso_mount_static (iso_mount *m, const double accel_g[3], double q[6]);

/* Deflection of isolator i for C.G. motion q: global axes d_global[3]
 * and isolator axes d_local[3] = R_i^T d_global (either may be NULL). */
void iso_mount_isolator_deflection (const iso_mount *m, size_t i,
                                    const double q[6], double d_global[3],
                                    double d_local[3]);

/* ---- Harmonic analysis (mount6_harmonic.c) -------------------------- */

/* Damping model of the frequency response. */
enum
{
  ISO_MOUNT_HYSTERETIC = 0, /* K + i H (loss factors, the default)       */
  ISO_MOUNT_VISCOUS = 1     /* K + i omega C, C of iso_mount_viscous     */
};

/* Response to unit base translation along 'axis' at f_hz (> 0):
 *   (-w^2 M + K + i D) Q = (K + i D) e_axis,
 * D = H(f) (hysteretic) or w C (viscous; C[36] required, else NULL),
 * solved with LAPACKE zgesv.  Q_re[6], Q_im[6]: absolute C.G. motion per
 * unit base motion = acceleration transmissibility (absolute / base
 * acceleration).  Returns CONT_OK, CONT_EINVAL, CONT_ESING. */
int iso_mount_transmissibility (const iso_mount *m, int axis, double f_hz,
                                int damping, const double C[36],
                                double Q_re[6], double Q_im[6]);

/* ---- Random vibration (mount6_random.c) ----------------------------- */

/* A PSD breakpoint table (f in Hz increasing, S in g^2/Hz > 0),
 * log-log interpolated between breakpoints, zero outside. */
typedef struct
{
  size_t n;
  double *f;
  double *s;
} iso_mount_psd;

/* Parses "F1:S1,F2:S2,..." (n >= 2).  NULL with a message on error. */
iso_mount_psd *iso_mount_psd_parse (const char *spec, char *err,
                                    size_t errlen);

/* Reads a two-column text file "f S" (# comments).  NULL on error. */
iso_mount_psd *iso_mount_psd_read (const char *path, char *err,
                                   size_t errlen);

/* Allocates a table of n breakpoints (zeroed).  NULL on failure. */
iso_mount_psd *iso_mount_psd_alloc (size_t n);
void iso_mount_psd_free (iso_mount_psd *p); /* NULL-safe */

/* S(f) by log-log interpolation:
 *   S(f) = S_j (f / f_j)^{ln(S_{j+1}/S_j) / ln(f_{j+1}/f_j)},
 * 0 outside [f_0, f_{n-1}]. */
double iso_mount_psd_eval (const iso_mount_psd *p, double f);

/* Overall level: sqrt of the exact integral of the log-log PSD (grms). */
double iso_mount_psd_grms (const iso_mount_psd *p);

/* Options of the frequency grid for random response. */
typedef struct
{
  size_t per_decade; /* log-spaced points per decade (background)       */
  double band;       /* refine f_n (1 +- band * max(eta_n, 0.01))       */
  size_t per_band;   /* points per half-power bandwidth inside the band */
} iso_mount_grid_params;

iso_mount_grid_params iso_mount_grid_default (void);

/* Builds the grid on [f0, f1] (Hz): log background plus dense points
 * around each natural frequency in 'modal' and the PSD breakpoints.
 * On success *f is malloc'ed (free()) with *nf points.  Returns CONT_OK,
 * CONT_EINVAL or CONT_ENOMEM. */
int iso_mount_grid (const iso_mount_modal *modal, const iso_mount_psd *psd,
                    double f0, double f1, const iso_mount_grid_params *gp,
                    double **f, size_t *nf);

/* Random response to a base acceleration PSD along 'axis' on grid
 * f[nf]: for each output location l (0 = C.G. translation, 1..npts =
 * points) and direction a,
 *   S_out(f) = |H_la(f)|^2 S_in(f),   H = acceleration transmissibility
 * (direct receptance, hysteretic damping, tables honoured), and
 *   grms[3 l + a] = sqrt( integral S_out df )  (trapezoid on the grid).
 * psd_out (may be NULL) receives S_out[(nf * (3 l + a)) + k] (g^2/Hz),
 * size nf * 3 * (npts + 1); grms has 3 * (npts + 1) entries.
 * Returns CONT_OK, CONT_EINVAL, CONT_ESING. */
int iso_mount_random (const iso_mount *m, int axis, const iso_mount_psd *psd,
                      const double f[], size_t nf, double psd_out[],
                      double grms[]);

/* ---- Shock (mount6_shock.c) ----------------------------------------- */

/* Viscous equivalent of the loss factors (doc/models.md, thesis eq. 2-65
 * corrected): C = M Phi diag(2 zeta_n omega_n) Phi^T M, zeta_n =
 * eta_n / 2, eta_n the modal loss factors of 'modal'. */
void iso_mount_viscous (const iso_mount *m, const iso_mount_modal *modal,
                        double C[36]);

/* Base acceleration along the excitation axis (m/s^2) at time t. */
typedef double (*iso_mount_base_fn) (double t, void *data);

/* Options of the time integration. */
typedef struct
{
  double epsabs;  /* absolute tolerance on the state (m, m/s)          */
  double epsrel;  /* relative tolerance                                */
  double h0;      /* initial step (s)                                  */
} iso_mount_ode_params;

iso_mount_ode_params iso_mount_ode_default (void);

/* Integrates M u'' + C u' + K u = -M e_axis a_b(t) from rest (u = q -
 * q_base, relative C.G. motion; C may be NULL: undamped; K nominal) with
 * GSL odeiv2 (rk8pd), stopping
 * exactly at t_break (> 0, a kink of a_b; <= 0: none) and at every
 * output time t[k] (increasing, >= 0).  Outputs per sample (any may be
 * NULL): u[6 k + i] relative displacement, a[6 k + i] absolute
 * acceleration (-M^-1 (C u' + K u)).  Returns CONT_OK, CONT_EINVAL,
 * CONT_ESING or CONT_EGSL. */
int iso_mount_integrate (const iso_mount *m, const double C[36], int axis,
                         iso_mount_base_fn base, void *data, double t_break,
                         const double t[], size_t nt, double u[], double a[],
                         const iso_mount_ode_params *op);

/* Half-sine base pulse: a_b = amp_g g0 sin(pi t / dur) on [0, dur]. */
typedef struct
{
  double amp_g; /* peak (g)           */
  double dur;   /* duration (s) > 0   */
} iso_mount_halfsine;

/* The pulse as an iso_mount_base_fn (data = iso_mount_halfsine *). */
double iso_mount_halfsine_accel (double t, void *data);

/* Shock response spectrum of the pulse (maximax absolute acceleration
 * of a base-excited SDOF with damping ratio zeta), at natural
 * frequencies fn[n] (Hz), in g, into srs[n]; integrated over the pulse
 * and 2 periods after it.  Returns CONT_OK or an error. */
int iso_mount_srs (const iso_mount_halfsine *pulse, double zeta,
                   const double fn[], size_t n, double srs[],
                   const iso_mount_ode_params *op);

/* ---- Nonlinear six-DOF mount (mount6_nl.c) -------------------------- */

/* What the nonlinear system excites and outputs (plain data; get the
 * defaults from iso_mount_nlfrf_default). */
typedef struct
{
  int base_axis;     /* ISO_MOUNT_X/Y/Z: the base translates along it      */
  double base_amp;   /* Z (m) > 0: base motion z(t) = Z form(Omega t)      */
  int form;          /* NSYS_COS / NSYS_SIN                                */
  char out_point[ISO_MOUNT_NAME_MAX]; /* "" or "cg": the C.G.; else a
                        point name, or an isolator name (its mount point)  */
  int out_axis;      /* ISO_MOUNT_X/Y/Z: output direction (global axes)    */
  int normalise;     /* 1: A1 = |Y1| / Z (transmissibility), 0: |Y1| (m)   */
  int harmonics;     /* HB_ALL or HB_ODD (odd system only)                 */
  double range[2];   /* default Omega range (rad/s); {0, 0}: from the
                        tangent natural frequencies (0.5 w1 .. 1.5 w6)     */
} iso_mount_nlfrf;

/* Defaults: base along Z, Z = 1e-3 m, sin, output the C.G. along Z,
 * normalised, HB_ALL, range {0, 0}. */
iso_mount_nlfrf iso_mount_nlfrf_default (void);

/* 1 if isolator s has a spring-type nonlinear element on axis j (0..2). */
int iso_mount_nl_has_spring (const iso_mount_isolator *s, int j);

/* Small-amplitude tangent stiffness d f / d r at r = 0 of element e
 * (N/m): POLY_SPRING the coefficient of r^1; HSLDS
 * k (lin + gamma (1 - delta)); JENKINS k (stuck slider); HSLDS_SLIDER
 * k (1 + gamma (1 - delta)); dampers 0. */
double iso_mount_nl_tangent (const iso_mount_nl *e);

/* Builds the six-DOF nonlinear system of mount m for the excitation and
 * output of spec (NULL: defaults), in ABSOLUTE coordinates q = [x, y, z,
 * alpha, beta, gamma] of the C.G. (SI units, time in s, Omega in rad/s):
 *
 *   M q'' + C q' + K q + Hs[q] + sum_e w_e f_e(r_e, r_e')
 *       = k_b z + c_b z' + Hs_b[z],        z(t) = Z form(Omega t),
 *
 * M = iso_mount_mass; for isolator i at a_i and axis j with unit vector
 * n = R_i[:, j] and w = T(a_i)^T n, n_b = n . e_base:
 *   linear spring (no spring-type element): K += k w w^T, k_b += k n_b w;
 *   loss factor:  Hs += eta k w w^T, Hs_b += eta k n_b w;
 *   viscous c:    C += c w w^T, c_b += c n_b w;
 *   element:      weights w, wb = -n_b (r = w . q - n_b z).
 * Output y = T(a_p)^T e_out . q (wb_out = 0), A1 = |Y1| / Z when
 * normalise.  The system has one parameter, "Z" (the base amplitude, m,
 * p[1] of the model).  Frequency tables are refused (harmonic balance
 * needs frequency-independent k and eta).  On success *out (owned by the
 * caller, nsys_free) passes nsys_validate.  Returns CONT_OK, CONT_EINVAL,
 * CONT_ENOMEM or ISO_EPARAM, with a message in m (iso_mount_message)
 * naming the isolator/axis. */
int iso_mount_nsys (iso_mount *m, const iso_mount_nlfrf *spec, nsys **out);

#ifdef __cplusplus
}
#endif

#endif /* ISO_MOUNT6_H */
