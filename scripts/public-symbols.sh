#!/bin/sh
# scripts/public-symbols.sh -- the functions a library's public headers
# declare, one a line, sorted: the list of symbols the library exports
# (libtool -export-symbols) and that tests/t_symbols.sh checks.
#
# usage: public-symbols.sh SRCDIR PREFIX HEADER...
#   Of the HEADERs (paths relative to SRCDIR, as in pkginclude_HEADERS),
#   those under the folder PREFIX (libcont/, isolators/, optim/) are read.
#
# A declaration is a top-level statement ending in ';' outside braces that
# is not a typedef and has a parameter list: its name is the identifier
# before the first '('.  The public headers declare no data, no macros
# that expand to declarations and no inline functions (STYLE: one
# declaration, one comment); a header that did would need this extended.
srcdir=$1
prefix=$2
shift 2
files=
for h in "$@"; do
  case $h in
    "$prefix"*) files="$files $srcdir/$h" ;;
  esac
done
test -n "$files" || exit 0
# shellcheck disable=SC2086
cat $files | awk '
  # comments, preprocessor lines and extern "C" wrappers out
  { text = text $0 "\n" }
  END {
    out = ""; n = length (text); i = 1
    while (i <= n) {
      c = substr (text, i, 1); d = substr (text, i, 2)
      if (d == "/*") { j = index (substr (text, i + 2), "*/"); i += j + 3; continue }
      if (d == "//") { while (i <= n && substr (text, i, 1) != "\n") i++; continue }
      out = out c; i++
    }
    m = split (out, lines, "\n"); body = ""
    for (k = 1; k <= m; k++)
      if (lines[k] !~ /^[ \t]*#/) body = body " " lines[k]
    gsub (/extern[ \t]*"C"[ \t]*\{/, " ", body)
    depth = 0; stmt = ""; n = length (body)
    for (i = 1; i <= n; i++) {
      c = substr (body, i, 1)
      if (c == "{") { depth++; continue }
      if (c == "}") { if (depth > 0) depth--; continue }
      if (depth > 0) continue
      if (c != ";") { stmt = stmt c; continue }
      if (stmt !~ /^[ \t]*typedef[ \t]/ && index (stmt, "(") > 0) {
        name = substr (stmt, 1, index (stmt, "(") - 1)
        sub (/[ \t]+$/, "", name)
        if (match (name, /[A-Za-z_][A-Za-z_0-9]*$/))
          print substr (name, RSTART, RLENGTH)
      }
      stmt = ""
    }
  }' | LC_ALL=C sort -u
