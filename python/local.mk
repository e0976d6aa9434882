# python/local.mk -- the Python binding "isocont" (doc/python.md): a CPython
# extension module python/isocont/_isocont over libiso and libopt, plus the
# pure-Python package python/isocont/__init__.py, and its pytest suite in
# make check (python/tests/t_python.sh, skipped with the reason when
# configure did not build the binding).
PY_SRC = python/isocont/__init__.py
PY_TESTS = python/tests/conftest.py python/tests/test_frf.py \
	python/tests/test_errors.py python/tests/test_custom.py \
	python/tests/test_interrupt.py python/tests/test_analyses.py
EXTRA_DIST += $(PY_SRC) $(PY_TESTS) python/tests/t_python.sh \
	python/src/isopy.h python/src/module.c python/src/frf.c \
	python/src/custom.c python/src/analyses.c python/src/optimise.c \
	python/src/taylor.c python/src/mount.c python/src/cont.c
TESTS += python/tests/t_python.sh
AM_TESTS_ENVIRONMENT += ISOCONT_PYTHON='$(PYTHON)'; export ISOCONT_PYTHON; \
	ISOCONT_PYTHON_WHY='$(PYTHON_WHY)'; export ISOCONT_PYTHON_WHY; \
	top_srcdir='$(top_srcdir)'; export top_srcdir;

if BUILD_PYTHON
isocontpydir = $(pyexecdir)/isocont
isocontpy_PYTHON = $(PY_SRC)
isocontpy_LTLIBRARIES = python/isocont/_isocont.la
# The extension reuses the CLI's JSON writer and its model helpers
# (cli/out_json.c, cli/model_file.c, ...) so that its results are the
# CLI's for the same settings.
python_isocont__isocont_la_SOURCES = python/src/isopy.h python/src/module.c \
	python/src/frf.c python/src/custom.c python/src/analyses.c \
	python/src/optimise.c python/src/taylor.c python/src/mount.c \
	python/src/cont.c python/src/orbit.c cli/out_json.c cli/out_csv.c cli/common.c cli/atomic.c \
	cli/model_file.c cli/args.c cli/frf_branches.c
python_isocont__isocont_la_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/cli \
	$(PYTHON_CPPFLAGS)
python_isocont__isocont_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) \
	$(JANSSON_CFLAGS) $(NLOPT_CFLAGS)
python_isocont__isocont_la_LDFLAGS = $(AM_LDFLAGS) -module -avoid-version \
	-shared -export-symbols-regex '^PyInit__isocont$$'
python_isocont__isocont_la_LIBADD = optim/libopt.la isolators/libiso.la \
	libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(NLOPT_LIBS) \
	$(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm

# Importable from the build tree with PYTHONPATH=python: the module beside
# the package (and, in a VPATH build, the package's Python files copied).
all-local: python/isocont/_isocont.so
python/isocont/_isocont.so: python/isocont/_isocont.la $(PY_SRC)
	$(AM_V_GEN)cp -f python/isocont/.libs/_isocont.so $@-t && mv -f $@-t $@ && \
	if test ! -f python/isocont/__init__.py; then \
	  cp -f $(top_srcdir)/python/isocont/__init__.py python/isocont/; fi
CLEANFILES += python/isocont/_isocont.so
endif

clean-local: clean-python-local
clean-python-local:
	-test "$(top_srcdir)" = "$(top_builddir)" || rm -f python/isocont/__init__.py
	-rm -rf python/isocont/__pycache__ python/tests/__pycache__ .pytest_cache
EXTRA_DIST += examples/python/tour.py examples/python/friction2_contour.py \
	doc/python.md
