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
