# isolators/maps.mk -- parameter maps: Taylor validity maps, fold maps and
# parallel sweeps (issue 9).  OpenMP (AC_OPENMP) is used by the map sources;
# the flag is harmless for the other libiso sources.  MPI (optional,
# ./configure --with-mpi) is used only by the CLI drivers.
isolators_libiso_la_SOURCES += \
	isolators/iso_map_taylor.c \
	isolators/iso_map_folds.c \
	isolators/iso_sweep.c \
	isolators/iso_map_internal.h
isolators_libiso_la_CFLAGS += $(OPENMP_CFLAGS)
isolators_libiso_la_LDFLAGS += $(OPENMP_CFLAGS)
pkginclude_HEADERS += isolators/iso_map.h

check_PROGRAMS += tests/t_map_taylor
TESTS += tests/t_map_taylor
tests_t_map_taylor_SOURCES = tests/t_map_taylor.c
tests_t_map_taylor_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(OPENMP_CFLAGS)
tests_t_map_taylor_LDADD = $(TEST_LIBS_ISO)

# the CLI subcommands taylor-map, folds, sweep (MPI only here, optional)
cli_isocont_SOURCES += cli/cmd_maps.h cli/cmd_taylor_map.c cli/cmd_folds.c cli/cmd_sweep.c
cli_isocont_CFLAGS += $(OPENMP_CFLAGS) $(MPI_CFLAGS)
cli_isocont_LDADD += $(MPI_LIBS)
cli_isocont_LDFLAGS = $(AM_LDFLAGS) $(OPENMP_CFLAGS)

noinst_PROGRAMS += bench/bench_maps
bench_bench_maps_SOURCES = bench/bench_maps.c
bench_bench_maps_LDADD = $(TEST_LIBS_ISO)

check_PROGRAMS += tests/t_map_folds
TESTS += tests/t_map_folds
tests_t_map_folds_SOURCES = tests/t_map_folds.c
tests_t_map_folds_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_t_map_folds_LDADD = $(TEST_LIBS_ISO)

check_PROGRAMS += tests/t_map_sweep tests/t_map_mpi
TESTS += tests/t_map_sweep tests/t_map_mpi
tests_t_map_sweep_SOURCES = tests/t_map_sweep.c
tests_t_map_sweep_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_t_map_sweep_LDADD = $(TEST_LIBS_ISO)
# runs cli/isocont under mpirun when configured --with-mpi, else # SKIP
tests_t_map_mpi_SOURCES = tests/t_map_mpi.c
tests_t_map_mpi_LDADD = $(TEST_LIBS_ISO)

# CLI contracts (runs ./cli/isocont from the build directory)
check_PROGRAMS += tests/t_map_cli
TESTS += tests/t_map_cli
tests_t_map_cli_SOURCES = tests/t_map_cli.c
tests_t_map_cli_CFLAGS = $(AM_CFLAGS) $(JANSSON_CFLAGS)
tests_t_map_cli_LDADD = $(JANSSON_LIBS) -lm
