# isolators/io/local.mk -- the file readers: system files and mount files
ISO_PARTS += isolators/io/libiso_io.la
isolators_io_libiso_io_la_SOURCES = \
	isolators/io/iso_io.h \
	isolators/io/json_pos.h \
	isolators/io/json_pos.c \
	isolators/io/io_elements.h \
	isolators/io/io_elements.c \
	isolators/io/nsys_json.c \
	isolators/io/mount6_json.c
ISO_ALL_SRC += $(isolators_io_libiso_io_la_SOURCES)
isolators_io_libiso_io_la_CPPFLAGS = $(ISO_INC_IO)
isolators_io_libiso_io_la_CFLAGS = $(ISO_LIB_CFLAGS)
pkginclude_HEADERS += isolators/io/iso_io.h
