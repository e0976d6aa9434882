# tests/local.mk -- the test suite (TAP per assertion, see LOG_DRIVER).
# Each test program links what it needs; add yours here or in your fragment.
TEST_LIBS_CONT = libcont/libcont.la $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
TEST_LIBS_ISO = isolators/libiso.la $(TEST_LIBS_CONT) $(JANSSON_LIBS)
EXTRA_DIST += tests/tap.h

# libiso instances, linear/Duffing FRFs, the command line (owner: cli).
check_PROGRAMS += tests/t_iso_model tests/t_frf_linear tests/t_frf_duffing
TESTS += tests/t_iso_model tests/t_frf_linear tests/t_frf_duffing tests/t_cli.sh
tests_t_iso_model_LDADD = $(TEST_LIBS_ISO)
tests_t_frf_linear_LDADD = $(TEST_LIBS_ISO)
tests_t_frf_duffing_LDADD = $(TEST_LIBS_ISO)
EXTRA_DIST += tests/t_cli.sh
