# examples/local.mk -- fragment of the top-level Makefile.am.
# Example programs (built by make, not installed); model engineers register
# theirs in their own fragments and add a section to examples/README.md.
EXTRA_DIST += examples/README.md
noinst_PROGRAMS += examples/ex_duffing_frf
examples_ex_duffing_frf_SOURCES = examples/ex_duffing_frf.c
examples_ex_duffing_frf_LDADD = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
