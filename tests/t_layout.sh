#!/bin/sh
# tests/t_layout.sh -- the dependency direction of the library folders
# (doc/README.md, "Map of the source tree"):
#   libcont <- isolators <- optim;
#   core <- elements <- {models, nsys} <- mount6 <- io,  core <- analysis,
# where analysis reaches the models only through the registry (by name,
# with the declarations of core's iso.h).
# Two independent checks per isolators folder:
#   1. every #include "X.h" of its sources names a header of libcont, of
#      the folder itself or of a folder it may use;
#   2. every symbol its convenience library leaves undefined (nm) is not
#      defined by the library of a folder it may NOT use, so a forward
#      declaration cannot hide a dependency the include paths would catch.
# Plus: libcont includes nothing of isolators/ or optim/, isolators/
# nothing of optim/.
: "${srcdir:=.}"
: "${top_builddir:=.}"
. "$srcdir/tests/tap.sh"

FOLDERS="core elements models nsys mount6 io analysis"
allowed () {   # the folders folder $1 may use, itself included
  case $1 in
    core) echo "core" ;;
    elements) echo "core elements" ;;
    models) echo "core elements models" ;;
    nsys) echo "core elements nsys" ;;
    mount6) echo "core elements nsys mount6" ;;
    io) echo "core elements nsys mount6 io" ;;
    analysis) echo "core analysis" ;;
  esac
}
allowed_link () {   # what folder $1's library may link against
  case $1 in
    analysis) echo "core models analysis" ;;
    *) allowed "$1" ;;
  esac
}
in_list () { case " $2 " in *" $1 "*) return 0 ;; esac; return 1; }

# header name -> folder
hdr_folder () {
  for d in $FOLDERS; do
    [ -f "$srcdir/isolators/$d/$1" ] && { echo "$d"; return; }
  done
  [ -f "$srcdir/libcont/$1" ] && { echo libcont; return; }
  [ -f "$srcdir/optim/$1" ] && { echo optim; return; }
  echo other
}

for d in $FOLDERS; do
  bad=""
  for f in "$srcdir"/isolators/$d/*.c "$srcdir"/isolators/$d/*.h; do
    [ -f "$f" ] || continue
    for h in $(sed -n 's/^#[ ]*include "\([^"]*\)".*/\1/p' "$f"); do
      [ "$h" = config.h ] && continue
      hf=$(hdr_folder "$h")
      if [ "$hf" = libcont ] || in_list "$hf" "$(allowed "$d")"; then :; else
        bad="$bad ${f##*/}:$h($hf)"
      fi
    done
  done
  [ -z "$bad" ]; ok $? "isolators/$d includes only headers of $(allowed "$d") and libcont${bad:+:$bad}"
done

bad=""
for f in "$srcdir"/libcont/*.c "$srcdir"/libcont/*.h; do
  for h in $(sed -n 's/^#[ ]*include "\([^"]*\)".*/\1/p' "$f"); do
    hf=$(hdr_folder "$h")
    [ "$hf" = libcont ] || [ "$h" = config.h ] || bad="$bad ${f##*/}:$h"
  done
done
[ -z "$bad" ]; ok $? "libcont includes only its own headers${bad:+:$bad}"
bad=""
for f in "$srcdir"/isolators/*/*.c "$srcdir"/isolators/*/*.h; do
  for h in $(sed -n 's/^#[ ]*include "\([^"]*\)".*/\1/p' "$f"); do
    [ "$(hdr_folder "$h")" = optim ] && bad="$bad ${f##*/}:$h"
  done
done
[ -z "$bad" ]; ok $? "isolators includes nothing of optim${bad:+:$bad}"

if ! command -v nm >/dev/null 2>&1; then
  skip "link-level dependency direction" "nm not found"
  tap_done
fi
tmp=${TMPDIR:-/tmp}/t_layout.$$
mkdir "$tmp" || exit 1
trap 'rm -rf "$tmp"' 0
have=1
for d in $FOLDERS; do
  a="$top_builddir/isolators/$d/.libs/libiso_$d.a"
  [ -f "$a" ] || { have=0; break; }
  nm --defined-only "$a" 2>/dev/null | awk 'NF == 3 && $2 ~ /[TDRB]/ { print $3 }' \
    | sort -u > "$tmp/def.$d"
  nm -u "$a" 2>/dev/null | awk '{ print $NF }' | sort -u > "$tmp/und.$d"
done
if [ $have -eq 0 ]; then
  skip "link-level dependency direction" "convenience libraries not built"
  tap_done
fi
for d in $FOLDERS; do
  bad=""
  for o in $FOLDERS; do
    in_list "$o" "$(allowed_link "$d")" && continue
    s=$(comm -12 "$tmp/und.$d" "$tmp/def.$o" | tr '\n' ' ')
    [ -n "$s" ] && bad="$bad $o: $s"
  done
  [ -z "$bad" ]; ok $? "isolators/$d uses no symbol of a folder above it${bad:+ (uses$bad)}"
done
# the check can fail: models' library does use core's symbols
[ -n "$(comm -12 "$tmp/und.models" "$tmp/def.core")" ]
ok $? "the link check sees models using core (it is not vacuous)"
tap_done
