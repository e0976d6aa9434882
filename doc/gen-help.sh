#!/bin/sh
# doc/gen-help.sh -- the CLI reference (Markdown) and the per-command man
# pages, generated from the --help output of the built binary so that they
# cannot drift from it.  Used by doc/doc.mk.
#   gen-help.sh md  BIN VERSION "CMD..." "MOUNT_ANALYSIS..."   > doc/cli.md
#   gen-help.sh man BIN VERSION CMD "MOUNT_ANALYSIS..."        > doc/isocont-CMD.1
set -e
mode=$1 bin=$2 version=$3 cmds=$4 analyses=$5

help_of () {   # help_of ARGS...: the --help text; fails if the command does
  out=$("$bin" "$@" --help) || { echo "gen-help.sh: '$bin $* --help' failed" >&2; exit 1; }
  printf '%s\n' "$out"
}

# one-line summary of CMD from the top-level command list
summary_of () {
  "$bin" --help | awk -v c="$1" '$1 == c { $1 = ""; sub(/^ +/, ""); print; exit }'
}

# roff-escape stdin: backslashes, leading dots and apostrophes
roff_esc () {
  sed -e 's/\\/\\e/g' -e "s/^\\./\\\\\\&./" -e "s/^'/\\\\\\&'/"
}

case $mode in
md)
  cat <<HDR
# isocont command-line reference

Generated from the \`--help\` output of isocont $version at build time
(doc/gen-help.sh); do not edit.  See also \`man isocont\` and
\`man isocont-COMMAND\`.

## isocont

\`\`\`
HDR
  help_of
  echo '```'
  for c in $cmds; do
    printf '\n## isocont %s\n\n%s\n\n```\n' "$c" "$(summary_of "$c")"
    help_of "$c"
    echo '```'
    if [ "$c" = mount ]; then
      for a in $analyses; do
        printf '\n### isocont mount %s\n\n```\n' "$a"
        help_of mount "$a"
        echo '```'
      done
    fi
  done
  ;;
man)
  c=$cmds
  up=$(echo "isocont-$c" | tr 'a-z' 'A-Z')
  echo ".\\\" isocont-$c.1 -- generated from 'isocont $c --help' by doc/gen-help.sh; do not edit."
  echo ".TH $up 1 \"\" \"isocont $version\" \"isocont manual\""
  echo ".SH NAME"
  echo "isocont-$c \\- $(summary_of "$c" | roff_esc)"
  echo ".SH SYNOPSIS"
  echo ".nf"
  # the usage line and its indented continuation lines, then the rest
  help_of "$c" | awk 'NR == 1 { sub(/^usage: /, ""); print; next }
                      !done && /^[ \t]+[^ \t]/ { print; next } { exit }' | roff_esc
  echo ".fi"
  echo ".SH DESCRIPTION"
  echo ".nf"
  help_of "$c" | awk 'NR == 1 { next } !done && /^[ \t]+[^ \t]/ { next }
                      !done && /^$/ { done = 1; next } { done = 1; print }' | roff_esc
  echo ".fi"
  if [ "$c" = mount ]; then
    for a in $analyses; do
      echo ".SS isocont mount $a"
      echo ".nf"
      help_of mount "$a" | roff_esc
      echo ".fi"
    done
  fi
  # the exit codes every command shares (cli/cli.h, doc/errors.md)
  echo ".SH EXIT STATUS"
  echo ".TP"; echo ".B 0"; echo "success"
  echo ".TP"; echo ".B 1"; echo "bad input (unknown model, parameter, preset or option, invalid value); a message on standard error"
  echo ".TP"; echo ".B 2"; echo "numerical failure: the run stopped early; what was computed is still written"
  echo ".TP"; echo ".B 3"; echo "input/output error; no truncated file is left"
  echo ".TP"; echo ".B 130"; echo "stopped by SIGINT (Ctrl-C): what was finished is written as complete files"
  echo ".TP"; echo ".B 143"; echo "stopped by SIGTERM, as for 130"
  echo ".PP"; echo "The full table is doc/errors.md."
  echo ".SH SEE ALSO"
  echo ".BR isocont (1)"
  ;;
*)
  echo "usage: gen-help.sh md|man BIN VERSION CMDS ANALYSES" >&2
  exit 1
  ;;
esac
