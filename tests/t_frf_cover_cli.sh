#!/bin/sh
# tests/t_frf_cover_cli.sh -- isocont frf on curves one trace does not
# cover (Duffing, zeta = 0.01, H = 9: exit 0, the parts in the summary and
# the JSON) and the harmonic convergence check (the warning at F = 1.25
# with the H it recommends, none for the default run, --harmonics auto).
# TAP.  Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_frf_cover_cli

for F in 0.2 1.25 0.7 1.0; do
  expect 0 "frf duffing --harmonics 9 F=$F covers the range" -- frf duffing \
    --harmonics 9 --set zeta=0.01 --set F=$F --json c$F.json --csv c$F.csv
  grep -q '"covered": true' c$F.json; ok $? "F=$F: JSON covered true"
  grep -q '"status": "ok"' c$F.json; ok $? "F=$F: JSON status ok"
  grep -q '"segments": \[' c$F.json; ok $? "F=$F: JSON segments list"
  head -n 1 c$F.csv | grep -q ',segment$'; ok $? "F=$F: CSV segment column"
  grep -q '^  part 2: Omega' out.txt; ok $? "F=$F: summary lists the parts"
done
grep -q '"level_start": true' c0.7.json; ok $? "F=0.7: start by level continuation"
sed -n 2p c0.7.csv | grep -q '^0.5,0.6296'; ok $? "F=0.7: A1 = 0.630 at Omega = 0.5"
sed -n 2p c1.0.csv | grep -q '^0.5,0.7141'; ok $? "F=1.0: A1 = 0.714 at Omega = 0.5"
grep -q 'not converged' err.txt; [ $? -ne 0 ]; ok $? "F=1.0, H=9: no convergence warning (no superharmonic fold in 0.5..3)"

expect 0 "frf duffing H 9 F=1.25" -- frf duffing --harmonics 9 --set zeta=0.01 \
  --set F=1.25 --json h9.json
grep -q 'warning: H = 9 is not converged.*use --harmonics 19' err.txt
ok $? "F=1.25, H=9: warning recommends H = 19"
grep -A6 '"harmonic_convergence"' h9.json | grep -q '"ok": false'
ok $? "JSON harmonic_convergence ok false"
grep -A6 '"harmonic_convergence"' h9.json | grep -q '"recommended_H": 19'
ok $? "JSON recommended_H 19"

expect 0 "frf duffing H 9 F=1.0 over 0.3..3" -- frf duffing --harmonics 9 \
  --set zeta=0.01 --set F=1.0 --range 0.3:3
grep -q 'warning: H = 9 is not converged.*use --harmonics' err.txt
ok $? "F=1.0 with its superharmonic folds in the range: warning at H = 9"

expect 0 "default frf duffing" -- frf duffing --json d.json
[ ! -s err.txt ]; ok $? "default run: no warning on stderr"
grep -A6 '"harmonic_convergence"' d.json | grep -q '"ok": true'
ok $? "default run: JSON harmonic_convergence ok true"
grep -q '"covered": true' d.json; ok $? "default run: covered"

expect 0 "frf --harmonics auto at F=1.25" -- frf duffing --harmonics auto \
  --set zeta=0.01 --set F=1.25 --json auto.json
grep -q '"harmonics": 19' auto.json; ok $? "auto picks H = 19"
grep -q 'H chosen by --harmonics auto' out.txt; ok $? "auto is said in the summary"
! grep -q 'not converged' err.txt; ok $? "auto: no convergence warning"
expect 1 "--harmonics bogus" -- frf duffing --harmonics bogus
tap_done
