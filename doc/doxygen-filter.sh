#!/bin/sh
# doc/doxygen-filter.sh -- Doxygen INPUT_FILTER for the isocont headers.
# The headers are documented with plain C comments (house style).  This
# filter, applied on the fly (the headers are not changed):
#  - makes a comment that starts a line ("/* ", optionally indented) a
#    Doxygen comment ("/** "), except the file banner on line 1 and
#    separator lines ("/* ---- ... */");
#  - makes a comment after a declaration on the same line a member comment
#    ("/**< ");
#  - escapes, inside comments only, the characters Doxygen would read as
#    commands or markup (\ @ < > # % & and a leading dot), so the text is
#    shown as written.
sed -e '1s|^/\* |/*  |' \
    -e '/^[ \t]*\/\* ---/!s|^\([ \t]*\)/\* |\1/** |' \
    -e 's|\([;,{]\)\([ \t]*\)/\* |\1\2/**< |' "$1" |
awk '
function esc(s,   t) {
  gsub(/\\/, "\\\\", s); gsub(/@/, "\\@", s); gsub(/</, "\\<", s)
  gsub(/>/, "\\>", s); gsub(/#/, "\\#", s); gsub(/%/, "\\%", s)
  gsub(/&/, "\\\\&", s)
  if (match(s, /^[ \t]*\./)) s = substr(s, 1, RLENGTH - 1) "\\" substr(s, RLENGTH)
  return s
}
{
  out = ""; rest = $0
  while (length(rest) > 0) {
    if (!inc) {
      i = index(rest, "/*")
      if (i == 0) { out = out rest; rest = ""; break }
      out = out substr(rest, 1, i + 1); rest = substr(rest, i + 2); inc = 1
      if (substr(rest, 1, 2) == "*<") { out = out "*<"; rest = substr(rest, 3) }
      else if (substr(rest, 1, 1) == "*" && substr(rest, 2, 1) != "/") { out = out "*"; rest = substr(rest, 2) }
    } else {
      j = index(rest, "*/")
      if (j == 0) { out = out esc(rest); rest = ""; break }
      out = out esc(substr(rest, 1, j - 1)) "*/"; rest = substr(rest, j + 2); inc = 0
    }
  }
  print out
}'
