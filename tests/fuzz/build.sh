#!/bin/sh
# tests/fuzz/build.sh -- builds the libFuzzer targets ("make fuzz").
#
# Usage: build.sh SRCDIR BUILDDIR "LIB_SOURCES" "CLI_SOURCES" "LIBS"
# Compiles every C source once with clang -fsanitize=fuzzer-no-link,
# address,undefined into BUILDDIR/tests/fuzz/obj (the library objects of
# the normal build are gcc/libtool objects without coverage), then links
# each target with -fsanitize=fuzzer,address,undefined.  FUZZ_CC overrides
# the compiler (default clang-14, else clang).
set -e
src=$1
bld=$2
libsrc=$3
clisrc=$4
libs=$5
cc=${FUZZ_CC:-}
if [ -z "$cc" ]; then
  if command -v clang-14 >/dev/null 2>&1; then cc=clang-14; else cc=clang; fi
fi
out="$bld/tests/fuzz"
obj="$out/obj"
mkdir -p "$obj"
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cflags="-g -O1 -std=c99 $san -I$bld -I$src/tests/fuzz ${FUZZ_CPPFLAGS:-}"
targets="fuzz_mount_json fuzz_psd fuzz_identify_csv fuzz_set fuzz_cli_args fuzz_system_json"

# Library and CLI objects (only .c files of the automake source lists).
objs=""
jobs=""
for f in $libsrc $clisrc; do
  case $f in
    *.c) ;;
    *) continue ;;
  esac
  [ "$f" = cli/main.c ] && continue
  o="$obj/$(echo "$f" | tr / _ | sed 's/\.c$/.o/')"
  objs="$objs $o"
  if [ ! -f "$o" ] || [ "$src/$f" -nt "$o" ]; then
    jobs="$jobs $f"
  fi
done
if [ -n "$jobs" ]; then
  echo "fuzz: compiling $(echo $jobs | wc -w | tr -d ' ') sources with $cc"
  export cc cflags
  for f in $jobs; do
    echo "$src/$f $obj/$(echo "$f" | tr / _ | sed 's/\.c$/.o/')"
  done |
    xargs -n 2 -P "${FUZZ_JOBS:-2}" sh -c \
      '$cc $cflags -fsanitize=fuzzer-no-link -c "$1" -o "$2"' sh
fi
for t in $targets; do
  $cc $cflags -fsanitize=fuzzer "$src/tests/fuzz/$t.c" $objs $libs -lm -o "$out/$t"
  echo "fuzz: built tests/fuzz/$t"
done
