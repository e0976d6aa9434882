# bench/local.mk -- benchmarks (built with make, not run by make check).
BENCH_LIBS = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
noinst_PROGRAMS += bench/bench_frf_duffing
bench_bench_frf_duffing_LDADD = $(BENCH_LIBS)
# per-call cost of flq_hill / flq_monodromy on the H = 7 Duffing FRF
noinst_PROGRAMS += bench/bench_hill
bench_bench_hill_LDADD = $(TEST_LIBS_CONT)
# the maps and sweeps
noinst_PROGRAMS += bench/bench_maps
bench_bench_maps_LDADD = $(BENCH_LIBS)
# the nonlinear six-DOF mount FRF at H = 5 with Hill at every point
noinst_PROGRAMS += bench/bench_mount_nl
bench_bench_mount_nl_CPPFLAGS = $(AM_CPPFLAGS) -DMOUNT_EXAMPLES='"$(abs_top_srcdir)/examples/mount"'
bench_bench_mount_nl_LDADD = $(BENCH_LIBS)
# optimisation
noinst_PROGRAMS += bench/bench_opt
bench_bench_opt_LDADD = $(TEST_LIBS_OPT)
bench_bench_opt_CFLAGS = $(TEST_CFLAGS_OPT)
# automatic continuation scaling: the SI two-mass Jenkins chain at the
# defaults against the hand-tuned run (sh bench/bench_si_scale.sh)
EXTRA_DIST += bench/bench_si_scale.sh
# the stability methods: Duffing H 7 and H 31 and the 20- and 50-DOF chains
# H 7, none / Hill / variational / auto
noinst_PROGRAMS += bench/bench_stab
bench_bench_stab_LDADD = $(BENCH_LIBS)
