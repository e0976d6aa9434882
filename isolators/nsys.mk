# isolators/nsys.mk -- fragment of the top-level Makefile.am (owner: core, issue 8)
# User-defined n-DOF systems (nsys.h): plain-data system, validation, the
# hb_system callbacks (smooth and hysteretic elements, loss matrix, base
# coupling) and the run-time model type "system".
isolators_libiso_la_SOURCES += isolators/nsys.c isolators/nsys_force.c \
	isolators/nsys_model.c isolators/nsys_td.c isolators/nsys_guess.c isolators/nsys_internal.h
pkginclude_HEADERS += isolators/nsys.h

check_PROGRAMS += tests/t_nsys_sdof
TESTS += tests/t_nsys_sdof
tests_t_nsys_sdof_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_nsys_linear
TESTS += tests/t_nsys_linear
tests_t_nsys_linear_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_nsys_jac
TESTS += tests/t_nsys_jac
tests_t_nsys_jac_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_nsys_chain
TESTS += tests/t_nsys_chain
tests_t_nsys_chain_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_nsys_td
TESTS += tests/t_nsys_td
tests_t_nsys_td_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_nsys_loss
TESTS += tests/t_nsys_loss
tests_t_nsys_loss_LDADD = $(TEST_LIBS_ISO)
