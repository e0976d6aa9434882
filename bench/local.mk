# bench/local.mk -- benchmarks (built with make, not run by make check).
noinst_PROGRAMS += bench/bench_frf_duffing
bench_bench_frf_duffing_SOURCES = bench/bench_frf_duffing.c
bench_bench_frf_duffing_LDADD = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
