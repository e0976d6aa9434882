# cli/local.mk -- the isocont command-line tool: argument helpers, output
# writers (CSV, JSON, gnuplot) and one cmd_*.c file per subcommand.
bin_PROGRAMS += cli/isocont
cli_isocont_SOURCES = \
	cli/cli.h \
	cli/out.h \
	cli/atomic.h \
	cli/atomic.c \
	cli/main.c \
	cli/common.c \
	cli/args.h \
	cli/args.c \
	cli/model_file.c \
	cli/out_csv.c \
	cli/out_json.c \
	cli/plot.c \
	cli/cmd_maps.h \
	cli/cmd_frf.c \
	cli/cmd_models.c \
	cli/cmd_validate.c \
	cli/cmd_mount.c \
	cli/cmd_identify.c \
	cli/cmd_taylor_map.c \
	cli/cmd_folds.c \
	cli/cmd_sweep.c \
	cli/cmd_optimise.c \
	cli/cmd_plot.c \
	cli/cmd_report.c \
	cli/cmd_cont.c \
	cli/cmd_backbone.c \
	cli/cmd_orbit.c \
	cli/branches.h \
	cli/frf_branches.c \
	cli/cmd_attractors.c
# OpenMP and MPI (optional, ./configure --with-mpi) drive the map and sweep
# subcommands.
cli_isocont_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS) $(NLOPT_CFLAGS) \
	$(OPENMP_CFLAGS) $(MPI_CFLAGS)
cli_isocont_LDADD = optim/libopt.la isolators/libiso.la libcont/libcont.la \
	$(GSL_LIBS) $(JANSSON_LIBS) $(NLOPT_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) \
	$(MPI_LIBS) -lm
cli_isocont_LDFLAGS = $(AM_LDFLAGS) $(OPENMP_CFLAGS)

# "isocont serve" (cli/serve/, doc/serve.md): the local design server on
# libmicrohttpd, its page (page.html + page.css + page.js, embedded by
# embed.sh into one self-contained document); without libmicrohttpd a stub
# says why the command is missing.
SERVE_PAGE = cli/serve/page.html cli/serve/page.css cli/serve/page.js
EXTRA_DIST += $(SERVE_PAGE) cli/serve/embed.sh
if HAVE_MHD
cli_isocont_SOURCES += cli/serve/serve.h cli/serve/serve_main.c \
	cli/serve/serve_http.c cli/serve/serve_api.c cli/serve/serve_job.c \
	cli/serve/serve_files.c cli/serve/serve_models.c
nodist_cli_isocont_SOURCES = cli/serve/serve_assets.c
BUILT_SOURCES += cli/serve/serve_assets.c
CLEANFILES += cli/serve/serve_assets.c
cli_isocont_CFLAGS += $(MHD_CFLAGS) -I$(top_srcdir)/cli
cli_isocont_LDADD += $(MHD_LIBS) -lpthread
EXTRA_DIST += cli/serve/serve_stub.c
cli/serve/serve_assets.c: $(SERVE_PAGE) $(top_srcdir)/cli/serve/embed.sh
	@$(MKDIR_P) cli/serve
	$(AM_V_GEN)$(SHELL) $(top_srcdir)/cli/serve/embed.sh $(top_srcdir)/cli/serve > $@-t && mv $@-t $@
else
cli_isocont_SOURCES += cli/serve/serve_stub.c
cli_isocont_CFLAGS += -I$(top_srcdir)/cli
EXTRA_DIST += cli/serve/serve.h cli/serve/serve_main.c cli/serve/serve_http.c \
	cli/serve/serve_api.c cli/serve/serve_job.c cli/serve/serve_files.c \
	cli/serve/serve_models.c
endif
