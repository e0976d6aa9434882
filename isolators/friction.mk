# isolators/friction.mk -- fragment of the top-level Makefile.am (owner: fric, issue 3)
# Dry-friction isolators 1 and 2 (SPEC §5.4, §5.5): hysteretic AFT with exact
# Jacobian, describing functions, hybrid stick/slip time integration.
isolators_libiso_la_SOURCES += isolators/friction.h isolators/friction_aft.c \
	isolators/friction1.c isolators/friction2.c

check_PROGRAMS += tests/t_friction_aft tests/t_friction2 tests/t_friction1
TESTS += tests/t_friction_aft tests/t_friction2 tests/t_friction1
tests_t_friction_aft_LDADD = $(TEST_LIBS_ISO)
tests_t_friction2_LDADD = $(TEST_LIBS_ISO)
tests_t_friction1_LDADD = $(TEST_LIBS_ISO)

# Examples for the friction figure families (thesis Figs. 3-22...3-28,
# 3-32...3-36), see examples/README.md.
noinst_PROGRAMS += examples/ex_friction1_frf examples/ex_friction1_validate \
	examples/ex_friction2_frf examples/ex_friction2_peaks
noinst_HEADERS += examples/ex_friction.h
examples_ex_friction1_frf_LDADD = $(TEST_LIBS_ISO)
examples_ex_friction1_validate_LDADD = $(TEST_LIBS_ISO)
examples_ex_friction2_frf_LDADD = $(TEST_LIBS_ISO)
examples_ex_friction2_peaks_LDADD = $(TEST_LIBS_ISO)
