#!/bin/sh
# tests/t_units_cli.sh -- physical units in the frf outputs (doc/models.md,
# "Physical units in the output"): with physical settings the JSON peak has
# f_Hz = Omega sqrt(kv/m) / (2 pi), omega_rad_s and x_m = T_a Zhat a, the
# CSV ends with omega_rad_s,f_Hz,x_m after the unchanged columns, and
# dimensionless settings add nothing; frf --hz on a system file takes the
# range in Hz (the first point at 2 pi F0 rad/s).  TAP.  Runs from the
# build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_units_cli

# num FILE KEY: the first value of "KEY" after the "peak" object starts
num () {
  awk -v k="\"$2\":" '/^  "peak": \{/ { p = 1 } p && $1 == k { gsub(/[",]/, ""); print $2; exit }' "$1"
}

expect 0 "frf qzs --preset table3-1 --set Zhat=0.045" -- frf qzs \
  --preset table3-1 --set Zhat=0.045 --range 0.01:3 --harmonics 3 \
  --json q.json --csv q.csv --quiet
W=$(num q.json Omega); A=$(num q.json A1); F=$(num q.json f_Hz)
R=$(num q.json omega_rad_s); X=$(num q.json x_m)
awk -v w="$W" -v a="$A" -v f="$F" -v r="$R" -v x="$X" 'BEGIN {
  w0 = sqrt(20000 / 1); pi = atan2(0, -1);
  e1 = f / (w * w0 / (2 * pi)) - 1; e2 = r / (w * w0) - 1;
  e3 = x / (a * 0.045 * 0.08) - 1;
  if (e1 < 0) e1 = -e1; if (e2 < 0) e2 = -e2; if (e3 < 0) e3 = -e3;
  exit !(e1 < 1e-9 && e2 < 1e-9 && e3 < 1e-9) }'
ok $? "peak f_Hz $F = Omega sqrt(kv/m)/(2 pi), omega_rad_s $R, x_m $X = T_a Zhat a"
head -n 1 q.csv | grep -q '^Omega,A1,phase_deg,xmax,stable,event,omega_rad_s,f_Hz,x_m$'
ok $? "CSV: the unit columns after the unchanged ones"
expect 0 "frf qzs with dimensionless settings" -- frf qzs --set Zhat=0.045 \
  --range 0.01:3 --harmonics 1 --json d.json --csv d.csv --quiet
head -n 1 d.csv | grep -q '^Omega,A1,phase_deg,xmax,stable,event$' \
  && ! grep -q '"f_Hz"' d.json
ok $? "dimensionless settings: no unit columns or keys"
expect 0 "frf system --hz --range 5:40" -- frf system \
  --model "$EX/two_mass_jenkins_si.json" --hz --range 5:40 --harmonics 1 \
  --stability none --csv h.csv --quiet
first=$(sed -n 2p h.csv | cut -d, -f1); fhz=$(sed -n 2p h.csv | cut -d, -f8)
awk -v w="$first" -v f="$fhz" 'BEGIN { pi = atan2(0, -1); e = w / (2 * pi * 5) - 1; if (e < 0) e = -e; exit !(e < 1e-12 && f == 5) }'
ok $? "--hz: the range in Hz (first Omega $first rad/s, f_Hz $fhz)"
tap_done
