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

# Optional Python binding (python/, doc/python.md): a CPython extension over
# libiso and libopt, built when the Python 3 headers and numpy are present
# (--enable-python, default auto; --disable-python skips it).  The
# interpreter is Debian's /usr/bin/python3 when it exists (a python3 first
# on PATH, e.g. a pyenv one, may lack numpy); PYTHON=... chooses another.
AC_ARG_ENABLE([python],
  [AS_HELP_STRING([--enable-python], [build the Python binding (needs Python 3 headers and numpy: apt-get install python3-dev python3-numpy; default auto)])],
  [enable_python=$enableval], [enable_python=auto])
AC_ARG_VAR([PYTHON], [Python 3 interpreter of the binding (default /usr/bin/python3 when present)])
build_python=no
python_why="disabled by --disable-python"
PYTHON_CPPFLAGS=""
AS_IF([test "x$enable_python" != xno], [
  AS_IF([test -z "$PYTHON" && test -x /usr/bin/python3], [PYTHON=/usr/bin/python3])
  AM_PATH_PYTHON([3.7], [], [PYTHON=""])
  python_why=""
  AS_IF([test -z "$PYTHON" || test "x$PYTHON" = x:],
    [python_why="no Python 3 interpreter found (apt-get install python3-dev python3-numpy)"])
  AS_IF([test -z "$python_why"], [
    py_inc=`$PYTHON -c "import sysconfig; print(sysconfig.get_paths()[['include']])" 2>/dev/null`
    AS_IF([test -n "$py_inc" && test -f "$py_inc/Python.h"], [],
      [python_why="the Python 3 headers (Python.h) are missing (apt-get install python3-dev)"])])
  AS_IF([test -z "$python_why"], [
    np_inc=`$PYTHON -c "import numpy; print(numpy.get_include())" 2>/dev/null`
    AS_IF([test -n "$np_inc" && test -f "$np_inc/numpy/arrayobject.h"], [],
      [python_why="numpy for $PYTHON is missing (apt-get install python3-numpy)"])])
  AC_MSG_CHECKING([whether to build the Python binding])
  AS_IF([test -z "$python_why"], [
    build_python=yes
    PYTHON_CPPFLAGS="-isystem $py_inc -isystem $np_inc"
    # Debian's python3 reads PREFIX/lib/python3.X/dist-packages, not the
    # site-packages AM_PATH_PYTHON names: install where it looks.
    py_pfx=$exec_prefix
    test "x$py_pfx" = xNONE && py_pfx=$prefix
    test "x$py_pfx" = xNONE && py_pfx=$ac_default_prefix
    AS_IF([$PYTHON -c "import sys; sys.exit(0 if '$py_pfx/lib/python$PYTHON_VERSION/dist-packages' in sys.path else 1)" 2>/dev/null],
      [pyexecdir='${exec_prefix}/lib/python'$PYTHON_VERSION'/dist-packages'
       pythondir='${prefix}/lib/python'$PYTHON_VERSION'/dist-packages'])
    AC_MSG_RESULT([yes ($PYTHON)])
  ], [
    AC_MSG_RESULT([no: $python_why])
    AS_IF([test "x$enable_python" = xyes], [AC_MSG_ERROR([--enable-python: $python_why])])
  ])
])
AC_SUBST([PYTHON_CPPFLAGS])
AC_SUBST([PYTHON_WHY], [$python_why])
AM_CONDITIONAL([BUILD_PYTHON], [test "x$build_python" = xyes])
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
