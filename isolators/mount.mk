# isolators/mount.mk -- fragment of the top-level Makefile.am (owner: mount, issue 5)
# Six-DOF linear mount analysis (SPEC 5.7): library sources, CLI, tests, examples.
isolators_libiso_la_SOURCES += \
	isolators/mount6_internal.h \
	isolators/mount6_model.c \
	isolators/mount6_json.c \
	isolators/mount6_modal.c \
	isolators/mount6_static.c \
	isolators/mount6_harmonic.c \
	isolators/mount6_random.c \
	isolators/mount6_shock.c \
	isolators/mount6_nl.c
pkginclude_HEADERS += isolators/mount6.h
cli_isocont_SOURCES += cli/cmd_mount.c

MOUNT_TESTS = \
	tests/t_mount_modal \
	tests/t_mount_stiffness \
	tests/t_mount_sdof \
	tests/t_mount_shock \
	tests/t_mount_errors \
	tests/t_mount_cli
check_PROGRAMS += $(MOUNT_TESTS)
TESTS += $(MOUNT_TESTS)
tests_t_mount_modal_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_stiffness_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_sdof_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_shock_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_errors_LDADD = $(TEST_LIBS_ISO)
# the tests read the example files from the source tree
MOUNT_TEST_CPPFLAGS = $(AM_CPPFLAGS) -DMOUNT_EXAMPLES='"$(abs_top_srcdir)/examples/mount"'
tests_t_mount_modal_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_stiffness_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_sdof_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_shock_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_errors_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
# issue 8: the nonlinear six-DOF mount (mount6_nl.c, an nsys from a mount)
MOUNT_NL_TESTS = \
	tests/t_mount_nl_file \
	tests/t_mount_nl_linear \
	tests/t_mount_nl_qzs \
	tests/t_mount_nl_friction
check_PROGRAMS += $(MOUNT_NL_TESTS)
TESTS += $(MOUNT_NL_TESTS)
tests_t_mount_nl_file_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_friction_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_file_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_nl_linear_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_qzs_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_linear_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_nl_qzs_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
# the CLI test links cli/cmd_mount.c itself (no dependency on cli/main.c)
tests_t_mount_cli_SOURCES = tests/t_mount_cli.c cli/cmd_mount.c cli/atomic.c
tests_t_mount_cli_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS) -I$(top_srcdir)/cli
tests_t_mount_cli_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
tests_t_mount_cli_LDADD = $(TEST_LIBS_ISO)
CLEANFILES += t_mount_cli.*

EXTRA_DIST += \
	examples/mount/thesis_table2.json \
	examples/mount/imu_4mount.json \
	examples/mount/thesis_nonlinear.json \
	doc/mount-nonlinear.md \
	examples/mount/psd_mil810_example.txt
