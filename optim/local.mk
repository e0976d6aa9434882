# optim/local.mk -- libopt: NLopt optimisation of isolator designs
# (doc/methods.md, "Maps, sweeps, optimisation").  It uses libiso's public
# headers only (and the model files' readers for system files).
lib_LTLIBRARIES += optim/libopt.la
optim_libopt_la_SOURCES = \
	optim/opt_internal.h \
	optim/opt_spec.c \
	optim/opt_problem.c \
	optim/opt_setup.c \
	optim/opt_archive.c \
	optim/opt_peak.c \
	optim/opt_eval.c \
	optim/opt_history.c \
	optim/opt_solve.c \
	optim/opt_strerror.c
optim_libopt_la_CPPFLAGS = $(ISO_INC_ALL) -I$(top_srcdir)/optim
optim_libopt_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(NLOPT_CFLAGS)
optim_libopt_la_LIBADD = isolators/libiso.la libcont/libcont.la $(NLOPT_LIBS) $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
optim_libopt_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(OPT_LT_VERSION) -no-undefined
# Exported: exactly the functions optim/opt.h declares (libtool
# -export-symbols with the list scripts/public-symbols.sh makes from it).
optim_libopt_la_LDFLAGS += -export-symbols optim/libopt.sym
EXTRA_optim_libopt_la_DEPENDENCIES = optim/libopt.sym
pkginclude_HEADERS += optim/opt.h
