# tests/local.mk -- the test suite (TAP per assertion, see LOG_DRIVER).
# Each test program links what it needs; add yours here or in your fragment.
TEST_LIBS_CONT = libcont/libcont.la $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
TEST_LIBS_ISO = isolators/libiso.la $(TEST_LIBS_CONT) $(JANSSON_LIBS)
EXTRA_DIST += tests/tap.h
