# isolators/smooth.mk -- fragment of the top-level Makefile.am (owner: smooth, issue 3)
# Smooth isolator models: QZS/HSLDS (exact, Taylor, load deviation, geometric
# damping) and the rubber isolator with its identification from measurements.
isolators_libiso_la_SOURCES += isolators/qzs.c isolators/rubber.c isolators/rubber_identify.c
pkginclude_HEADERS += isolators/rubber_identify.h

check_PROGRAMS += tests/t_qzs
TESTS += tests/t_qzs
tests_t_qzs_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_qzs_frf
TESTS += tests/t_qzs_frf
tests_t_qzs_frf_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_qzs_bias
TESTS += tests/t_qzs_bias
tests_t_qzs_bias_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_rubber
TESTS += tests/t_rubber
tests_t_rubber_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_identify
TESTS += tests/t_identify
tests_t_identify_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_identify_cli
TESTS += tests/t_identify_cli
tests_t_identify_cli_LDADD = $(TEST_LIBS_ISO)
cli_isocont_SOURCES += cli/cmd_identify.c

# Examples (thesis figure families, see examples/README.md)
noinst_PROGRAMS += examples/ex_rubber_identify examples/ex_qzs_frf examples/ex_qzs_validate \
	examples/ex_rubber_frf examples/ex_rubber_compare
examples_ex_rubber_identify_LDADD = $(TEST_LIBS_ISO)
examples_ex_qzs_frf_LDADD = $(TEST_LIBS_ISO)
examples_ex_qzs_validate_LDADD = $(TEST_LIBS_ISO)
examples_ex_rubber_frf_LDADD = $(TEST_LIBS_ISO)
examples_ex_rubber_compare_LDADD = $(TEST_LIBS_ISO)
