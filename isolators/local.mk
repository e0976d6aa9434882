# isolators/local.mk -- libiso: the isolator models (registry, instances, models).
# Model files add themselves to libiso_libiso_la_SOURCES in their own fragment.
lib_LTLIBRARIES += isolators/libiso.la
libiso_libiso_la_SOURCES = \
	isolators/iso_model.c \
	isolators/iso_registry.c \
	isolators/iso_frf.c \
	isolators/linear.c \
	isolators/duffing.c
libiso_libiso_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
libiso_libiso_la_LIBADD = libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
libiso_libiso_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(ISO_LT_VERSION) -no-undefined
pkginclude_HEADERS += isolators/iso.h isolators/iso_frf.h
