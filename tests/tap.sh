# tests/tap.sh -- the TAP helpers of the shell tests (sourced: . tap.sh).
#
#   ok STATUS NAME        "ok N - NAME" when STATUS is 0, else "not ok"
#   skip NAME WHY         "ok N - NAME # SKIP WHY"
#   diag [FILE...]        FILE (or stdin) as "# " comment lines
#   tap_tmpdir NAME       a temporary directory $tmp (removed on exit),
#                         made the working directory
#   expect STATUS NAME -- ARGS...
#                         runs $ISOCONT ARGS (stdout to out.txt, stderr to
#                         err.txt): passes when the exit status is STATUS and,
#                         for a non-zero STATUS, a message is on stderr
#   tap_done              the plan "1..N" last, and exit 1 if any failed
n=0
fail=0

ok () {   # ok STATUS NAME
  n=$((n + 1))
  if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fail=1; fi
}

skip () {   # skip NAME WHY
  n=$((n + 1))
  echo "ok $n - $1 # SKIP $2"
}

diag () {   # diag [FILE...]
  sed 's/^/# /' "$@"
}

tap_tmpdir () {   # tap_tmpdir NAME
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || exit 1
  trap 'rm -rf "$tmp"' EXIT
  cd "$tmp" || exit 1
}

expect () {   # expect STATUS NAME -- ARGS...
  want=$1; name=$2; shift 3
  "$ISOCONT" "$@" > out.txt 2> err.txt
  got=$?
  if [ "$got" -eq "$want" ] && { [ "$want" -eq 0 ] || [ -s err.txt ]; }; then
    ok 0 "$name (exit $got)"
  else
    ok 1 "$name (exit $got, want $want)"; diag err.txt
  fi
}

tap_done () {
  echo "1..$n"
  exit $fail
}
