# isolators/nsys/local.mk -- user-defined n-DOF systems
ISO_PARTS += isolators/nsys/libiso_nsys.la
isolators_nsys_libiso_nsys_la_SOURCES = \
	isolators/nsys/nsys.h \
	isolators/nsys/nsys_internal.h \
	isolators/nsys/nsys.c \
	isolators/nsys/nsys_condense.c \
	isolators/nsys/nsys_force.c \
	isolators/nsys/nsys_guess.c \
	isolators/nsys/nsys_hyst.c \
	isolators/nsys/nsys_model.c \
	isolators/nsys/nsys_rattle.c \
	isolators/nsys/nsys_mtx.c \
	isolators/nsys/nsys_scale.c \
	isolators/nsys/nsys_td.c
ISO_ALL_SRC += $(isolators_nsys_libiso_nsys_la_SOURCES)
isolators_nsys_libiso_nsys_la_CPPFLAGS = $(ISO_INC_NSYS)
isolators_nsys_libiso_nsys_la_CFLAGS = $(ISO_LIB_CFLAGS)
pkginclude_HEADERS += isolators/nsys/nsys.h
