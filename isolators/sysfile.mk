# isolators/sysfile.mk -- fragment of the top-level Makefile.am (owner: sysfile, issue 8)
# System files (doc/systems.md): the JSON reader of user-defined n-DOF
# systems (nsys_read_file), its key-path locator (json_pos, internal), the
# example files, the reader test and the CLI test on system files.
isolators_libiso_la_SOURCES += isolators/json_pos.h isolators/json_pos.c \
	isolators/nsys_json.c

check_PROGRAMS += tests/t_nsys_json
TESTS += tests/t_nsys_json
tests_t_nsys_json_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_json_CPPFLAGS = $(AM_CPPFLAGS) \
	-DSYSTEM_EXAMPLES='"$(abs_top_srcdir)/examples/systems"' \
	-DMOUNT_EXAMPLES='"$(abs_top_srcdir)/examples/mount"'

SYSTEM_EXAMPLE_FILES = \
	examples/systems/two_mass_cubic.json \
	examples/systems/qzs_sdof.json \
	examples/systems/friction2_sdof.json \
	examples/systems/duffing.json
EXTRA_DIST += $(SYSTEM_EXAMPLE_FILES) doc/systems.md

# isocont on system files: frf (CSV per DOF, JSON output/model_file),
# validate, folds, sweep, optimise, and the error paths (TAP script).
TESTS += tests/t_system_cli.sh
EXTRA_DIST += tests/t_system_cli.sh
