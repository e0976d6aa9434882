# Makefile.am -- one non-recursive build; each folder contributes a fragment (local.mk)
# that only appends to the variables initialised here.
ACLOCAL_AMFLAGS = -I m4

# Programs outside the libraries (CLI, tests, examples, benchmarks) see every
# public header; each library folder sets its own, narrower include paths.
AM_CPPFLAGS = $(ISO_INC_ALL) -I$(top_srcdir)/optim
AM_CFLAGS = $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_LDFLAGS)

lib_LTLIBRARIES =
noinst_LTLIBRARIES =
bin_PROGRAMS =
noinst_PROGRAMS =
check_PROGRAMS =
noinst_HEADERS =
BUILT_SOURCES =
pkginclude_HEADERS =
TESTS =
EXTRA_DIST = README.md .ci/run
CLEANFILES =
DISTCLEANFILES =

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = libcont.pc libiso.pc libopt.pc

# TAP per assertion: LOG_DRIVER (not TEST_LOG_DRIVER) applies to test binaries.
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh

# the libraries, in their dependency order: optim -> isolators -> libcont
include libcont/local.mk
include isolators/local.mk
include optim/local.mk
# what is built on them
include cli/local.mk
include tests/local.mk
include tests/stress.mk
include tests/fuzz/fuzz.mk
include bench/local.mk
include examples/local.mk
include doc/doc.mk
include python/local.mk

# Each library exports the functions its folder's installed headers declare
# and nothing else: FOLDER/LIB.sym lists them for libtool -export-symbols,
# made from pkginclude_HEADERS (so a header a fragment installs counts).
PUBLIC_SYMBOLS = $(SHELL) $(top_srcdir)/scripts/public-symbols.sh
SYMBOL_LISTS = libcont/libcont.sym isolators/libiso.sym optim/libopt.sym
EXTRA_DIST += scripts/public-symbols.sh
CLEANFILES += $(SYMBOL_LISTS)
libcont/libcont.sym: $(pkginclude_HEADERS) $(top_srcdir)/scripts/public-symbols.sh
	@$(MKDIR_P) libcont
	$(AM_V_GEN)$(PUBLIC_SYMBOLS) $(top_srcdir) libcont/ $(pkginclude_HEADERS) > $@-t && mv $@-t $@
isolators/libiso.sym: $(pkginclude_HEADERS) $(top_srcdir)/scripts/public-symbols.sh
	@$(MKDIR_P) isolators
	$(AM_V_GEN)$(PUBLIC_SYMBOLS) $(top_srcdir) isolators/ $(pkginclude_HEADERS) > $@-t && mv $@-t $@
optim/libopt.sym: $(pkginclude_HEADERS) $(top_srcdir)/scripts/public-symbols.sh
	@$(MKDIR_P) optim
	$(AM_V_GEN)$(PUBLIC_SYMBOLS) $(top_srcdir) optim/ $(pkginclude_HEADERS) > $@-t && mv $@-t $@
