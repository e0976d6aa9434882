#!/bin/sh
# tests/t_symbols.sh -- each library exports its public API and nothing else.
#
# For libcont, libiso and libopt: the defined dynamic symbols of the shared
# library (nm -D --defined-only) are all declared in the installed headers
# of its folder, and every function those headers declare is exported
# (a declaration without a definition, or one the export list misses, is
# caught).  The declarations come from scripts/public-symbols.sh, the
# script the export lists are made with; that each exported name also
# appears in a header is checked with grep independently of it.  A few
# internal functions are named to check that they stay hidden.
# PUBLIC_HEADERS (pkginclude_HEADERS) is set by tests/local.mk.
: "${srcdir:=.}"
: "${top_builddir:=.}"
n=0
fail=0
ok () { n=$((n + 1)); echo "ok $n - $1"; }
notok () { n=$((n + 1)); fail=1; echo "not ok $n - $1"; }

if ! command -v nm >/dev/null 2>&1; then
  echo "1..0 # SKIP nm not found"
  exit 0
fi
if [ ! -f "$top_builddir/libcont/.libs/libcont.so" ]; then
  echo "1..0 # SKIP no ELF shared libraries built"
  exit 0
fi
if [ -z "$PUBLIC_HEADERS" ]; then
  echo "1..0 # SKIP PUBLIC_HEADERS not set (run through make check)"
  exit 0
fi
tmp=${TMPDIR:-/tmp}/t_symbols.$$
mkdir "$tmp" || exit 1
trap 'rm -rf "$tmp"' 0

for spec in libcont:libcont/.libs/libcont.so:libcont/ \
            libiso:isolators/.libs/libiso.so:isolators/ \
            libopt:optim/.libs/libopt.so:optim/; do
  lib=${spec%%:*}
  rest=${spec#*:}
  so=$top_builddir/${rest%%:*}
  prefix=${rest#*:}
  nm -D --defined-only "$so" | awk 'NF >= 3 { print $3 }' \
    | grep -v -x -e _init -e _fini -e _edata -e _end -e __bss_start \
    | LC_ALL=C sort -u > "$tmp/$lib.exp"
  # shellcheck disable=SC2086
  sh "$srcdir/scripts/public-symbols.sh" "$srcdir" "$prefix" $PUBLIC_HEADERS \
    > "$tmp/$lib.decl"
  hdrs=
  for h in $PUBLIC_HEADERS; do
    case $h in "$prefix"*) hdrs="$hdrs $srcdir/$h" ;; esac
  done
  nexp=$(wc -l < "$tmp/$lib.exp")
  ndecl=$(wc -l < "$tmp/$lib.decl")
  if [ "$ndecl" -gt 10 ]; then
    ok "$lib: its installed headers declare $ndecl functions"
  else
    notok "$lib: only $ndecl declarations found in$hdrs"
  fi
  extra=$(LC_ALL=C comm -23 "$tmp/$lib.exp" "$tmp/$lib.decl")
  if [ -z "$extra" ]; then
    ok "$lib: each of the $nexp exported symbols is declared in a public header"
  else
    notok "$lib: exported but not declared in a public header:" $extra
  fi
  missing=$(LC_ALL=C comm -13 "$tmp/$lib.exp" "$tmp/$lib.decl")
  if [ -z "$missing" ]; then
    ok "$lib: every public declaration is exported"
  else
    notok "$lib: declared in a public header but not exported:" $missing
  fi
  nogrep=
  while read -r s; do
    # shellcheck disable=SC2086
    grep -q -w -e "$s" $hdrs || nogrep="$nogrep $s"
  done < "$tmp/$lib.exp"
  if [ -z "$nogrep" ]; then
    ok "$lib: grep finds every exported name in the headers"
  else
    notok "$lib: exported names absent from the headers:$nogrep"
  fi
done

leaked=
for s in cont_set_error flq_sort_by_re fric_df fric_td_steady hslds_df \
         iso_json_locate nsys_td_integrate iso_mount_errf opt_expr_parse; do
  cat "$tmp"/*.exp | grep -q -x -e "$s" && leaked="$leaked $s"
done
if [ -z "$leaked" ]; then
  ok "internal functions (fric_df, hslds_df, iso_json_locate, ...) are not exported"
else
  notok "internal functions exported:$leaked"
fi
echo "1..$n"
exit $fail
