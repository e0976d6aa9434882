#!/bin/sh
# tests/t_strict_streams.sh -- output streams are honest: an output path
# naming an open descriptor (/dev/stdout, /dev/stderr, /proc/self/fd/N,
# a link to one; an image linked there) is written in place through it,
# so "--csv /dev/stdout >> log" appends to log and keeps its earlier
# content; a FIFO is written in place; a write error on stdout (/dev/full) exits 3 with a message in
# every command that writes there.  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_strict_streams

for dev in /dev/stdout /proc/self/fd/1 /dev/fd/1; do
  if [ ! -e "$dev" ]; then skip "--csv $dev >> log" "no $dev"; continue; fi
  echo "EARLIER LINE" > log
  "$ISOCONT" frf duffing --quiet --csv "$dev" >> log
  st=$?
  [ "$st" -eq 0 ] && [ "$(head -n 1 log)" = "EARLIER LINE" ] \
    && sed -n 2p log | grep -q '^Omega,A1' && [ "$(wc -l < log)" -gt 10 ]
  ok $? "frf --csv $dev >> log keeps the earlier content and appends (exit $st)"
done
# stderr, and a symbolic link to /dev/stdout
if [ -e /dev/stderr ]; then
  echo "EARLIER LINE" > elog
  "$ISOCONT" frf duffing --quiet --csv /dev/stderr 2>> elog
  [ "$(head -n 1 elog)" = "EARLIER LINE" ] && grep -q '^Omega,A1' elog
  ok $? "frf --csv /dev/stderr 2>> elog keeps the earlier content"
  ln -s /dev/stdout out.link
  echo "EARLIER LINE" > log
  "$ISOCONT" frf duffing --quiet --csv out.link >> log
  [ "$(head -n 1 log)" = "EARLIER LINE" ] && grep -q '^Omega,A1' log \
    && [ -L out.link ]
  ok $? "a symbolic link to /dev/stdout is written through, not replaced"
else
  skip "frf --csv /dev/stderr" "no /dev/stderr"
  skip "a link to /dev/stdout" "no /dev/stderr"
fi
# stdout redirected with > (no append): the CSV follows what came before
if [ -e /dev/stdout ]; then
  { echo "EARLIER LINE"; "$ISOCONT" frf duffing --quiet --csv /dev/stdout \
      --json /dev/stdout; } > log
  [ "$(head -n 1 log)" = "EARLIER LINE" ] && grep -q '^Omega,A1' log \
    && grep -q '"points"' log
  ok $? "CSV and JSON both on /dev/stdout (> log): both kept, after the earlier line"
else
  skip "CSV and JSON on /dev/stdout" "no /dev/stdout"
fi
# a FIFO is written in place
if mkfifo fifo 2> /dev/null; then
  cat fifo > fifo.out &
  "$ISOCONT" frf duffing --quiet --csv fifo
  st=$?
  wait
  [ "$st" -eq 0 ] && [ -p fifo ] && grep -q '^Omega,A1' fifo.out
  ok $? "a FIFO is written in place (exit $st)"
else
  skip "a FIFO" "mkfifo failed"
fi
# an image whose name links to /dev/stdout: rendered aside and copied in
# place (the link is kept, the log keeps its content)
if [ -e /dev/stdout ] && command -v gnuplot > /dev/null 2>&1; then
  ln -s /dev/stdout img.png
  echo "EARLIER LINE" > log
  "$ISOCONT" frf duffing --quiet --csv c.csv --plot img.png >> log
  st=$?
  [ "$st" -eq 0 ] && [ -L img.png ] && [ "$(head -n 1 log)" = "EARLIER LINE" ] \
    && sed -n 2p log | grep -q PNG
  ok $? "--plot LINK-TO-/dev/stdout >> log: the PNG is appended, the link kept (exit $st)"
else
  skip "--plot through /dev/stdout" "no gnuplot or /dev/stdout"
fi
# the file a path resolves to is still replaced atomically for regular files
echo "OLD" > plain.csv
"$ISOCONT" frf duffing --quiet --csv plain.csv
! grep -q OLD plain.csv && grep -q '^Omega,A1' plain.csv
ok $? "a regular file is still replaced (atomic rename)"

# write errors on stdout: exit 3 with a message
if [ -w /dev/full ]; then
  for cmd in "models" "models duffing" "--help" "mount modal --model $SRC/examples/mount/thesis_table2.json" \
             "frf duffing --quiet --csv -" "identify --help"; do
    # shellcheck disable=SC2086
    "$ISOCONT" $cmd > /dev/full 2> err.txt
    st=$?
    [ "$st" -eq 3 ] && grep -q "error writing to stdout" err.txt
    ok $? "isocont $cmd > /dev/full: exit 3 with a message (exit $st)"
    [ "$(grep -c 'error writing' err.txt)" -eq 1 ]
    ok $? "isocont $cmd > /dev/full: the error is reported once"
  done
  "$ISOCONT" models > /dev/null
  ok $? "isocont models > /dev/null: exit 0"
else
  skip "stdout write errors" "no /dev/full"
fi
tap_done
