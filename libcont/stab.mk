# libcont/stab.mk -- Floquet stability (Hill, monodromy) and time integration,
# part of libcont/libcont.la.
libcont_libcont_la_SOURCES += \
	libcont/flq_internal.h \
	libcont/flq_workspace.c \
	libcont/flq_hill.c \
	libcont/flq_monodromy.c \
	libcont/flq_classify.c \
	libcont/flq_cont.c \
	libcont/td.c

# Tests: Hill on the linear oscillator (acceptance 1), Hill (a)/(b) against
# monodromy on the H = 7 Duffing branch (4), damped Mathieu (PD), error
# paths (6); time integration against HBM and up/down sweeps (5).
check_PROGRAMS += tests/t_flq_linear tests/t_flq_duffing tests/t_flq_mathieu \
	tests/t_flq_errors tests/t_td_duffing tests/t_td_errors
TESTS += tests/t_flq_linear tests/t_flq_duffing tests/t_flq_mathieu \
	tests/t_flq_errors tests/t_td_duffing tests/t_td_errors
tests_t_flq_linear_LDADD = $(TEST_LIBS_CONT)
tests_t_flq_duffing_LDADD = $(TEST_LIBS_CONT)
tests_t_flq_mathieu_LDADD = $(TEST_LIBS_CONT)
tests_t_flq_errors_LDADD = $(TEST_LIBS_CONT)
tests_t_td_duffing_LDADD = $(TEST_LIBS_CONT)
tests_t_td_errors_LDADD = $(TEST_LIBS_CONT)

# Per-call cost of flq_hill / flq_monodromy on the H = 7 Duffing FRF.
noinst_PROGRAMS += bench/bench_hill
bench_bench_hill_LDADD = $(TEST_LIBS_CONT)
