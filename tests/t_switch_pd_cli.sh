#!/bin/sh
# tests/t_switch_pd_cli.sh -- branch switching as a user types it
# (doc/methods.md, "Period-N orbits and branch switching"): frf --switch pd
# on the QZS isolator with a load deviation writes the period-2 branch
# between its two period doublings (Omega 1.3337 .. 1.7546) into the JSON
# "branches" and the plot script; --switch bp on the Duffing oscillator
# gives the asymmetric branch (mean +-0.18); --subharmonic 3 on the QZS
# isolator continues the 1/3 subharmonic the attractor scan finds; wrong
# values are refused with a message.  The numbers are checked against
# time integration in t_switch_pd, t_switch_bp and t_attractors.  TAP.
# Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_switch_pd_cli
Q="qzs --set delta=2 --set gamma=1 --set xi=0.015"

expect 0 "frf --switch pd" -- frf $Q --set Zhat=0.035 --set w_hat=1.1 \
  --harmonics 5 --range 1.2:2.2 --switch pd --json pd.json --plot pd.svg
grep -q '"kind": "period-2"' pd.json && grep -q '"type": "PD"' pd.json
ok $? "JSON: a period-2 branch from a PD"
grep -q '"A_sub": 2[01]\.' pd.json && grep -q '"Omega": 1\.3336' pd.json
ok $? "JSON: its Omega/2 part reaches 20 Zhat, it turns at Omega 1.3336"
grep -q 'period-2 branch from the PD at Omega = 1.68687' out.txt
ok $? "summary: the branch and where it started"; diag out.txt
grep -q 'bstable0' pd.gp && grep -q 'period-2: Ω/2 component' pd.gp
ok $? "plot: the branch in its own colour and legend"
expect 0 "frf without --switch has no branches" -- frf $Q --set Zhat=0.035 \
  --set w_hat=1.1 --harmonics 5 --range 1.2:2.2 --json no.json
! grep -q '"branches"' no.json
ok $? "JSON: no branches key without --switch"

expect 0 "frf duffing --switch bp" -- frf duffing --set zeta=0.01 \
  --set F=1.5 --harmonics 9 --range 0.5:1.2 --switch bp --json bp.json
grep -q '"kind": "bp"' bp.json && grep -q '"mean": -0\.18' bp.json
ok $? "JSON: the asymmetric branch, mean -0.18"

expect 0 "frf --subharmonic 3" -- frf $Q --set Zhat=0.045 --range 0.3:2 \
  --subharmonic 3 --json s3.json
grep -q '"kind": "period-N"' s3.json && grep -q '"N": 3' s3.json \
  && grep -q '"type": "attractor"' s3.json
ok $? "JSON: a period-3 branch from an attractor"

expect 0 "frf --all-branches" -- frf $Q --set Zhat=0.045 --range 0.2:2 \
  --all-branches --json all.json
if command -v python3 > /dev/null 2>&1; then
python3 - all.json <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))["branches"]
n = sorted(x["N"] for x in b)
ok = n == [1, 3] and all(x["from"]["type"] == "attractor" for x in b)
# the detached T-periodic branch lies far above the traced one
ok = ok and max(p["A1"] for x in b if x["N"] == 1 for p in x["points"]) > 20
sys.exit(0 if ok else 1)
PY
ok $? "JSON: the detached T-periodic branch and the 1/3 subharmonic"
else
  skip "JSON: the detached T-periodic branch and the 1/3 subharmonic" \
    "python3 not found"
fi

expect 1 "--switch bogus is refused" -- frf duffing --switch bogus
grep -q "switch: 'pd', 'bp' or 'all', not 'bogus'" err.txt
ok $? "the message names the value"
expect 1 "--subharmonic 1 is refused" -- frf duffing --subharmonic 1
grep -q "subharmonic N needs 2 <= N <= 8" err.txt
ok $? "the message gives the bounds"
expect 0 "--switch pd on rubber (frequency-domain law)" -- frf rubber \
  --switch pd --quiet
tap_done
