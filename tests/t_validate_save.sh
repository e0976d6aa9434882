#!/bin/sh
# tests/t_validate_save.sh -- isocont validate --save-time DIR: the time
# histories written per frequency and sweep (names, header, rows, atomic
# files), checked against the harmonic balance validate reports: the first
# harmonic of the last saved period is A1_hbm of the same row, the history
# is periodic, and v is the derivative of q.  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_validate_save

mkdir sv
expect 0 "validate duffing --save-time sv" -- validate duffing \
  --set zeta=0.05 --set F=0.1 --harmonics 7 --omega 0.8,1.4 --csv v.csv \
  --save-time sv --save-periods 3
for f in up_001_Omega0.8 up_002_Omega1.4 down_002_Omega1.4 down_001_Omega0.8
do
  [ -s "sv/$f.csv" ]; ok $? "sv/$f.csv written"
done
[ "$(ls -A sv | wc -l)" -eq 4 ]; ok $? "only the 4 histories in sv (no temporaries)"
[ "$(head -1 sv/up_001_Omega0.8.csv)" = "t,theta,q,v" ]
ok $? "header t,theta,q,v"
[ "$(wc -l < sv/up_001_Omega0.8.csv)" -eq $((3 * 256 + 2)) ]
ok $? "3 periods of 256 samples, both ends"

# every history against its row of v.csv (sweep, Omega, A1_hbm)
for f in up_001_Omega0.8 up_002_Omega1.4 down_002_Omega1.4 down_001_Omega0.8
do
  sw=${f%%_*}; w=${f##*Omega}
  a1=$(awk -F, -v s="$sw" -v w="$w" '$1 == s && $2 + 0 == w + 0 { print $3 }' v.csv)
  awk -F, -v a1="$a1" -v w="$w" '
    NR == 1 { next }
    { j = NR - 2; t[j] = $1; th[j] = $2; q[j] = $3; v[j] = $4; n = j }
    END {
      N = 256; s = n - N; c = 0; d = 0
      for (j = s; j < n; j++) { c += q[j] * cos(th[j]); d += q[j] * sin(th[j]) }
      A = 2 / N * sqrt(c * c + d * d)
      if (a1 == "" || (A - a1) / a1 > 1e-6 || (a1 - A) / a1 > 1e-6) {
        print "# A1 of the last period " A ", HBM " a1; exit 1 }
      if ((q[n] - q[s]) > 1e-7 || (q[s] - q[n]) > 1e-7) {
        print "# not periodic: " q[s] " " q[n]; exit 1 }
      if ((t[n] - 3 * 2 * 3.141592653589793 / w) ^ 2 > 1e-18) {
        print "# t ends at " t[n]; exit 1 }
      vmax = 0; e = 0
      for (j = 1; j < n; j++) {
        dq = (q[j + 1] - q[j - 1]) / (t[j + 1] - t[j - 1])
        if ((dq - v[j]) ^ 2 > e) e = (dq - v[j]) ^ 2
        if (v[j] ^ 2 > vmax) vmax = v[j] ^ 2 }
      if (e > 1e-6 * vmax) { print "# v is not dq/dt: " e " " vmax; exit 1 }
    }' "sv/$f.csv" > chk.txt
  ok $? "$f: last period = HBM A1 to 1e-6, periodic, v = dq/dt"
  diag chk.txt
done

# wrong input: no such directory, a hysteretic model
expect 1 "--save-time into a missing directory" -- validate duffing \
  --omega 1 --save-time nosuch
grep -q "nosuch" err.txt && grep -q "does not exist" err.txt
ok $? "the message names the missing directory"
[ ! -e nosuch ]; ok $? "no directory created"
expect 1 "--save-time with a hysteretic model" -- validate friction1 \
  --omega 1 --save-time sv
grep -q "save-time" err.txt; ok $? "the message names --save-time"
expect 1 "--save-periods 0" -- validate duffing --omega 1 --save-time sv \
  --save-periods 0
tap_done
