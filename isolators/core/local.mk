# isolators/core/local.mk -- the model interface: iso.h, instances, the table-driven resolve, status texts, SDOF outputs, the static start of a solve
ISO_PARTS += isolators/core/libiso_core.la
isolators_core_libiso_core_la_SOURCES = \
	isolators/core/iso.h \
	isolators/core/iso_model.c \
	isolators/core/iso_resolve.h \
	isolators/core/iso_resolve.c \
	isolators/core/iso_strerror.c \
	isolators/core/iso_suggest.c \
	isolators/core/iso_input.c \
	isolators/core/iso_output.c \
	isolators/core/iso_sdof.h \
	isolators/core/iso_sdof.c \
	isolators/core/iso_static.c
ISO_ALL_SRC += $(isolators_core_libiso_core_la_SOURCES)
isolators_core_libiso_core_la_CPPFLAGS = $(ISO_INC_CORE)
isolators_core_libiso_core_la_CFLAGS = $(ISO_LIB_CFLAGS)
pkginclude_HEADERS += isolators/core/iso.h
