# doc/doc.mk -- fragment of the top-level Makefile.am.
# What users see: isocont plot / report, the documentation (CLI reference
# and man pages generated from --help, Doxygen API reference) and the
# thesis figure gallery (make figures).

# ---- CLI reference and man pages, generated from --help ---------------
# Every subcommand (and every mount analysis) is run with --help at build
# time, so the reference cannot drift from the binary.
DOC_COMMANDS = frf demo models validate mount identify optimise taylor-map \
	folds sweep plot report cont backbone orbit serve attractors
DOC_MOUNT_ANALYSES = modal static harmonic random shock
DOC_GEN = $(SHELL) $(top_srcdir)/doc/gen-help.sh

dist_man_MANS = doc/isocont.1
nodist_man_MANS = doc/isocont-frf.1 doc/isocont-demo.1 doc/isocont-models.1 \
	doc/isocont-validate.1 doc/isocont-mount.1 doc/isocont-identify.1 \
	doc/isocont-optimise.1 doc/isocont-taylor-map.1 doc/isocont-folds.1 \
	doc/isocont-sweep.1 doc/isocont-plot.1 doc/isocont-report.1 \
	doc/isocont-cont.1 doc/isocont-backbone.1 doc/isocont-orbit.1 \
	doc/isocont-serve.1 \
	doc/isocont-attractors.1
noinst_DATA = doc/cli.md

doc/cli.md: cli/isocont$(EXEEXT) $(top_srcdir)/doc/gen-help.sh
	@$(MKDIR_P) doc
	$(AM_V_GEN)$(DOC_GEN) md cli/isocont$(EXEEXT) "$(PACKAGE_VERSION)" \
	  "$(DOC_COMMANDS)" "$(DOC_MOUNT_ANALYSES)" > $@.tmp && mv $@.tmp $@

$(nodist_man_MANS): cli/isocont$(EXEEXT) $(top_srcdir)/doc/gen-help.sh
	@$(MKDIR_P) doc
	$(AM_V_GEN)cmd=`echo $@ | sed 's|^doc/isocont-||; s|\.1$$||'`; \
	  $(DOC_GEN) man cli/isocont$(EXEEXT) "$(PACKAGE_VERSION)" "$$cmd" \
	  "$(DOC_MOUNT_ANALYSES)" > $@.tmp && mv $@.tmp $@

CLEANFILES += doc/cli.md $(nodist_man_MANS) doc/Doxyfile doc/doxygen.log
EXTRA_DIST += doc/gen-help.sh doc/README.md doc/.gitignore doc/models.md doc/methods.md \
	doc/errata.md doc/validation.md doc/systems.md doc/mount-nonlinear.md doc/Doxyfile.in doc/doxygen-filter.sh doc/api-main.md
EXTRA_DIST += doc/serve.md

# ---- API reference: make doc ------------------------------------------
# Doxygen over the installed headers; warnings are errors.  Without
# doxygen the target says so and succeeds.
.PHONY: doc figures
doc: doc/Doxyfile
	@if command -v doxygen > /dev/null 2>&1; then \
	  echo "  DOXYGEN  doc/api/html"; \
	  doxygen doc/Doxyfile > doc/doxygen.log 2>&1 || { cat doc/doxygen.log; exit 1; }; \
	  if grep -i 'warning\|error' doc/doxygen.log > /dev/null; then \
	    grep -i 'warning\|error' doc/doxygen.log; \
	    echo "make doc: doxygen reported warnings (above)"; exit 1; fi; \
	  echo "make doc: API reference in doc/api/html/index.html"; \
	else \
	  echo "make doc: doxygen not found, API reference skipped (apt-get install doxygen)"; \
	fi

doc/Doxyfile: $(top_srcdir)/doc/Doxyfile.in Makefile
	@$(MKDIR_P) doc
	$(AM_V_GEN)sed -e 's|%TOP_SRCDIR%|$(abs_top_srcdir)|g' \
	  -e 's|%TOP_BUILDDIR%|$(abs_top_builddir)|g' \
	  -e 's|%PACKAGE_VERSION%|$(PACKAGE_VERSION)|g' \
	  $(top_srcdir)/doc/Doxyfile.in > $@

clean-local: clean-doc-local
clean-doc-local:
	-rm -rf doc/api doc/figures

# ---- thesis figure gallery: make figures --------------------------------
# Regenerates the reproducible thesis figures into doc/figures/ (of the
# build tree) with doc/figures/index.html; FIGURES_FAST=1 uses fewer
# curves and points (CI).
figures: cli/isocont$(EXEEXT) $(noinst_PROGRAMS)
	$(SHELL) $(top_srcdir)/doc/figures.sh "$(abs_top_srcdir)" "$(abs_top_builddir)" doc/figures
EXTRA_DIST += doc/figures.sh doc/figures.tsv
