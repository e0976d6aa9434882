# Makefile.am -- one non-recursive build; each folder contributes a fragment (local.mk)
# that only appends to the variables initialised here.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/libcont -I$(top_srcdir)/isolators -I$(top_srcdir)/optim
AM_CFLAGS = $(WARN_CFLAGS) $(SAN_CFLAGS)
AM_LDFLAGS = $(SAN_LDFLAGS)

lib_LTLIBRARIES =
bin_PROGRAMS =
noinst_PROGRAMS =
check_PROGRAMS =
noinst_HEADERS =
pkginclude_HEADERS =
TESTS =
EXTRA_DIST = README.md .ci/run
CLEANFILES =
DISTCLEANFILES =

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = libcont.pc libiso.pc libopt.pc

# TAP per assertion: LOG_DRIVER (not TEST_LOG_DRIVER) applies to test binaries.
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh

include libcont/local.mk
include libcont/stab.mk
include isolators/local.mk
include cli/local.mk
include optim/local.mk
include tests/local.mk
include bench/local.mk
include examples/local.mk
include isolators/mount.mk
include isolators/smooth.mk
include isolators/friction.mk
include isolators/maps.mk
include optim/cli.mk
include tests/fuzz/fuzz.mk
include tests/stress.mk
include doc/doc.mk
include isolators/nsys.mk
include isolators/sysfile.mk
