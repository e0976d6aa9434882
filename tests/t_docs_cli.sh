#!/bin/sh
# tests/t_docs_cli.sh -- the docs agree with the tool: the man page has no
# typos in its Greek and exit codes, --csv - writes to stdout as
# documented, report takes a system file and adds no Duffing run nobody
# asked for, and the progress of long runs shows done / total and the time
# left (forced on with ISOCONT_PROGRESS=1).  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_docs_cli
MAN=$SRC/doc/isocont.1

! grep -q 'enttime' "$MAN"; ok $? "man: no 'frequency-ttime'"
! grep -q '\\(\*Z\\(ha' "$MAN" && ! grep -q '\\(\*g))' "$MAN"
ok $? "man: no '(Z^, chi) or (delta, gamma))'"
! grep -q '\\(\*g(U)' "$MAN"; ok $? "man: the loss factor is eta(U), not gamma(U)"
grep -q '\\(\*y(U)' "$MAN"; ok $? "man: eta(U) spelt \\(*y"
grep -q '^\.B 130$' "$MAN" && grep -q '^\.B 143$' "$MAN"
ok $? "man: exit codes 130 and 143 listed"
grep -q 'csv \\-$' "$MAN" || grep -q 'B \\-\\-csv \\-' "$MAN"
ok $? "man: --csv - documented"
if command -v man > /dev/null 2>&1; then
  MANWIDTH=200 man -l "$MAN" 2> /dev/null > man.txt
  ! grep -q -e 'ttime' -e 'Ζ' -e 'χ) or' -e 'γ(U)' man.txt; ok $? "man page renders without the typos"
else
  skip "man page renders without the typos" "man not installed"
fi
grep -q '`--csv -`\|--csv FILE|-' "$SRC/README.md"; ok $? "README documents --csv -"

"$ISOCONT" frf duffing --harmonics 1 --csv - --quiet > out.csv 2> err.txt
[ "$(head -n 1 out.csv)" = "Omega,A1,phase_deg,xmax,stable,event" ]
ok $? "--csv - writes the CSV to stdout"

# report: a system file, and no Duffing run with only --mount
"$ISOCONT" report system --model "$SRC/examples/systems/two_mass_cubic.json" \
  --harmonics 3 --out rs > out.txt 2> err.txt
ok $? "report system --model FILE exits 0"
grep -q '<pre class="cmd">isocont frf system --model [^ ]*two_mass_cubic.json' rs/index.html
ok $? "report system: the frequency response of the file"
! grep -q 'isocont frf duffing\|isocont models duffing' rs/index.html
ok $? "report system: no Duffing run"
grep -q "xlabel 'excitation frequency ω (rad/s)'" rs/index.html && grep -q "|x2|" rs/index.html
ok $? "report system: the plot names the output and rad/s"
"$ISOCONT" report --out rm --mount "$SRC/examples/mount/thesis_table2.json" > out.txt 2> err.txt
ok $? "report --mount FILE exits 0"
! grep -q 'isocont frf' rm/index.html; ok $? "report --mount: no frequency response nobody asked for"
"$ISOCONT" report system --out rx > out.txt 2> err.txt; [ $? -eq 1 ] && grep -q 'needs --model' err.txt
ok $? "report system without --model: a usage error naming --model"
"$ISOCONT" report --out rq --harmonics 1 qzs > out.txt 2> err.txt
grep -q '<pre class="cmd">isocont frf qzs --harmonics 1 --stability hill' rq/index.html \
  && ! grep -q 'isocont frf qzs.*--range' rq/index.html
ok $? "report MODEL: the model's own default range (no --range passed)"

# progress, forced on: done / total and the time left
ISOCONT_PROGRESS=1 "$ISOCONT" frf qzs --harmonics 3 --csv /dev/null > /dev/null 2> err.txt
grep -q -E '^  frf: [0-9.e+-]+ / [0-9.e+-]+ of the Omega range \([0-9]+ %\), [0-9]+ points, .* s elapsed, (about [0-9]+ s left|time left unknown)$' err.txt
r=$?; [ $r -eq 0 ] || diag err.txt
ok $r "frf progress: Omega range covered / whole range, time left"
ISOCONT_PROGRESS=1 "$ISOCONT" sweep qzs --param Zhat=0.02:0.03:3 --harmonics 1 > /dev/null 2> err.txt
grep -q -E '^  sweep: 3 / 3 cells \(100 %\), .* s elapsed, about 0 s left$' err.txt
r=$?; [ $r -eq 0 ] || diag err.txt
ok $r "sweep progress: cells done / total, time left"
ISOCONT_PROGRESS=1 "$ISOCONT" optimise friction2 --preset table3-6 --vars Fs:1:40 \
  --objective peak --harmonics 1 --maxeval 4 > /dev/null 2> err.txt
grep -q -E '^  optimise: 1 / 4 evaluations \(at most\) \(25 %\), .* s elapsed, about [0-9]+ s left$' err.txt
r=$?; [ $r -eq 0 ] || diag err.txt
ok $r "optimise progress: evaluations done / at most, time left"
"$ISOCONT" frf qzs --harmonics 3 --csv /dev/null --quiet > /dev/null 2> err.txt
! grep -q 'elapsed' err.txt; ok $? "no progress with --quiet or without a terminal"
tap_done
