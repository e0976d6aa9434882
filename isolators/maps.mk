# isolators/maps.mk -- parameter maps: Taylor validity maps, fold maps and
# parallel sweeps (issue 9).  OpenMP (AC_OPENMP) is used by the map sources;
# the flag is harmless for the other libiso sources.  MPI (optional,
# ./configure --with-mpi) is used only by the CLI drivers.
isolators_libiso_la_SOURCES += \
	isolators/iso_map_taylor.c \
	isolators/iso_map_internal.h
isolators_libiso_la_CFLAGS += $(OPENMP_CFLAGS)
isolators_libiso_la_LDFLAGS += $(OPENMP_CFLAGS)
pkginclude_HEADERS += isolators/iso_map.h

check_PROGRAMS += tests/t_map_taylor
TESTS += tests/t_map_taylor
tests_t_map_taylor_SOURCES = tests/t_map_taylor.c
tests_t_map_taylor_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(OPENMP_CFLAGS)
tests_t_map_taylor_LDADD = $(TEST_LIBS_ISO)
