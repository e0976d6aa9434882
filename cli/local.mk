# cli/local.mk -- the isocont command-line tool.
# Other subcommands add themselves with cli_isocont_SOURCES += in their fragment.
bin_PROGRAMS += cli/isocont
cli_isocont_SOURCES = \
	cli/cli.h \
	cli/out.h \
	cli/atomic.h \
	cli/atomic.c \
	cli/main.c \
	cli/common.c \
	cli/model_file.c \
	cli/cmd_frf.c \
	cli/cmd_models.c \
	cli/cmd_validate.c \
	cli/out_csv.c \
	cli/out_json.c \
	cli/plot.c
cli_isocont_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
cli_isocont_LDADD = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(NLOPT_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm

# output safety (issue 7): SIGINT/SIGTERM and atomic output files
TESTS += tests/t_interrupt.sh
EXTRA_DIST += tests/t_interrupt.sh
