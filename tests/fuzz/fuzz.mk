# tests/fuzz/fuzz.mk -- libFuzzer targets for every user-input parser
# Not part of "make all" or "make check":
#   make fuzz                      builds tests/fuzz/fuzz_* with clang
#   make fuzz-run [FUZZ_SECONDS=N] builds and runs each target N s (60)
# Included last from Makefile.am so the library source lists are complete.
FUZZ_TARGETS = fuzz_mount_json fuzz_psd fuzz_identify_csv fuzz_set fuzz_cli_args \
	fuzz_system_json
FUZZ_CPPFLAGS = $(ISO_INC_ALL) -I$(top_srcdir)/optim -I$(top_srcdir)/cli
FUZZ_LIBS = $(NLOPT_LIBS) $(GSL_LIBS) $(LAPACKE_LIBS) $(OPENBLAS_LIBS) $(JANSSON_LIBS)
FUZZ_CLI_SRC = cli/common.c cli/args.c cli/atomic.c cli/cmd_identify.c cli/cmd_mount.c \
	cli/cmd_taylor_map.c cli/plot.c cli/out_csv.c cli/out_json.c \
	cli/frf_branches.c

fuzz:
	FUZZ_CPPFLAGS='$(FUZZ_CPPFLAGS)' $(SHELL) $(top_srcdir)/tests/fuzz/build.sh '$(top_srcdir)' '$(top_builddir)' \
	  '$(libcont_libcont_la_SOURCES) $(ISO_ALL_SRC)' \
	  '$(FUZZ_CLI_SRC)' '$(FUZZ_LIBS)'

fuzz-run: fuzz
	FUZZ_BIN='$(top_builddir)/tests/fuzz' $(SHELL) $(top_srcdir)/tests/fuzz/run.sh

.PHONY: fuzz fuzz-run

EXTRA_DIST += tests/fuzz/fuzz.mk tests/fuzz/build.sh tests/fuzz/run.sh \
	tests/fuzz/fuzz_common.h tests/fuzz/fuzz_mount_json.c tests/fuzz/fuzz_psd.c \
	tests/fuzz/fuzz_identify_csv.c tests/fuzz/fuzz_set.c \
	tests/fuzz/fuzz_cli_args.c tests/fuzz/fuzz_system_json.c tests/fuzz/corpus

# "make clean-fuzz" removes the instrumented objects, targets and run logs.
clean-fuzz:
	rm -rf tests/fuzz/obj tests/fuzz/fuzz_mount_json tests/fuzz/fuzz_psd \
	  tests/fuzz/fuzz_identify_csv tests/fuzz/fuzz_set tests/fuzz/fuzz_cli_args \
	  tests/fuzz/fuzz_system_json tests/fuzz/run
.PHONY: clean-fuzz
