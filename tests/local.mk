# tests/local.mk -- the test suite (TAP per assertion, see LOG_DRIVER).
# One block per library room; every program links what it needs.
TEST_LIBS_CONT = libcont/libcont.la $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
TEST_LIBS_ISO = isolators/libiso.la $(TEST_LIBS_CONT) $(JANSSON_LIBS)
TEST_LIBS_OPT = optim/libopt.la isolators/libiso.la libcont/libcont.la $(NLOPT_LIBS) $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
TEST_CFLAGS_OPT = $(AM_CFLAGS) $(NLOPT_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
# the tests read the example files from the source tree
MOUNT_TEST_CPPFLAGS = $(AM_CPPFLAGS) -DMOUNT_EXAMPLES='"$(abs_top_srcdir)/examples/mount"'
EXTRA_DIST += tests/tap.h tests/tap.sh tests/fixtures.h tests/chain_fixture.h
AM_TESTS_ENVIRONMENT = top_builddir='$(top_builddir)'; export top_builddir; OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS;
AM_TESTS_ENVIRONMENT += PUBLIC_HEADERS='$(pkginclude_HEADERS)'; export PUBLIC_HEADERS;

# ---- the dependency direction of the library folders (includes and links)
TESTS += tests/t_layout.sh
EXTRA_DIST += tests/t_layout.sh

# ---- libcont: harmonic balance, continuation, stability, time integration
check_PROGRAMS += tests/t_cont tests/t_hb
TESTS += tests/t_cont tests/t_hb
tests_t_cont_LDADD = $(TEST_LIBS_CONT)
tests_t_hb_LDADD = $(TEST_LIBS_CONT)
# Hill on the linear oscillator, Hill (a)/(b) against monodromy on the
# H = 7 Duffing branch, damped Mathieu (PD), error paths; time integration
# against HBM and up/down sweeps.
check_PROGRAMS += tests/t_flq_linear tests/t_flq_duffing tests/t_flq_mathieu \
	tests/t_flq_errors tests/t_td_duffing tests/t_td_errors
TESTS += tests/t_flq_linear tests/t_flq_duffing tests/t_flq_mathieu \
	tests/t_flq_errors tests/t_td_duffing tests/t_td_errors
tests_t_flq_linear_LDADD = $(TEST_LIBS_CONT)
tests_t_flq_duffing_LDADD = $(TEST_LIBS_CONT)
tests_t_flq_mathieu_LDADD = $(TEST_LIBS_CONT)
tests_t_flq_errors_LDADD = $(TEST_LIBS_CONT)
tests_t_td_duffing_LDADD = $(TEST_LIBS_CONT)
tests_t_td_errors_LDADD = $(TEST_LIBS_CONT)

# public headers as C++
check_PROGRAMS += tests/t_headers
TESTS += tests/t_headers
tests_t_headers_SOURCES = tests/t_headers.cc
tests_t_headers_LDADD = $(TEST_LIBS_ISO)
tests_t_headers_CXXFLAGS = $(AM_CXXFLAGS) $(NLOPT_CFLAGS)

# No library path reaches GSL's error handler: inputs GSL signals on, run
# under a recording handler and under GSL's aborting default.
check_PROGRAMS += tests/t_noabort
TESTS += tests/t_noabort
tests_t_noabort_LDADD = $(TEST_LIBS_ELEMENTS)
tests_t_noabort_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_t_noabort_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS) \
	-DSYSTEM_EXAMPLES='"$(abs_top_srcdir)/examples/systems"'

# Only the public API is exported: the dynamic symbols of each library
# against the declarations of its installed headers.
TESTS += tests/t_symbols.sh
EXTRA_DIST += tests/t_symbols.sh

# memcheck of the library test programs (valgrind; skipped when absent).
# Tests run with one OpenBLAS thread: small matrices, 2 cores.
TESTS += tests/t_valgrind.sh
EXTRA_DIST += tests/t_valgrind.sh
CLEANFILES += tests/valgrind-*.log

# ---- isolators/core and models: instances, the FRFs of every model
check_PROGRAMS += tests/t_iso_model tests/t_frf_linear tests/t_frf_duffing
TESTS += tests/t_iso_model tests/t_frf_linear tests/t_frf_duffing
# t_iso_model also checks the core's private table-driven resolve
tests_t_iso_model_LDADD = isolators/core/libiso_core.la $(TEST_LIBS_ISO)
tests_t_frf_linear_LDADD = $(TEST_LIBS_ISO)
tests_t_frf_duffing_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_qzs tests/t_qzs_frf tests/t_qzs_bias tests/t_rubber
TESTS += tests/t_qzs tests/t_qzs_frf tests/t_qzs_bias tests/t_rubber
tests_t_qzs_LDADD = $(TEST_LIBS_ISO)
tests_t_qzs_frf_LDADD = $(TEST_LIBS_ISO)
tests_t_qzs_bias_LDADD = $(TEST_LIBS_ISO)
tests_t_rubber_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_friction_aft tests/t_friction2 tests/t_friction1
TESTS += tests/t_friction_aft tests/t_friction2 tests/t_friction1
# these test the friction elements' internals (fric_*, hslds_df), which libiso
# does not export: they link the folder's convenience library first
TEST_LIBS_ELEMENTS = isolators/elements/libiso_elements.la $(TEST_LIBS_ISO)
tests_t_friction_aft_LDADD = $(TEST_LIBS_ELEMENTS)
tests_t_friction2_LDADD = $(TEST_LIBS_ELEMENTS)
tests_t_friction1_LDADD = $(TEST_LIBS_ELEMENTS)

# ---- isolators/analysis: maps, sweeps, rubber identification
check_PROGRAMS += tests/t_map_taylor tests/t_map_folds tests/t_map_sweep tests/t_map_mpi
TESTS += tests/t_map_taylor tests/t_map_folds tests/t_map_sweep tests/t_map_mpi
tests_t_map_taylor_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(OPENMP_CFLAGS)
tests_t_map_taylor_LDADD = $(TEST_LIBS_ISO)
tests_t_map_folds_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_t_map_folds_LDADD = $(TEST_LIBS_ISO)
tests_t_map_sweep_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
tests_t_map_sweep_LDADD = $(TEST_LIBS_ISO)
# runs cli/isocont under mpirun when configured --with-mpi, else # SKIP
tests_t_map_mpi_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_identify
TESTS += tests/t_identify
tests_t_identify_LDADD = $(TEST_LIBS_ISO)
# the harmonic set a model needs (load deviation, even powers) with the
# static start, and the fold map's search for folds
check_PROGRAMS += tests/t_harmonic_set tests/t_folds_search
TESTS += tests/t_harmonic_set tests/t_folds_search
tests_t_harmonic_set_LDADD = $(TEST_LIBS_ISO)
tests_t_folds_search_LDADD = $(TEST_LIBS_ISO)
tests_t_folds_search_CPPFLAGS = $(AM_CPPFLAGS) \
	-DSYSTEM_EXAMPLES='"$(abs_top_srcdir)/examples/systems"'
TESTS += tests/t_hset_cli.sh
EXTRA_DIST += tests/t_hset_cli.sh
# branch switching: period-2 branches from a period doubling (against
# time integration), attractor scans
check_PROGRAMS += tests/t_switch_pd
TESTS += tests/t_switch_pd
tests_t_switch_pd_LDADD = $(TEST_LIBS_ISO)
check_PROGRAMS += tests/t_switch_bp
TESTS += tests/t_switch_bp
tests_t_switch_bp_LDADD = $(TEST_LIBS_ISO)
tests_t_switch_bp_CPPFLAGS = $(AM_CPPFLAGS) \
	-DSYSTEM_EXAMPLES='"$(abs_top_srcdir)/examples/systems"'
check_PROGRAMS += tests/t_attractors
TESTS += tests/t_attractors
tests_t_attractors_LDADD = $(TEST_LIBS_ISO)
TESTS += tests/t_switch_pd_cli.sh tests/t_attractors_cli.sh
EXTRA_DIST += tests/t_switch_pd_cli.sh tests/t_attractors_cli.sh

# ---- isolators/nsys: user-defined n-DOF systems
check_PROGRAMS += tests/t_nsys_sdof tests/t_nsys_linear tests/t_nsys_jac \
	tests/t_nsys_chain tests/t_nsys_td tests/t_nsys_loss
TESTS += tests/t_nsys_sdof tests/t_nsys_linear tests/t_nsys_jac \
	tests/t_nsys_chain tests/t_nsys_td tests/t_nsys_loss
tests_t_nsys_sdof_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_linear_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_jac_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_chain_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_td_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_loss_LDADD = $(TEST_LIBS_ISO)
# Stability from the variational equation: against Hill (Duffing, qzs)
# and against time integration on chains of 2 to 50 DOFs.
check_PROGRAMS += tests/t_stab_variational
TESTS += tests/t_stab_variational
tests_t_stab_variational_LDADD = $(TEST_LIBS_ISO)

# ---- isolators/mount6: the six-DOF mount, linear and nonlinear
MOUNT_TESTS = \
	tests/t_mount_modal \
	tests/t_mount_stiffness \
	tests/t_mount_sdof \
	tests/t_mount_shock \
	tests/t_mount_errors \
	tests/t_mount_nl_file \
	tests/t_mount_nl_linear \
	tests/t_mount_nl_qzs \
	tests/t_mount_nl_friction
check_PROGRAMS += $(MOUNT_TESTS)
TESTS += $(MOUNT_TESTS)
tests_t_mount_modal_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_stiffness_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_sdof_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_shock_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_errors_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_file_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_linear_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_qzs_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_nl_friction_LDADD = $(TEST_LIBS_ISO)
tests_t_mount_modal_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_stiffness_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_sdof_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_shock_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_errors_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_nl_file_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_nl_linear_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
tests_t_mount_nl_qzs_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)

# ---- isolators/io: system-file and mount-file readers
check_PROGRAMS += tests/t_nsys_json
TESTS += tests/t_nsys_json
tests_t_nsys_json_LDADD = $(TEST_LIBS_ISO)
tests_t_nsys_json_CPPFLAGS = $(AM_CPPFLAGS) \
	-DSYSTEM_EXAMPLES='"$(abs_top_srcdir)/examples/systems"' \
	-DMOUNT_EXAMPLES='"$(abs_top_srcdir)/examples/mount"'
# every element form through both readers (the one element table)
check_PROGRAMS += tests/t_io_elements
TESTS += tests/t_io_elements
tests_t_io_elements_LDADD = $(TEST_LIBS_ISO)

# automatic continuation scaling of system files (nsys_scales_get)
check_PROGRAMS += tests/t_nsys_scale
TESTS += tests/t_nsys_scale
tests_t_nsys_scale_LDADD = $(TEST_LIBS_ISO)
TESTS += tests/t_system_scale.sh
EXTRA_DIST += tests/t_system_scale.sh
TESTS += tests/t_units_cli.sh
EXTRA_DIST += tests/t_units_cli.sh
# plausibility warnings of SI input (qzs, friction1, friction2)
check_PROGRAMS += tests/t_si_plausible
TESTS += tests/t_si_plausible
tests_t_si_plausible_LDADD = $(TEST_LIBS_ISO)

# ---- optim: design optimisation
OPT_TESTS = tests/t_opt_spec tests/t_opt_fs tests/t_opt_phase \
	tests/t_opt_three tests/t_opt_robust tests/t_opt_fail
check_PROGRAMS += $(OPT_TESTS)
TESTS += $(OPT_TESTS)
tests_t_opt_spec_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_fs_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_phase_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_three_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_robust_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_fail_LDADD = $(TEST_LIBS_OPT)
tests_t_opt_spec_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_fs_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_phase_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_three_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_robust_CFLAGS = $(TEST_CFLAGS_OPT)
tests_t_opt_fail_CFLAGS = $(TEST_CFLAGS_OPT)

# The error contract of doc/errors.md: every status and exit code provoked.
check_PROGRAMS += tests/t_errors
TESTS += tests/t_errors
tests_t_errors_LDADD = optim/libopt.la $(TEST_LIBS_ISO) $(NLOPT_LIBS)
tests_t_errors_CFLAGS = $(AM_CFLAGS) $(NLOPT_CFLAGS)
CLEANFILES += t_errors.csv
EXTRA_DIST += doc/errors.md

# ---- the command line (runs ./cli/isocont from the build directory)
TESTS += tests/t_cli.sh tests/t_interrupt.sh tests/t_system_cli.sh tests/t_report.sh
EXTRA_DIST += tests/t_cli.sh tests/t_interrupt.sh tests/t_system_cli.sh tests/t_report.sh
check_PROGRAMS += tests/t_map_cli tests/t_identify_cli
TESTS += tests/t_map_cli tests/t_identify_cli
tests_t_map_cli_CFLAGS = $(AM_CFLAGS) $(JANSSON_CFLAGS)
tests_t_map_cli_LDADD = $(JANSSON_LIBS) -lm
tests_t_identify_cli_LDADD = $(TEST_LIBS_ISO)
# the mount CLI test links cli/cmd_mount.c itself (no dependency on cli/main.c)
check_PROGRAMS += tests/t_mount_cli
TESTS += tests/t_mount_cli
tests_t_mount_cli_SOURCES = tests/t_mount_cli.c cli/cmd_mount.c cli/atomic.c
tests_t_mount_cli_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS) -I$(top_srcdir)/cli
tests_t_mount_cli_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
tests_t_mount_cli_LDADD = $(TEST_LIBS_ISO)
CLEANFILES += t_mount_cli.*

# ---- complete curves and harmonic convergence of the FRF (iso_frf_cover):
# the Duffing cases against closed forms, time integration and H = 21; the
# command line (exit status, JSON segments and harmonic_convergence, the
# warning, --harmonics auto)
check_PROGRAMS += tests/t_frf_cover
TESTS += tests/t_frf_cover tests/t_frf_cover_cli.sh
tests_t_frf_cover_LDADD = $(TEST_LIBS_ISO)
EXTRA_DIST += tests/t_frf_cover_cli.sh
# ---- names, plots, docs and progress a user can rely on (the command line)
TESTS += tests/t_names.sh tests/t_plot_labels.sh tests/t_docs_cli.sh
EXTRA_DIST += tests/t_names.sh tests/t_plot_labels.sh tests/t_docs_cli.sh
# ---- ranges that contain the answer: range-end maxima flagged, the stable
# peak, --range auto, Omega ranges above 0, unstable intervals as the CSV;
# the README tour's JSON has no range-end maximum reported as exact
check_PROGRAMS += tests/t_frf_range
TESTS += tests/t_frf_range tests/t_ranges.sh tests/t_tour_json.sh
tests_t_frf_range_LDADD = $(TEST_LIBS_ISO)
EXTRA_DIST += tests/t_ranges.sh tests/t_tour_json.sh
# ---- silently wrong answers refused: sweep values checked as --set, a
# parameter swept twice, an infeasible optimum, overflowing mount inputs,
# an undamped Taylor map; a softening FRF that leaves through its start
TESTS += tests/t_refuse_wrong.sh
EXTRA_DIST += tests/t_refuse_wrong.sh
# ---- bounded inputs: special files refused, work capped, a message for
# every refused option, no directories created by outputs
TESTS += tests/t_bounded_input.sh
EXTRA_DIST += tests/t_bounded_input.sh
# ---- strict input: unknown keys of mount files (with the nearest valid
# key), implausible masses of system files, non-finite stability matrices;
# output streams: /dev/stdout-style paths written in place, stdout write
# errors exit 3
check_PROGRAMS += tests/t_strict_mount
TESTS += tests/t_strict_mount
tests_t_strict_mount_LDADD = $(TEST_LIBS_ISO)
tests_t_strict_mount_CPPFLAGS = $(MOUNT_TEST_CPPFLAGS)
check_PROGRAMS += tests/t_strict_flq
TESTS += tests/t_strict_flq tests/t_strict_input.sh tests/t_strict_streams.sh
tests_t_strict_flq_LDADD = $(TEST_LIBS_CONT)
EXTRA_DIST += tests/t_strict_input.sh tests/t_strict_streams.sh
# ---- continuation in a model parameter at a fixed frequency (iso_cont_run):
# the Duffing S-curve in F against the H = 1 closed form (points, the two
# folds, stability), physical parameters (f0, the mass at a fixed omega)
check_PROGRAMS += tests/t_cont_param
TESTS += tests/t_cont_param tests/t_cont_param_cli.sh
tests_t_cont_param_LDADD = $(TEST_LIBS_ISO)
EXTRA_DIST += tests/t_cont_param_cli.sh
# ---- backbone curves and nonlinear modes (iso_backbone_run): the Duffing
# backbone against the exact elliptic-integral period (both signs of beta),
# the modal damping ratio of viscous damping, a Jenkins element against its
# describing function (H = 1)
check_PROGRAMS += tests/t_backbone
TESTS += tests/t_backbone
tests_t_backbone_LDADD = $(TEST_LIBS_ISO)
tests_t_backbone_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS)
# ---- the periodic solutions at one frequency (iso_orbit_find) and their
# reconstruction: Duffing against the H = 1 closed form, a Jenkins loop area
check_PROGRAMS += tests/t_orbit
TESTS += tests/t_orbit
tests_t_orbit_LDADD = $(TEST_LIBS_ISO)
# ---- isocont serve: hostile requests, concurrent clients, cancelled jobs
# (t_serve), and the page in headless chromium over the DevTools protocol
# (t_serve_browser.sh; skipped without node, chromium or libmicrohttpd)
check_PROGRAMS += tests/t_serve
TESTS += tests/t_serve tests/t_serve_browser.sh
tests_t_serve_CFLAGS = $(AM_CFLAGS) $(JANSSON_CFLAGS)
tests_t_serve_LDADD = $(JANSSON_LIBS) -lpthread -lm
EXTRA_DIST += tests/t_serve_browser.sh tests/browser/serve_tour.js
# ---- friction at the speed of smooth elements: the per-element harmonic
# Jacobian of the hysteretic AFT (projected rows vs dense, vs differences);
# the contact element against time integration and closed forms, the
# element travel
check_PROGRAMS += tests/t_fric_jac
TESTS += tests/t_fric_jac tests/t_contact.sh
tests_t_fric_jac_LDADD = $(TEST_LIBS_ELEMENTS)
EXTRA_DIST += tests/t_contact.sh
# ---- condensed systems: linear DOFs eliminated per harmonic, the
# recovered response against the full system, same folds, peak and
# unstable ranges; the automatic rule and the refusals
check_PROGRAMS += tests/t_nsys_condense
TESTS += tests/t_nsys_condense
tests_t_nsys_condense_LDADD = $(TEST_LIBS_ISO)
# ---- matrices from Matrix Market files and condensed FE beams through
# the command line
TESTS += tests/t_nsys_mtx.sh
EXTRA_DIST += tests/t_nsys_mtx.sh

# ---- stability right by default at any size: the default method's unstable
# ranges on chains of 2 to 20 DOFs against time integration and Hill.
check_PROGRAMS += tests/t_stab_chains
TESTS += tests/t_stab_chains
tests_t_stab_chains_LDADD = $(TEST_LIBS_ISO)
# ---- validate --save-time: the integrated time histories against the
# harmonic balance validate reports (first harmonic, periodicity, v = dq/dt)
TESTS += tests/t_validate_save.sh
EXTRA_DIST += tests/t_validate_save.sh
# ---- run-time checks: Liouville, multiplier structure, event labels,
# aliasing and the two stability methods on every FRF point; --strict
check_PROGRAMS += tests/t_checks
TESTS += tests/t_checks tests/t_checks_cli.sh
tests_t_checks_LDADD = $(TEST_LIBS_ISO)
EXTRA_DIST += tests/t_checks_cli.sh
