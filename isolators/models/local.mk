# isolators/models/local.mk -- the isolator models, one file each, and the registry of the built-in types
ISO_PARTS += isolators/models/libiso_models.la
isolators_models_libiso_models_la_SOURCES = \
	isolators/models/iso_rubber.h \
	isolators/models/iso_registry.c \
	isolators/models/linear.c \
	isolators/models/duffing.c \
	isolators/models/qzs.c \
	isolators/models/rubber.c \
	isolators/models/friction_resolve.h \
	isolators/models/friction1.c \
	isolators/models/friction2.c
ISO_ALL_SRC += $(isolators_models_libiso_models_la_SOURCES)
isolators_models_libiso_models_la_CPPFLAGS = $(ISO_INC_MODELS)
isolators_models_libiso_models_la_CFLAGS = $(ISO_LIB_CFLAGS)
pkginclude_HEADERS += isolators/models/iso_rubber.h
