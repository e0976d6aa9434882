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
