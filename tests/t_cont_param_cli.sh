#!/bin/sh
# tests/t_cont_param_cli.sh -- isocont cont: the Duffing S-curve in F at
# Omega = 1.5 (two folds in the summary, CSV and JSON with param, Omega,
# A1), the same folds from the system-file form of the model
# (examples/systems/duffing.json, zeta = 0.01) as from the built-in one,
# --multipliers (columns, the critical multiplier +1 at each fold), and
# wrong input refused with a message.  TAP; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_cont_param_cli

expect 0 "cont duffing in F" -- cont duffing --set zeta=0.05 --param F \
  --range 0.01:0.8 --omega 1.5 --harmonics 1 --csv c.csv --json c.json \
  --multipliers
[ "$(grep -c '^  fold at F = ' out.txt)" -eq 2 ]; ok $? "two folds in F in the summary"
head -n 1 c.csv | grep -q '^param,Omega,A1,phase_deg,xmax,stable,event,mu1_re,mu1_im,mu2_re,mu2_im$'
ok $? "CSV header with the param column and the multipliers"
grep -q '"param": "F"' c.json; ok $? "JSON param F"
python3 - c.json <<'PY' 2>/dev/null
import json, sys
d = json.load(open(sys.argv[1]))
f = d["folds"]
assert len(f) == 2 and all(set(("param", "Omega", "A1")) <= set(x) for x in f)
# H = 1 closed form of the folds (t_cont_param.c): F = 0.631219817, 0.193297729
assert abs(f[0]["param"] - 0.631219817) < 1e-7 and abs(f[1]["param"] - 0.193297729) < 1e-7
assert all(abs(x["critical_multiplier"]["re"] - 1) < 1e-6 for x in f)
assert all("multipliers" in p and p["Omega"] == 1.5 for p in d["points"])
PY
st=$?
if command -v python3 > /dev/null; then ok $st "JSON folds {param, Omega, A1} at the closed form, critical multiplier +1"
else skip "JSON folds" "no python3"; fi

expect 0 "cont built-in duffing zeta 0.01" -- cont duffing --set zeta=0.01 \
  --param F --range 0.01:0.8 --omega 1.5 --quiet --json b.json
expect 0 "cont system duffing.json" -- cont system --model "$EX/duffing.json" \
  --param F --range 0.01:0.8 --omega 1.5 --quiet --json s.json
python3 - b.json s.json <<'PY' 2>/dev/null
import json, sys
b = json.load(open(sys.argv[1]))["folds"]; s = json.load(open(sys.argv[2]))["folds"]
assert len(b) == 2 and len(s) == 2
assert all(abs(x["param"] - y["param"]) < 1e-8 and abs(x["A1"] - y["A1"]) < 1e-8 for x, y in zip(b, s))
PY
st=$?
if command -v python3 > /dev/null; then ok $st "system file and built-in model: the same folds"
else skip "same folds" "no python3"; fi

expect 1 "unknown parameter refused" -- cont duffing --param Fx --range 0:1 --omega 1
grep -q "no parameter 'Fx'" err.txt; ok $? "the message names it"
expect 1 "Omega and Hz together refused" -- cont duffing --param F --range 0:1 --omega 1 --hz 1
expect 1 "a reversed range refused" -- cont duffing --param F --range 1:0 --omega 1
expect 1 "a missing frequency refused" -- cont duffing --param F --range 0.1:1
expect 1 "an option refused" -- cont qzs --param taylor --range 1:3 --omega 1
tap_done
