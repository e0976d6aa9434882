# isolators/analysis/local.mk -- analyses of any model: FRF driver, Taylor and fold maps, sweeps, rubber identification
ISO_PARTS += isolators/analysis/libiso_analysis.la
isolators_analysis_libiso_analysis_la_SOURCES = \
	isolators/analysis/iso_frf.h \
	isolators/analysis/iso_frf.c \
	isolators/analysis/iso_frf_start.c \
	isolators/analysis/iso_frf_cover.c \
	isolators/analysis/iso_frf_hconv.c \
	isolators/analysis/iso_frf_checks.h \
	isolators/analysis/iso_frf_checks.c \
	isolators/analysis/iso_frf_range.c \
	isolators/analysis/iso_map.h \
	isolators/analysis/iso_cells.h \
	isolators/analysis/iso_cells.c \
	isolators/analysis/iso_map_peak.c \
	isolators/analysis/iso_map_taylor.c \
	isolators/analysis/iso_map_folds.c \
	isolators/analysis/iso_sweep.c \
	isolators/analysis/rubber_identify.h \
	isolators/analysis/rubber_identify.c \
	isolators/analysis/iso_cont.h \
	isolators/analysis/iso_cont_map.h \
	isolators/analysis/iso_cont_map.c \
	isolators/analysis/iso_cont.c \
	isolators/analysis/iso_backbone.c \
	isolators/analysis/iso_orbit.c \
	isolators/analysis/iso_cont_mult.c \
	isolators/analysis/iso_branch.h \
	isolators/analysis/iso_branch_internal.h \
	isolators/analysis/iso_branch.c \
	isolators/analysis/iso_branch_model.c \
	isolators/analysis/iso_branch_pd.c \
	isolators/analysis/iso_branch_bp.c \
	isolators/analysis/iso_attractors.h \
	isolators/analysis/iso_attractors.c
ISO_ALL_SRC += $(isolators_analysis_libiso_analysis_la_SOURCES)
isolators_analysis_libiso_analysis_la_CPPFLAGS = $(ISO_INC_ANALYSIS)
isolators_analysis_libiso_analysis_la_CFLAGS = $(ISO_LIB_CFLAGS)
pkginclude_HEADERS += isolators/analysis/iso_frf.h isolators/analysis/iso_map.h isolators/analysis/rubber_identify.h isolators/analysis/iso_cont.h isolators/analysis/iso_branch.h isolators/analysis/iso_attractors.h
