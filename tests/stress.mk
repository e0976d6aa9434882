# tests/stress.mk -- randomized stress of the FRF numerics.  "make check"
# runs a small count per model (the default of tests/t_stress.c or $ISOCONT_STRESS_N); "make check-stress"
# runs STRESS_N cases per model (default 10000), STRESS_JOBS models at a
# time (default 2), one log per model in tests/stress-MODEL.log.
check_PROGRAMS += tests/t_stress
TESTS += tests/t_stress
tests_t_stress_LDADD = $(TEST_LIBS_ISO)
EXTRA_DIST += tests/stress.mk

STRESS_N = 10000
STRESS_JOBS = 2
STRESS_MODELS = friction1 friction2 qzs-taylor qzs-exact rubber duffing linear

check-stress: tests/t_stress$(EXEEXT)
	@start=`date +%s`; \
	for m in $(STRESS_MODELS); do echo $$m; done | \
	  OPENBLAS_NUM_THREADS=1 xargs -P $(STRESS_JOBS) -I{} sh -c \
	    'tests/t_stress --count $(STRESS_N) --model {} > tests/stress-{}.log 2>&1; \
	     echo "stress {}: exit $$? ($(STRESS_N) cases, log tests/stress-{}.log)"'; \
	grep -h '^# [a-z0-9-]*: [0-9]* cases' tests/stress-*.log; \
	echo "check-stress: `expr \`date +%s\` - $$start` s"; \
	! grep -h '^not ok' tests/stress-*.log

.PHONY: check-stress
CLEANFILES += tests/stress-*.log
