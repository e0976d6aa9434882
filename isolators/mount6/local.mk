# isolators/mount6/local.mk -- six-DOF mount analyses and the nonlinear mount
ISO_PARTS += isolators/mount6/libiso_mount6.la
isolators_mount6_libiso_mount6_la_SOURCES = \
	isolators/mount6/mount6.h \
	isolators/mount6/mount6_internal.h \
	isolators/mount6/mount6_model.c \
	isolators/mount6/mount6_modal.c \
	isolators/mount6/mount6_static.c \
	isolators/mount6/mount6_harmonic.c \
	isolators/mount6/mount6_random.c \
	isolators/mount6/mount6_shock.c \
	isolators/mount6/mount6_nl.c
ISO_ALL_SRC += $(isolators_mount6_libiso_mount6_la_SOURCES)
isolators_mount6_libiso_mount6_la_CPPFLAGS = $(ISO_INC_MOUNT6)
isolators_mount6_libiso_mount6_la_CFLAGS = $(ISO_LIB_CFLAGS)
pkginclude_HEADERS += isolators/mount6/mount6.h
