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
# NLvib example 07 (isocont, and NLvib in Octave when available):
# NLVIB_DIR=... sh bench/bench_nlvib07.sh
EXTRA_DIST += bench/bench_nlvib07.sh
# the stability methods: Duffing H 7 and H 31 and the 20- and 50-DOF chains
# H 7, none / Hill / variational / auto
noinst_PROGRAMS += bench/bench_stab
bench_bench_stab_LDADD = $(BENCH_LIBS)
# the chain fixture of the stability tests (tests/chain_fixture.h)
bench_bench_stab_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
# cost per point of cont and backbone against frf on the same models
noinst_PROGRAMS += bench/bench_cont
bench_bench_cont_LDADD = $(BENCH_LIBS)
# the Python binding's cost over the C library call (sh bench/bench_python.sh)
noinst_PROGRAMS += bench/bench_python_c
bench_bench_python_c_LDADD = $(BENCH_LIBS)
EXTRA_DIST += bench/bench_python.sh bench/bench_python.py
# isocont serve: slider -> redrawn FRF in the browser, Duffing H 7 and QZS
# H 5 (sh bench/bench_serve.sh; node and chromium)
EXTRA_DIST += bench/bench_serve.sh bench/bench_serve.js
# condensed FE beam models of 250..2000 DOFs: time vs n (sh bench/bench_fe.sh)
EXTRA_DIST += bench/bench_fe.sh examples/fe/beam.py
