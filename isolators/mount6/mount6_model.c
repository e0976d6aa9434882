/* isolators/mount6/mount6_model.c -- six-DOF mount: model data, kinematics, M, K, H
 * and validation (doc/models.md, Six-DOF mount).  Part of isocont (libiso). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "cont.h"
#include "iso.h"
#include "mount6.h"
#include "mount6_internal.h"

#define DEG (M_PI / 180.0)

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void
iso_mount_errf (char *err, size_t errlen, const char *fmt, ...)
{
  va_list ap;
  if (!err || errlen == 0)
    return;
  va_start (ap, fmt);
  vsnprintf (err, errlen, fmt, ap);
  va_end (ap);
}

iso_mount *
iso_mount_alloc (size_t niso, size_t npts)
{
  size_t i;
  iso_mount *m = calloc (1, sizeof *m);
  if (!m)
    return NULL;
  m->niso = niso;
  m->npts = npts;
  if (niso)
    {
      m->iso = calloc (niso, sizeof *m->iso);
      if (!m->iso)
        {
          free (m);
          return NULL;
        }
    }
  if (npts)
    {
      m->pts = calloc (npts, sizeof *m->pts);
      if (!m->pts)
        {
          free (m->iso);
          free (m);
          return NULL;
        }
    }
  for (i = 0; i < niso; i++)
    {
      m->iso[i].R[0] = m->iso[i].R[4] = m->iso[i].R[8] = 1.0;
      snprintf (m->iso[i].name, sizeof m->iso[i].name, "%zu", i + 1);
    }
  for (i = 0; i < npts; i++)
    snprintf (m->pts[i].name, sizeof m->pts[i].name, "P%zu", i + 1);
  return m;
}

void
iso_mount_free (iso_mount *m)
{
  size_t i;
  if (!m)
    return;
  for (i = 0; i < m->niso; i++)
    {
      free (m->iso[i].tab_f);
      free (m->iso[i].tab_k);
      free (m->iso[i].tab_eta);
    }
  free (m->iso);
  free (m->pts);
  free (m);
}

iso_mount *
iso_mount_clone (const iso_mount *m)
{
  size_t i;
  iso_mount *c;
  if (!m)
    return NULL;
  c = iso_mount_alloc (m->niso, m->npts);
  if (!c)
    return NULL;
  c->mass = m->mass;
  memcpy (c->inertia, m->inertia, sizeof c->inertia);
  for (i = 0; i < m->npts; i++)
    c->pts[i] = m->pts[i];
  for (i = 0; i < m->niso; i++)
    {
      const iso_mount_isolator *s = &m->iso[i];
      iso_mount_isolator *d = &c->iso[i];
      *d = *s;
      d->ntab = 0;
      d->tab_f = d->tab_k = d->tab_eta = NULL;
      if (s->ntab)
        {
          d->tab_f = malloc (s->ntab * sizeof (double));
          d->tab_k = malloc (3 * s->ntab * sizeof (double));
          d->tab_eta = malloc (3 * s->ntab * sizeof (double));
          if (!d->tab_f || !d->tab_k || !d->tab_eta)
            {
              iso_mount_free (c);
              return NULL;
            }
          d->ntab = s->ntab;
          memcpy (d->tab_f, s->tab_f, s->ntab * sizeof (double));
          memcpy (d->tab_k, s->tab_k, 3 * s->ntab * sizeof (double));
          memcpy (d->tab_eta, s->tab_eta, 3 * s->ntab * sizeof (double));
        }
    }
  return c;
}

/* R = Rz(psi) Ry(theta) Rx(phi) with the standard right-handed
 *   Rx = [[1,0,0],[0,c,-s],[0,s,c]], Ry = [[c,0,s],[0,1,0],[-s,0,c]],
 *   Rz = [[c,-s,0],[s,c,0],[0,0,1]]
 * (doc/errata.md: the thesis's Ry misses a sign). */
void
iso_mount_rotation_zyx (double psi_deg, double theta_deg, double phi_deg,
                        double R[9])
{
  double cz = cos (psi_deg * DEG), sz = sin (psi_deg * DEG);
  double cy = cos (theta_deg * DEG), sy = sin (theta_deg * DEG);
  double cx = cos (phi_deg * DEG), sx = sin (phi_deg * DEG);
  R[0] = cz * cy;
  R[1] = cz * sy * sx - sz * cx;
  R[2] = cz * sy * cx + sz * sx;
  R[3] = sz * cy;
  R[4] = sz * sy * sx + cz * cx;
  R[5] = sz * sy * cx - cz * sx;
  R[6] = -sy;
  R[7] = cy * sx;
  R[8] = cy * cx;
}

void
iso_mount_point_matrix (const double a[3], double T[18])
{
  /* d = t + theta x a = t - a x theta = t - [a]x theta */
  memset (T, 0, 18 * sizeof (double));
  T[0] = T[7] = T[14] = 1.0;
  /* -[a]x = [[0, a3, -a2], [-a3, 0, a1], [a2, -a1, 0]] */
  T[0 * 6 + 4] = a[2];
  T[0 * 6 + 5] = -a[1];
  T[1 * 6 + 3] = -a[2];
  T[1 * 6 + 5] = a[0];
  T[2 * 6 + 3] = a[1];
  T[2 * 6 + 4] = -a[0];
}

void
iso_mount_point_motion (const double a[3], const double q[6], double d[3])
{
  /* d = t + theta x a */
  d[0] = q[0] + q[4] * a[2] - q[5] * a[1];
  d[1] = q[1] + q[5] * a[0] - q[3] * a[2];
  d[2] = q[2] + q[3] * a[1] - q[4] * a[0];
}

void
iso_mount_mass (const iso_mount *m, double M[36])
{
  const double *In = m->inertia; /* Ixx Iyy Izz Ixy Iyz Ixz */
  memset (M, 0, 36 * sizeof (double));
  M[0] = M[7] = M[14] = m->mass;
  M[3 * 6 + 3] = In[0];
  M[4 * 6 + 4] = In[1];
  M[5 * 6 + 5] = In[2];
  M[3 * 6 + 4] = M[4 * 6 + 3] = -In[3];
  M[4 * 6 + 5] = M[5 * 6 + 4] = -In[4];
  M[3 * 6 + 5] = M[5 * 6 + 3] = -In[5];
}

/* Linear interpolation in a table, constant outside. */
static double
tab_interp (size_t n, const double f[], const double v[], size_t stride,
            size_t off, double x)
{
  size_t lo = 0, hi = n - 1;
  double t;
  if (x <= f[0])
    return v[off];
  if (x >= f[n - 1])
    return v[stride * (n - 1) + off];
  while (hi - lo > 1)
    {
      size_t mid = (lo + hi) / 2;
      if (f[mid] <= x)
        lo = mid;
      else
        hi = mid;
    }
  t = (x - f[lo]) / (f[hi] - f[lo]);
  return (1 - t) * v[stride * lo + off] + t * v[stride * hi + off];
}

void
iso_mount_isolator_kd (const iso_mount_isolator *s, double f_hz,
                       double k[3], double eta[3])
{
  int a;
  for (a = 0; a < 3; a++)
    {
      if (s->ntab > 0 && isfinite (f_hz) && f_hz >= 0)
        {
          k[a] = tab_interp (s->ntab, s->tab_f, s->tab_k, 3, (size_t) a, f_hz);
          eta[a] = tab_interp (s->ntab, s->tab_f, s->tab_eta, 3, (size_t) a,
                               f_hz);
        }
      else
        {
          k[a] = s->k[a];
          eta[a] = s->eta[a];
        }
    }
}

/* Adds T^T (R diag(d) R^T) T to A (6x6). */
static void
add_congruence (double A[36], const double a[3], const double R[9],
                const double d[3])
{
  double T[18], kg[9], kT[18];
  int i, j, l;
  iso_mount_point_matrix (a, T);
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      {
        double s = 0;
        for (l = 0; l < 3; l++)
          s += R[3 * i + l] * d[l] * R[3 * j + l];
        kg[3 * i + j] = s;
      }
  for (i = 0; i < 3; i++)
    for (j = 0; j < 6; j++)
      {
        double s = 0;
        for (l = 0; l < 3; l++)
          s += kg[3 * i + l] * T[6 * l + j];
        kT[6 * i + j] = s;
      }
  for (i = 0; i < 6; i++)
    for (j = 0; j < 6; j++)
      {
        double s = 0;
        for (l = 0; l < 3; l++)
          s += T[6 * l + i] * kT[6 * l + j];
        A[6 * i + j] += s;
      }
}

int
iso_mount_stiffness (const iso_mount *m, double f_hz, double K[36],
                     double H[36])
{
  size_t i;
  if (!m)
    return CONT_EINVAL;
  if (K)
    memset (K, 0, 36 * sizeof (double));
  if (H)
    memset (H, 0, 36 * sizeof (double));
  for (i = 0; i < m->niso; i++)
    {
      double k[3], eta[3], ek[3];
      int a;
      iso_mount_isolator_kd (&m->iso[i], f_hz, k, eta);
      for (a = 0; a < 3; a++)
        ek[a] = eta[a] * k[a];
      if (K)
        add_congruence (K, m->iso[i].pos, m->iso[i].R, k);
      if (H)
        add_congruence (H, m->iso[i].pos, m->iso[i].R, ek);
    }
  /* symmetrise against round-off */
  for (i = 0; i < 6; i++)
    {
      size_t j;
      for (j = i + 1; j < 6; j++)
        {
          if (K)
            K[6 * i + j] = K[6 * j + i] = 0.5 * (K[6 * i + j] + K[6 * j + i]);
          if (H)
            H[6 * i + j] = H[6 * j + i] = 0.5 * (H[6 * i + j] + H[6 * j + i]);
        }
    }
  return CONT_OK;
}

static const char *const dof_names[6] = { "x", "y", "z", "alpha (rot X)",
                                          "beta (rot Y)", "gamma (rot Z)" };

const char *
iso_mount_dof_name (int i)
{
  return (i >= 0 && i < 6) ? dof_names[i] : "?";
}

static int
finite3 (const double v[3])
{
  return isfinite (v[0]) && isfinite (v[1]) && isfinite (v[2]);
}

int
iso_mount_check_stiffness (const iso_mount *m, double w2[6], double phi[36],
                           char *err, size_t errlen)
{
  double M[36], K[36], w[6];
  lapack_int info;
  int i;
  iso_mount_mass (m, M);
  iso_mount_stiffness (m, -1.0, K, NULL);
  info = LAPACKE_dsygv (LAPACK_ROW_MAJOR, 1, 'V', 'U', 6, K, 6, M, 6, w);
  if (info < 0)
    {
      iso_mount_errf (err, errlen, "LAPACKE_dsygv: illegal argument %d",
                      (int) -info);
      return CONT_ELAPACK;
    }
  if (info > 0)
    {
      iso_mount_errf (err, errlen,
                      "mass matrix is not positive definite (check "
                      "body.mass and body.inertia)");
      return ISO_EPARAM;
    }
  /* free direction: eigenvalue small relative to the largest */
  if (!(w[0] > 1e-9 * fabs (w[5])) || !(w[5] > 0))
    {
      int imax = 0;
      double vmax = 0, s = 0;
      for (i = 0; i < 6; i++)
        {
          double v = fabs (K[6 * i + 0]); /* column 0 = mode 0 */
          /* scale rotations by the inertia radius so DOFs compare */
          if (i >= 3)
            v *= sqrt (m->inertia[i - 3] / m->mass);
          s += v * v;
          if (v > vmax)
            {
              vmax = v;
              imax = i;
            }
        }
      (void) s;
      iso_mount_errf (err, errlen,
                      "stiffness matrix K is singular: the isolators leave "
                      "a free rigid-body direction (mostly %s; eigenvalue "
                      "ratio %.3g)",
                      dof_names[imax], w[5] > 0 ? w[0] / w[5] : 0.0);
      return ISO_EPARAM;
    }
  if (w2)
    memcpy (w2, w, sizeof w);
  if (phi)
    memcpy (phi, K, 36 * sizeof (double));
  return CONT_OK;
}

int
iso_mount_validate (iso_mount *m)
{
  int what;
  size_t idx;
  if (!m)
    return CONT_EINVAL;
  m->message[0] = '\0';
  return iso_mount_validate_where (m, m->message, sizeof m->message, &what,
                                   &idx);
}

const char *
iso_mount_message (const iso_mount *m)
{
  return m ? m->message : "";
}

/* Checks the body: mass > 0, inertia finite and positive definite. */
static int
check_body (const iso_mount *m, char *err, size_t errlen, int *what)
{
  double J[9], M[36];
  lapack_int info;
  int a, r, c;
  if (!isfinite (m->mass) || m->mass <= 0)
    {
      iso_mount_errf (err, errlen, "body.mass must be positive (got %g)",
                      m->mass);
      *what = ISO_MOUNT_WHERE_MASS;
      return ISO_EPARAM;
    }
  for (a = 0; a < 6; a++)
    if (!isfinite (m->inertia[a]))
      {
        iso_mount_errf (err, errlen, "body.inertia has a non-finite entry");
        *what = ISO_MOUNT_WHERE_INERTIA;
        return ISO_EPARAM;
      }
  iso_mount_mass (m, M);
  for (r = 0; r < 3; r++)
    for (c = 0; c < 3; c++)
      J[3 * r + c] = M[6 * (r + 3) + c + 3];
  info = LAPACKE_dpotrf (LAPACK_ROW_MAJOR, 'U', 3, J, 3);
  if (info != 0)
    {
      iso_mount_errf (err, errlen,
                      "body.inertia is not positive definite (the inertia "
                      "tensor [[Ixx,-Ixy,-Ixz],[-Ixy,Iyy,-Iyz],[-Ixz,-Iyz,"
                      "Izz]] must have positive eigenvalues)");
      *what = ISO_MOUNT_WHERE_INERTIA;
      return ISO_EPARAM;
    }
  return CONT_OK;
}

/* Checks that the orientation R of isolator s is a rotation. */
static int
check_orientation (const iso_mount_isolator *s, char *err, size_t errlen)
{
  const double *R = s->R;
  double det;
  int r, c, a;
  for (r = 0; r < 3; r++)
    for (c = 0; c < 3; c++)
      {
        double d = 0;
        for (a = 0; a < 3; a++)
          d += R[3 * a + r] * R[3 * a + c];
        if (!isfinite (d) || fabs (d - (r == c)) > 1e-6)
          {
            iso_mount_errf (err, errlen, "isolator \"%s\": orientation "
                            "axes are not orthonormal", s->name);
            return ISO_EPARAM;
          }
      }
  det = R[0] * (R[4] * R[8] - R[5] * R[7])
        - R[1] * (R[3] * R[8] - R[5] * R[6])
        + R[2] * (R[3] * R[7] - R[4] * R[6]);
  if (det < 0)
    {
      iso_mount_errf (err, errlen, "isolator \"%s\": orientation axes "
                      "are left-handed (det = -1)", s->name);
      return ISO_EPARAM;
    }
  return CONT_OK;
}

/* Checks the frequency table of isolator s (increasing f >= 0, k and eta
 * finite and >= 0). */
static int
check_table (const iso_mount_isolator *s, char *err, size_t errlen)
{
  size_t j, a;
  for (j = 0; j < s->ntab; j++)
    {
      if (!isfinite (s->tab_f[j]) || s->tab_f[j] < 0
          || (j > 0 && !(s->tab_f[j] > s->tab_f[j - 1])))
        {
          iso_mount_errf (err, errlen, "isolator \"%s\": "
                          "table.freq_hz must be increasing and "
                          ">= 0", s->name);
          return ISO_EPARAM;
        }
      for (a = 0; a < 3; a++)
        if (!isfinite (s->tab_k[3 * j + a]) || s->tab_k[3 * j + a] < 0
            || !isfinite (s->tab_eta[3 * j + a])
            || s->tab_eta[3 * j + a] < 0)
          {
            iso_mount_errf (err, errlen, "isolator \"%s\": table "
                            "row %zu has a negative or non-finite "
                            "value", s->name, j);
            return ISO_EPARAM;
          }
    }
  return CONT_OK;
}

/* Checks isolator s: position, stiffness, loss, orientation, table. */
static int
check_isolator (const iso_mount_isolator *s, char *err, size_t errlen)
{
  int a, st;
  if (!finite3 (s->pos))
    {
      iso_mount_errf (err, errlen, "isolator \"%s\": position is not "
                      "finite", s->name);
      return ISO_EPARAM;
    }
  for (a = 0; a < 3; a++)
    {
      if (!isfinite (s->k[a]) || s->k[a] < 0)
        {
          iso_mount_errf (err, errlen, "isolator \"%s\": stiffness[%d] "
                          "must be >= 0 (got %g)", s->name, a, s->k[a]);
          return ISO_EPARAM;
        }
      if (!isfinite (s->eta[a]) || s->eta[a] < 0)
        {
          iso_mount_errf (err, errlen, "isolator \"%s\": loss_factor "
                          "must be >= 0 (got %g)", s->name, s->eta[a]);
          return ISO_EPARAM;
        }
    }
  if ((st = check_orientation (s, err, errlen)) != CONT_OK)
    return st;
  if (s->ntab)
    return check_table (s, err, errlen);
  return CONT_OK;
}

/* Checks the isolators one by one and that their names are unique;
 * *idx = the index of the wrong one. */
static int
check_isolators (const iso_mount *m, char *err, size_t errlen, int *what,
                 size_t *idx)
{
  size_t i, j;
  int st;
  for (i = 0; i < m->niso; i++)
    {
      *what = ISO_MOUNT_WHERE_ISOLATOR;
      *idx = i;
      if ((st = check_isolator (&m->iso[i], err, errlen)) != CONT_OK)
        return st;
    }
  for (i = 0; i < m->niso; i++)
    for (j = 0; j < i; j++)
      if (strcmp (m->iso[i].name, m->iso[j].name) == 0)
        {
          *what = ISO_MOUNT_WHERE_ISOLATOR;
          *idx = i;
          iso_mount_errf (err, errlen, "isolator name \"%s\" is used "
                          "twice (isolators %zu and %zu)", m->iso[i].name,
                          j + 1, i + 1);
          return ISO_EPARAM;
        }
  return CONT_OK;
}

/* Checks the output points: names unique and not "cg", positions finite;
 * *idx = the index of the wrong one. */
static int
check_points (const iso_mount *m, char *err, size_t errlen, int *what,
              size_t *idx)
{
  size_t i, j;
  *what = ISO_MOUNT_WHERE_POINT;
  for (i = 0; i < m->npts; i++)
    {
      *idx = i;
      if (strcmp (m->pts[i].name, "cg") == 0)
        {
          iso_mount_errf (err, errlen, "point name \"cg\" is reserved for "
                          "the centre of gravity in the outputs");
          return ISO_EPARAM;
        }
      for (j = 0; j < i; j++)
        if (strcmp (m->pts[i].name, m->pts[j].name) == 0)
          {
            iso_mount_errf (err, errlen, "point name \"%s\" is used twice "
                            "(points %zu and %zu)", m->pts[i].name, j + 1,
                            i + 1);
            return ISO_EPARAM;
          }
    }
  for (i = 0; i < m->npts; i++)
    if (!finite3 (m->pts[i].pos))
      {
        *idx = i;
        iso_mount_errf (err, errlen, "point \"%s\": position is not finite",
                        m->pts[i].name);
        return ISO_EPARAM;
      }
  return CONT_OK;
}

int
iso_mount_validate_where (const iso_mount *m, char *err, size_t errlen,
                          int *what, size_t *idx)
{
  int st;
  *what = ISO_MOUNT_WHERE_NONE;
  *idx = 0;
  if (!m)
    {
      iso_mount_errf (err, errlen, "no mount model");
      return CONT_EINVAL;
    }
  if ((st = check_body (m, err, errlen, what)) != CONT_OK)
    return st;
  if (m->niso == 0)
    {
      iso_mount_errf (err, errlen, "isolators: at least one isolator is "
                                   "needed");
      *what = ISO_MOUNT_WHERE_K;
      return ISO_EPARAM;
    }
  if ((st = check_isolators (m, err, errlen, what, idx)) != CONT_OK)
    return st;
  if ((st = check_points (m, err, errlen, what, idx)) != CONT_OK)
    return st;
  *what = ISO_MOUNT_WHERE_K;
  *idx = 0;
  st = iso_mount_check_stiffness (m, NULL, NULL, err, errlen);
  if (st == CONT_OK)
    *what = ISO_MOUNT_WHERE_NONE;
  return st;
}
