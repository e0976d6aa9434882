# isolators/local.mk -- libiso: one convenience library per folder, linked
# into the installed isolators/libiso.la.  The dependencies run one way,
#   core <- elements <- {models, nsys} <- mount6 <- io,   core <- analysis
# (analysis reaches the models by name, through the registry of iso.h),
# and each folder compiles with the include paths of the folders it may use
# and no others (ISO_INC_* below), so a header included against that
# direction does not compile; tests/t_layout.sh also checks the links.  doc/README.md has the map of the folders.
ISO_INC_CORE = -I$(top_srcdir)/libcont -I$(top_srcdir)/isolators/core
ISO_INC_ELEMENTS = $(ISO_INC_CORE) -I$(top_srcdir)/isolators/elements
ISO_INC_MODELS = $(ISO_INC_ELEMENTS) -I$(top_srcdir)/isolators/models
ISO_INC_NSYS = $(ISO_INC_ELEMENTS) -I$(top_srcdir)/isolators/nsys
ISO_INC_MOUNT6 = $(ISO_INC_NSYS) -I$(top_srcdir)/isolators/mount6
ISO_INC_IO = $(ISO_INC_MOUNT6) -I$(top_srcdir)/isolators/io
ISO_INC_ANALYSIS = $(ISO_INC_CORE) -I$(top_srcdir)/isolators/analysis
# What the programs outside the library (CLI, tests, examples) see.
ISO_INC_ALL = $(ISO_INC_IO) -I$(top_srcdir)/isolators/models \
	-I$(top_srcdir)/isolators/analysis
ISO_LIB_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(JANSSON_CFLAGS) $(OPENMP_CFLAGS)

ISO_PARTS =
ISO_ALL_SRC =
include isolators/core/local.mk
include isolators/elements/local.mk
include isolators/models/local.mk
include isolators/analysis/local.mk
include isolators/nsys/local.mk
include isolators/mount6/local.mk
include isolators/io/local.mk
noinst_LTLIBRARIES += $(ISO_PARTS)

lib_LTLIBRARIES += isolators/libiso.la
isolators_libiso_la_SOURCES =
isolators_libiso_la_LIBADD = $(ISO_PARTS) libcont/libcont.la $(GSL_LIBS) \
	$(JANSSON_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) -lm
isolators_libiso_la_LDFLAGS = $(AM_LDFLAGS) $(OPENMP_CFLAGS) \
	-version-info $(ISO_LT_VERSION) -no-undefined
# Exported: exactly the functions the installed headers of isolators/
# declare (libtool -export-symbols with the list scripts/public-symbols.sh
# makes from them; Makefile.am has the rule).  The folders' internal
# functions stay in their convenience libraries, which tests of internals
# link directly.
isolators_libiso_la_LDFLAGS += -export-symbols isolators/libiso.sym
EXTRA_isolators_libiso_la_DEPENDENCIES = isolators/libiso.sym
