# libcont/local.mk -- the engine: harmonic balance, continuation, events.
lib_LTLIBRARIES += libcont/libcont.la
libcont_libcont_la_SOURCES = \
	libcont/cont_internal.h \
	libcont/cont_strerror.c \
	libcont/cont_params.c \
	libcont/cont_fdjac.c \
	libcont/cont_newton.c \
	libcont/cont_stepper.c \
	libcont/cont_fold.c \
	libcont/hb_plan.c \
	libcont/hb_model.c
libcont_libcont_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(LAPACKE_CFLAGS) $(OPENBLAS_CFLAGS)
libcont_libcont_la_LIBADD = $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
libcont_libcont_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(CONT_LT_VERSION) -no-undefined
pkginclude_HEADERS += libcont/cont.h libcont/hb.h libcont/flq.h libcont/td.h

# engine tests (tests of the HB/stepper core; stability/time tests are in stab.mk)
check_PROGRAMS += tests/t_cont
TESTS += tests/t_cont
tests_t_cont_LDADD = $(TEST_LIBS_CONT)
check_PROGRAMS += tests/t_hb
TESTS += tests/t_hb
tests_t_hb_LDADD = $(TEST_LIBS_CONT)

# public headers as C++
check_PROGRAMS += tests/t_headers
TESTS += tests/t_headers
tests_t_headers_SOURCES = tests/t_headers.cc
tests_t_headers_LDADD = $(TEST_LIBS_ISO)
tests_t_headers_CXXFLAGS = $(AM_CXXFLAGS) $(NLOPT_CFLAGS)

# memcheck of the library test programs (valgrind; skipped when absent).
# Tests run with one OpenBLAS thread: small matrices, 2 cores.
TESTS += tests/t_valgrind.sh
EXTRA_DIST += tests/t_valgrind.sh
CLEANFILES += tests/valgrind-*.log
AM_TESTS_ENVIRONMENT = top_builddir='$(top_builddir)'; export top_builddir; OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS;
