# bench/local.mk -- benchmarks (built with make, not run by make check).
noinst_PROGRAMS += bench/bench_frf_duffing
bench_bench_frf_duffing_SOURCES = bench/bench_frf_duffing.c
bench_bench_frf_duffing_LDADD = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm

# issue 8: the nonlinear six-DOF mount FRF at H = 5 with Hill at every point
noinst_PROGRAMS += bench/bench_mount_nl
bench_bench_mount_nl_SOURCES = bench/bench_mount_nl.c
bench_bench_mount_nl_CPPFLAGS = $(AM_CPPFLAGS) -DMOUNT_EXAMPLES='"$(abs_top_srcdir)/examples/mount"'
bench_bench_mount_nl_LDADD = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
