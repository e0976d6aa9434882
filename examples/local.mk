# examples/local.mk -- example programs (built by make, not installed);
# examples/README.md says what each one shows.
EXTRA_DIST += examples/README.md
EX_LIBS = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
# The examples build as a user's program does: they see a copy of the
# installed headers only (examples/include/isocont holds pkginclude_HEADERS,
# the -I pair mirrors $(includedir) and pkg-config's Cflags), no private
# header and no config.h (gnuplot's path comes on the command line).
EX_INCLUDE_STAMP = examples/include/.stamp
$(EX_INCLUDE_STAMP): $(pkginclude_HEADERS)
	@$(MKDIR_P) examples/include/isocont
	$(AM_V_GEN)for h in $(pkginclude_HEADERS); do \
	  cp $(top_srcdir)/$$h examples/include/isocont/ || exit 1; done; touch $@
BUILT_SOURCES += $(EX_INCLUDE_STAMP)
CLEANFILES += $(EX_INCLUDE_STAMP) examples/include/isocont/*.h
EX_CPPFLAGS = -I$(top_builddir)/examples/include \
	-I$(top_builddir)/examples/include/isocont -DGNUPLOT_PATH='"$(GNUPLOT)"'
noinst_PROGRAMS += examples/ex_duffing_frf
examples_ex_duffing_frf_LDADD = $(EX_LIBS)
examples_ex_duffing_frf_CPPFLAGS = $(EX_CPPFLAGS)
# QZS and rubber isolators (thesis figure families)
noinst_PROGRAMS += examples/ex_rubber_identify examples/ex_qzs_frf examples/ex_qzs_validate \
	examples/ex_rubber_frf examples/ex_rubber_compare
examples_ex_rubber_identify_LDADD = $(EX_LIBS)
examples_ex_rubber_identify_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_rubber_identify_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
examples_ex_qzs_frf_LDADD = $(EX_LIBS)
examples_ex_qzs_frf_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_qzs_validate_LDADD = $(EX_LIBS)
examples_ex_qzs_validate_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_rubber_frf_LDADD = $(EX_LIBS)
examples_ex_rubber_frf_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_rubber_compare_LDADD = $(EX_LIBS)
examples_ex_rubber_compare_CPPFLAGS = $(EX_CPPFLAGS)
# the friction figure families (thesis Figs. 3-22...3-28, 3-32...3-36)
noinst_PROGRAMS += examples/ex_friction1_frf examples/ex_friction1_validate \
	examples/ex_friction2_frf examples/ex_friction2_peaks
noinst_HEADERS += examples/ex_friction.h
examples_ex_friction1_frf_LDADD = $(EX_LIBS)
examples_ex_friction1_frf_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_friction1_validate_LDADD = $(EX_LIBS)
examples_ex_friction1_validate_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_friction2_frf_LDADD = $(EX_LIBS)
examples_ex_friction2_frf_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_friction2_peaks_LDADD = $(EX_LIBS)
examples_ex_friction2_peaks_CPPFLAGS = $(EX_CPPFLAGS)
# design optimisation
noinst_PROGRAMS += examples/ex_opt_isolator
examples_ex_opt_isolator_LDADD = $(TEST_LIBS_OPT)
examples_ex_opt_isolator_CPPFLAGS = $(EX_CPPFLAGS)
examples_ex_opt_isolator_CFLAGS = $(TEST_CFLAGS_OPT)
# example input files
EXTRA_DIST += \
	examples/mount/thesis_table2.json \
	examples/mount/imu_4mount.json \
	examples/mount/thesis_nonlinear.json \
	examples/mount/psd_mil810_example.txt \
	examples/systems/two_mass_cubic.json \
	examples/systems/two_mass_jenkins_si.json \
	examples/systems/qzs_sdof.json \
	examples/systems/friction2_sdof.json \
	examples/systems/duffing.json \
	examples/systems/chain.py
