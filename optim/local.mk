# optim/local.mk -- libopt: NLopt optimisation of isolator designs (issue 4, SPEC §7).
lib_LTLIBRARIES += optim/libopt.la
optim_libopt_la_SOURCES = \
	optim/opt_internal.h \
	optim/opt_spec.c \
	optim/opt_problem.c
optim_libopt_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(NLOPT_CFLAGS)
optim_libopt_la_LIBADD = isolators/libiso.la libcont/libcont.la $(NLOPT_LIBS) $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
optim_libopt_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(OPT_LT_VERSION) -no-undefined
pkginclude_HEADERS += optim/opt.h

# the CLI lines are in optim/cli.mk (included after cli/local.mk)

TEST_LIBS_OPT = optim/libopt.la isolators/libiso.la libcont/libcont.la $(NLOPT_LIBS) $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm

# acceptance checks of issue 4 (one program each, TAP)
check_PROGRAMS += tests/t_opt_spec tests/t_opt_fs tests/t_opt_phase \
	tests/t_opt_three tests/t_opt_robust tests/t_opt_fail
TESTS += tests/t_opt_spec tests/t_opt_fs tests/t_opt_phase \
	tests/t_opt_three tests/t_opt_robust tests/t_opt_fail
tests_t_opt_spec_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_fs_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_phase_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_three_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_robust_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_fail_LDADD = $(TEST_LIBS_OPT)
TEST_CFLAGS_OPT = $(AM_CFLAGS) $(NLOPT_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
tests_t_opt_spec_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_fs_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_phase_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_three_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_robust_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_fail_CFLAGS = $(TEST_CFLAGS_OPT)

# benchmark (built, not run by make check) and example
noinst_PROGRAMS += bench/bench_opt examples/ex_opt_isolator
bench_bench_opt_SOURCES = bench/bench_opt.c
bench_bench_opt_LDADD = $(TEST_LIBS_OPT)
bench_bench_opt_CFLAGS = $(TEST_CFLAGS_OPT)
examples_ex_opt_isolator_SOURCES = examples/ex_opt_isolator.c
examples_ex_opt_isolator_LDADD = $(TEST_LIBS_OPT)
examples_ex_opt_isolator_CFLAGS = $(TEST_CFLAGS_OPT)
