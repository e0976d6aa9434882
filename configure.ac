# configure.ac -- isocont: harmonic balance + continuation for nonlinear vibration isolators.
AC_PREREQ([2.69])
AC_INIT([isocont], [0.1.0], [], [isocont])
AC_CONFIG_SRCDIR([libcont/cont.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])
AM_PROG_AR
LT_INIT([disable-static])

AC_PROG_CC
AC_PROG_CXX
AC_PROG_AWK
AC_REQUIRE_AUX_FILE([tap-driver.sh])

# Libtool version C:R:A per library (bump by the libtool rules on release).
#   0.1.0  0:0:0
AC_SUBST([CONT_LT_VERSION], [0:0:0])
AC_SUBST([ISO_LT_VERSION], [0:0:0])
AC_SUBST([OPT_LT_VERSION], [0:0:0])

PKG_PROG_PKG_CONFIG
PKG_CHECK_MODULES([GSL], [gsl >= 2.6])
# GSL's pkg-config pulls in its reference CBLAS; OpenBLAS provides the same
# symbols, optimised, so link that one only.
GSL_LIBS=`echo "$GSL_LIBS" | sed 's/-lgslcblas//g'`
PKG_CHECK_MODULES([LAPACKE], [lapacke])
PKG_CHECK_MODULES([OPENBLAS], [openblas])
PKG_CHECK_MODULES([NLOPT], [nlopt >= 2.6])
PKG_CHECK_MODULES([JANSSON], [jansson >= 2.10])

AC_SEARCH_LIBS([sqrt], [m])

# Warnings (always on; the code is kept warning-free).
WARN_CFLAGS="-Wall -Wextra -pedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes"
AC_SUBST([WARN_CFLAGS])

AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
  [enable_sanitizers=$enableval], [enable_sanitizers=no])
SAN_CFLAGS=""
SAN_LDFLAGS=""
AS_IF([test "x$enable_sanitizers" = xyes], [
  SAN_CFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  SAN_LDFLAGS="-fsanitize=address,undefined"
])
AC_SUBST([SAN_CFLAGS])
AC_SUBST([SAN_LDFLAGS])
AM_CONDITIONAL([SANITIZERS], [test "x$enable_sanitizers" = xyes])

AC_PATH_PROG([GNUPLOT], [gnuplot], [])
AC_DEFINE_UNQUOTED([GNUPLOT_PATH], ["$GNUPLOT"], [gnuplot executable, empty if absent])
AC_PATH_PROG([VALGRIND], [valgrind], [])
AM_CONDITIONAL([HAVE_VALGRIND], [test -n "$VALGRIND"])

# OpenMP for the parameter maps (isolators/analysis); on by default when the
# compiler supports it (--disable-openmp turns it off).
AC_OPENMP
AC_SUBST([OPENMP_CFLAGS])

# Optional MPI for distributed sweeps (cli/cmd_taylor_map.c, cmd_sweep.c).
AC_ARG_WITH([mpi],
  [AS_HELP_STRING([--with-mpi], [distribute map/sweep cells over MPI ranks (Debian OpenMPI, default no)])],
  [with_mpi=$withval], [with_mpi=no])
MPI_CFLAGS=""
MPI_LIBS=""
AS_IF([test "x$with_mpi" != xno], [
  PKG_CHECK_MODULES([MPI], [ompi-c], [],
    [AC_MSG_ERROR([--with-mpi: OpenMPI not found (apt-get install libopenmpi-dev openmpi-bin)])])
  AC_DEFINE([HAVE_MPI], [1], [Define to 1 to build the MPI drivers of the maps])
  AC_PATH_PROG([MPIRUN], [mpirun], [])
  AC_DEFINE_UNQUOTED([MPIRUN_PATH], ["$MPIRUN"], [mpirun of the MPI build (tests)])
])
AC_SUBST([MPI_CFLAGS])
AC_SUBST([MPI_LIBS])
AC_SUBST([MPIRUN])
AM_CONDITIONAL([HAVE_MPI], [test "x$with_mpi" != xno])

# Optional libmicrohttpd for "isocont serve" (the local design server,
# doc/serve.md); without it the command says it was not built and why.
PKG_CHECK_MODULES([MHD], [libmicrohttpd >= 0.9.71],
  [have_mhd=yes
   AC_DEFINE([HAVE_MHD], [1], [Define to 1 to build isocont serve (libmicrohttpd)])],
  [have_mhd=no
   AC_MSG_WARN([libmicrohttpd not found: isocont serve is not built (apt-get install libmicrohttpd-dev)])])
AM_CONDITIONAL([HAVE_MHD], [test "x$have_mhd" = xyes])
AC_PATH_PROG([NODE], [node], [])
AC_SUBST([NODE])

AC_CONFIG_FILES([Makefile libcont.pc libiso.pc libopt.pc])
AC_OUTPUT
