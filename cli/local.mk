# cli/local.mk -- the isocont command-line tool.
bin_PROGRAMS += cli/isocont
cli_isocont_SOURCES = \
	cli/cli.h \
	cli/main.c
cli_isocont_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
cli_isocont_LDADD = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(NLOPT_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
