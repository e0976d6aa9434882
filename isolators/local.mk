# isolators/local.mk -- libiso: the isolator models (registry, instances, models).
# NOTE: automake canonical name is isolators_libiso_la_* (path isolators/libiso.la), NOT libiso_libiso_la_*.
# Model files add themselves with  isolators_libiso_la_SOURCES += isolators/x.c  in their own fragment.
lib_LTLIBRARIES += isolators/libiso.la
isolators_libiso_la_SOURCES = \
	isolators/iso_model.c \
	isolators/iso_registry.c \
	isolators/iso_frf.c \
	isolators/linear.c \
	isolators/duffing.c
isolators_libiso_la_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS)
isolators_libiso_la_LIBADD = libcont/libcont.la $(GSL_LIBS) $(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
isolators_libiso_la_LDFLAGS = $(AM_LDFLAGS) -version-info $(ISO_LT_VERSION) -no-undefined
pkginclude_HEADERS += isolators/iso.h isolators/iso_frf.h
