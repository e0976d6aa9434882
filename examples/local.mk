# examples/local.mk -- example programs (built by make, not installed);
# examples/README.md says what each one shows.
EXTRA_DIST += examples/README.md
EX_LIBS = isolators/libiso.la libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
noinst_PROGRAMS += examples/ex_duffing_frf
examples_ex_duffing_frf_LDADD = $(EX_LIBS)
# QZS and rubber isolators (thesis figure families)
noinst_PROGRAMS += examples/ex_rubber_identify examples/ex_qzs_frf examples/ex_qzs_validate \
	examples/ex_rubber_frf examples/ex_rubber_compare
examples_ex_rubber_identify_LDADD = $(EX_LIBS)
examples_ex_qzs_frf_LDADD = $(EX_LIBS)
examples_ex_qzs_validate_LDADD = $(EX_LIBS)
examples_ex_rubber_frf_LDADD = $(EX_LIBS)
examples_ex_rubber_compare_LDADD = $(EX_LIBS)
# the friction figure families (thesis Figs. 3-22...3-28, 3-32...3-36)
noinst_PROGRAMS += examples/ex_friction1_frf examples/ex_friction1_validate \
	examples/ex_friction2_frf examples/ex_friction2_peaks
noinst_HEADERS += examples/ex_friction.h
examples_ex_friction1_frf_LDADD = $(EX_LIBS)
examples_ex_friction1_validate_LDADD = $(EX_LIBS)
examples_ex_friction2_frf_LDADD = $(EX_LIBS)
examples_ex_friction2_peaks_LDADD = $(EX_LIBS)
# design optimisation
noinst_PROGRAMS += examples/ex_opt_isolator
examples_ex_opt_isolator_LDADD = $(TEST_LIBS_OPT)
examples_ex_opt_isolator_CFLAGS = $(TEST_CFLAGS_OPT)
# example input files
EXTRA_DIST += \
	examples/mount/thesis_table2.json \
	examples/mount/imu_4mount.json \
	examples/mount/thesis_nonlinear.json \
	examples/mount/psd_mil810_example.txt \
	examples/systems/two_mass_cubic.json \
	examples/systems/qzs_sdof.json \
	examples/systems/friction2_sdof.json \
	examples/systems/duffing.json
