# libcont/local.mk -- the engine: harmonic balance, continuation, events,
# Floquet stability and time integration.
lib_LTLIBRARIES += libcont/libcont.la
libcont_libcont_la_SOURCES = \
	libcont/cont_internal.h \
	libcont/cont_strerror.c \
	libcont/cont_params.c \
	libcont/cont_fdjac.c \
	libcont/cont_newton.c \
	libcont/cont_stepper.c \
	libcont/cont_predict.c \
	libcont/cont_correct.c \
	libcont/cont_stepsize.c \
	libcont/cont_corner.c \
	libcont/cont_testfn.c \
	libcont/cont_events.c \
	libcont/cont_fold.c \
	libcont/hb_plan.c \
	libcont/hb_model.c \
	libcont/flq_internal.h \
	libcont/flq_workspace.c \
	libcont/flq_hill.c \
	libcont/flq_monodromy.c \
	libcont/flq_variational.c \
	libcont/flq_classify.c \
	libcont/flq_checks.c \
	libcont/flq_cont.c \
	libcont/td.c
libcont_libcont_la_CPPFLAGS = -I$(top_srcdir)/libcont
libcont_libcont_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(LAPACKE_CFLAGS) $(OPENBLAS_CFLAGS)
libcont_libcont_la_LIBADD = $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
libcont_libcont_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(CONT_LT_VERSION) -no-undefined
# Exported: exactly the functions the installed headers of libcont/ declare
# (libtool -export-symbols with the list scripts/public-symbols.sh makes
# from them; Makefile.am has the rule); every other function is internal.
libcont_libcont_la_LDFLAGS += -export-symbols libcont/libcont.sym
EXTRA_libcont_libcont_la_DEPENDENCIES = libcont/libcont.sym
pkginclude_HEADERS += libcont/cont.h libcont/hb.h libcont/flq.h libcont/td.h
