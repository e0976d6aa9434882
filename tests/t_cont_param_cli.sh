#!/bin/sh
# tests/t_cont_param_cli.sh -- isocont cont: the Duffing S-curve in F at
# Omega = 1.5 (two folds in the summary, CSV and JSON with param, Omega,
# A1), the same folds from the system-file form of the model
# (examples/systems/duffing.json, zeta = 0.01) as from the built-in one,
# --multipliers (columns, the critical multiplier +1 at each fold), and
# wrong input refused with a message; frf --multipliers, backbone and orbit
# on the command line.  TAP; $ISOCONT overrides the binary.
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

# frf --multipliers: mu1 mu2 = exp(-2 zeta T) at every point (Liouville,
# one damped DOF), the critical multiplier of a fold is +1
expect 0 "frf --multipliers" -- frf duffing --multipliers --quiet --csv m.csv --json m.json
python3 - m.csv m.json <<'PY' 2>/dev/null
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) > 20
for r in rows:
    w = float(r["Omega"]); re1, im1 = float(r["mu1_re"]), float(r["mu1_im"])
    re2, im2 = float(r["mu2_re"]), float(r["mu2_im"])
    pr, pi = re1 * re2 - im1 * im2, re1 * im2 + im1 * re2
    assert abs(pr - math.exp(-2 * 0.01 * 2 * math.pi / w)) < 1e-6 and abs(pi) < 1e-6
d = json.load(open(sys.argv[2]))
assert len(d["multipliers"]) == d["points"] and len(d["folds"]) == 2
assert all(abs(f["critical_multiplier"]["re"] - 1) < 1e-6 for f in d["folds"])
PY
st=$?
if command -v python3 > /dev/null; then ok $st "frf multipliers: product exp(-2 zeta T), +1 at the folds"
else skip "frf multipliers" "no python3"; fi

# backbone and orbit on the command line
expect 0 "backbone duffing" -- backbone duffing --set zeta=0 --range 0.01:1.5 --json bb.json --csv bb.csv
grep -q '"damping_ratio"' bb.json; ok $? "backbone JSON points with damping_ratio"
head -n 1 bb.csv | grep -q '^Omega,amplitude,A1,xmax,xi,damping_ratio$'; ok $? "backbone CSV header"
expect 1 "backbone of a system file needs --range" -- backbone system --model "$EX/duffing.json"
expect 1 "backbone --mode beyond the DOFs refused" -- backbone duffing --mode 2
expect 0 "orbit duffing, three solutions" -- orbit duffing --set zeta=0.05 --set F=0.3 --omega 1.5 --csv o.csv --json o.json
grep -q '^duffing: 3 periodic solutions' out.txt; ok $? "orbit: three solutions in the summary"
head -n 1 o.csv | grep -q '^solution,theta,t,q,v,f$'; ok $? "orbit CSV header"
expect 0 "orbit --branch upper" -- orbit duffing --set zeta=0.05 --set F=0.3 --omega 1.5 --branch upper --json u.json --quiet
[ "$(grep -c '"index"' u.json)" -eq 1 ]; ok $? "orbit --branch upper: one solution written"
expect 1 "orbit without --omega refused" -- orbit duffing
expect 1 "orbit --branch bad refused" -- orbit duffing --omega 1 --branch middle

expect 1 "unknown parameter refused" -- cont duffing --param Fx --range 0:1 --omega 1
grep -q "no parameter 'Fx'" err.txt; ok $? "the message names it"
expect 1 "Omega and Hz together refused" -- cont duffing --param F --range 0:1 --omega 1 --hz 1
expect 1 "a reversed range refused" -- cont duffing --param F --range 1:0 --omega 1
expect 1 "a missing frequency refused" -- cont duffing --param F --range 0.1:1
expect 1 "an option refused" -- cont qzs --param taylor --range 1:3 --omega 1
tap_done
