#!/bin/sh
# tests/t_ranges.sh -- ranges that contain the answer (doc/methods.md, "Ranges"
# and "Peaks, stable peaks and range ends"), the commands run as a user
# would:
#   - frf qzs: the default range holds the resonance (T_a 1.17 at Omega
#     0.033, located); over 0.05:5 the largest value is on the range end:
#     JSON peak exact false, at_range_end true, a warning on stderr;
#   - frf duffing --harmonics 1 --set F=0.3 --range auto: the range is
#     extended (JSON range_auto) and the peak equals the single-harmonic
#     closed form; the same per cell of sweep --range auto;
#   - sweep friction2 --preset table3-6 --set Z=0.002 --param Fs=2:10:9:
#     the model's range; no row on a range end, the optimum Fs inside, the
#     Fs = 6 row equals frf at Fs = 6; with --range 0.5:3 the rows say
#     at_range_end;
#   - the nonlinear mount: peak (unstable) and peak_stable (the fold where
#     the stable upper branch ends; no stable CSV point above it);
#   - --range 0:3 refused (W0 > 0) by frf, sweep, optimise, folds --omega,
#     taylor-map, as --help says;
#   - a 6-DOF chain whose unstable run turns back in Omega: every unstable
#     CSV point lies in an interval of the JSON and of the summary.
# TAP.  Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
MOUNT=${MOUNT_EXAMPLES:-$here/../examples/mount}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_ranges
if ! command -v python3 > /dev/null 2>&1; then
  skip "ranges" "python3 not found"
  tap_done
fi
# py NAME SCRIPT ARGS...: a python3 check, exit status 0 = pass
py () {
  name=$1; shift
  python3 - "$@" > py.txt 2>&1
  st=$?
  ok $st "$name: $(tail -n 1 py.txt)"
  [ $st -eq 0 ] || diag py.txt
}

# ---- case 1: qzs -----------------------------------------------------------
expect 0 "frf qzs" -- frf qzs --json q.json
grep -q '^  peak T_a = 1.17[0-9]* at Omega = 0.03[0-9]* (stable)$' out.txt
ok $? "frf qzs: peak T_a 1.17 at Omega 0.033, located ($(grep peak out.txt))"
expect 0 "frf qzs --range 0.05:5" -- frf qzs --range 0.05:5 --json q5.json
grep -q 'warning: the largest T_a .* lies at the range end' err.txt
ok $? "range-end maximum: warning on stderr"
grep -q 'grid maximum, at the range end' out.txt
ok $? "range-end maximum: said in the summary"
py "range-end maximum in the JSON" q5.json q.json <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["peak"]; b = json.load(open(sys.argv[2]))["peak"]
assert a["exact"] is False and a["at_range_end"] is True and a["Omega"] == 0.05, a
assert b["exact"] is True and b["at_range_end"] is False, b
print("0.05:5 exact false, at_range_end true; 0.01:5 exact")
PY

# ---- --range auto ----------------------------------------------------------
expect 0 "frf duffing --harmonics 1 --set F=0.3 --range auto" -- \
  frf duffing --harmonics 1 --set F=0.3 --range auto --json d.json
py "range auto: extended, contained, peak = closed form" d.json <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1])); ra = j["range_auto"]; pk = j["peak"]
z, F, b = 0.01, 0.3, 1.0
qa, qb, qc = 3*b*z*z, 4*z*z*(1 - z*z), -F*F
s = (-qb + math.sqrt(qb*qb - 4*qa*qc)) / (2*qa)
A, W = math.sqrt(s), math.sqrt(1 + 0.75*b*s - 2*z*z)
assert ra["extended"] and ra["contained"] and ra["used"] == [0.5, 6.0], ra
assert j["range"] == [0.5, 6.0], j["range"]
assert pk["exact"] and abs(pk["A1"] - A) < 1e-7 and abs(pk["Omega"] - W) < 1e-7, (pk, A, W)
print("range %s, peak %.9g at %.9g (closed form %.9g at %.9g)" % (ra["used"], pk["A1"], pk["Omega"], A, W))
PY

expect 0 "sweep duffing --harmonics 1 --param F=0.1,0.3 --range auto" -- \
  sweep duffing --harmonics 1 --param F=0.1,0.3 --range auto --json sa.json
py "sweep --range auto: per cell, F = 0.3 extended, peak = closed form" sa.json <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1])); c = j["cells"]
z, F = 0.01, 0.3
qa, qb, qc = 3*z*z, 4*z*z*(1 - z*z), -F*F
A = math.sqrt((-qb + math.sqrt(qb*qb - 4*qa*qc)) / (2*qa))
assert j["range_auto"] is True and c[0]["range"] == [0.5, 3.0] and c[1]["range"] == [0.5, 6.0], c
assert c[1]["located"] and not c[1]["at_range_end"] and abs(c[1]["Tmax"] - A) < 1e-7, (c[1], A)
print("F 0.3: range %s, Tmax %.9g (closed form %.9g)" % (c[1]["range"], c[1]["Tmax"], A))
PY

# ---- case 2: sweep uses the model's range -----------------------------------
expect 0 "sweep friction2 --preset table3-6 --set Z=0.002 --param Fs=2:10:9" -- \
  sweep friction2 --preset table3-6 --set Z=0.002 --param Fs=2:10:9 --json s.json
expect 0 "frf friction2 at Fs = 6" -- \
  frf friction2 --preset table3-6 --set Z=0.002 --set Fs=6 --json f6.json
py "sweep: model's range, no row on a range end, optimum inside" s.json f6.json <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); f6 = json.load(open(sys.argv[2]))["peak"]
c = j["cells"]
assert j["range"] == [0.1, 1.5], j["range"]
assert all(x["located"] and not x["at_range_end"] and x["Omega"] > 0.3 for x in c), c
t = [x["Tmax"] for x in c]; k = t.index(min(t))
assert 0 < k < len(t) - 1, t
r6 = [x for x in c if x["values"]["Fs"] == 6][0]
assert abs(r6["Tmax"] - f6["A1"]) < 1e-8 and abs(r6["Omega"] - f6["Omega"]) < 1e-8, (r6, f6)
print("Tmax min %.6g at Fs = %g; Fs 6 row = frf (%.9g)" % (t[k], c[k]["values"]["Fs"], f6["A1"]))
PY
expect 0 "sweep friction2 --range 0.5:3 (the resonance below it)" -- \
  sweep friction2 --preset table3-6 --set Z=0.002 --param Fs=2,10 --range 0.5:3 \
  --json s5.json --csv s5.csv
py "sweep: rows on a range end say so (JSON, CSV)" s5.json s5.csv <<'PY'
import csv, json, sys
c = json.load(open(sys.argv[1]))["cells"]; rows = list(csv.DictReader(open(sys.argv[2])))
assert all(x["at_range_end"] and x["Omega"] == 0.5 and not x["located"] for x in c), c
assert all(r["at_range_end"] == "1" for r in rows), rows
print("%d rows at_range_end" % len(rows))
PY
grep -q 'at range end' out.txt
ok $? "sweep table: 'at range end' on the rows"
$ISOCONT sweep --help | grep -q "default: the model's range"
ok $? "sweep --help: default: the model's range"

# ---- case 6: peak and peak_stable on the nonlinear mount --------------------
expect 0 "frf system thesis_nonlinear.json --range 40:70" -- \
  frf system --model "$MOUNT/thesis_nonlinear.json" --harmonics 5 --range 40:70 \
  --json m.json --csv m.csv
grep -q '^  stable peak T_a = 8.78[0-9]* at Omega = 55.4[0-9]* (where a stable part ends: fold)$' out.txt
ok $? "mount: the summary gives the stable peak ($(grep 'stable peak' out.txt))"
py "mount: peak unstable, peak_stable at the fold, no stable point above" m.json m.csv <<'PY'
import csv, json, sys
j = json.load(open(sys.argv[1])); rows = list(csv.DictReader(open(sys.argv[2])))
pk, ps = j["peak"], j["peak_stable"]
assert pk["stable"] is False and ps["stable"] is True and ps["A1"] < pk["A1"], (pk, ps)
assert ps["where"] == "fold" and ps["exact"], ps
assert any(abs(f["Omega"] - ps["Omega"]) < 1e-9 and abs(f["A1"] - ps["A1"]) < 1e-9 for f in j["folds"]), ps
top = max(float(r["A1"]) for r in rows if r["stable"] == "1")
assert top <= ps["A1"] * (1 + 1e-11), (top, ps)
print("peak %.7g (unstable), stable peak %.7g at the fold %.7g" % (pk["A1"], ps["A1"], ps["Omega"]))
PY

# ---- case 7: Omega ranges start above 0 -------------------------------------
for c in "frf qzs" "sweep duffing --param F=0.1" "optimise friction2 --vars Fs:1:40 --objective peak" "taylor-map"; do
  # shellcheck disable=SC2086
  expect 1 "$c --range 0:3 refused" -- $c --range 0:3
  grep -q 'Omega range must start above 0 (W0 > 0' err.txt
  ok $? "$c --range 0:3: the message says W0 > 0"
done
expect 1 "folds --omega 0:3 refused" -- folds duffing --param F --range 0.01:0.2 --omega 0:3
grep -q 'W0 > 0' err.txt
ok $? "folds --omega 0:3: the message says W0 > 0"
$ISOCONT frf --help | grep -q '0 < W0 < W1'
ok $? "frf --help: 0 < W0 < W1"

# ---- the unstable intervals match the CSV -----------------------------------
cat > chain6.json <<'JSON'
{"description": "6-mass chain, cubic couplings (its upper branch loses stability at a NS point)",
 "dofs": ["x1", "x2", "x3", "x4", "x5", "x6"],
 "M": [[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 1.0]],
 "C": [[0.04, -0.02, 0.0, 0.0, 0.0, 0.0], [-0.02, 0.04, -0.02, 0.0, 0.0, 0.0], [0.0, -0.02, 0.04, -0.02, 0.0, 0.0], [0.0, 0.0, -0.02, 0.04, -0.02, 0.0], [0.0, 0.0, 0.0, -0.02, 0.04, -0.02], [0.0, 0.0, 0.0, 0.0, -0.02, 0.02]],
 "K": [[2.0, -1.0, 0.0, 0.0, 0.0, 0.0], [-1.0, 2.0, -1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 2.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 2.0, -1.0, 0.0], [0.0, 0.0, 0.0, -1.0, 2.0, -1.0], [0.0, 0.0, 0.0, 0.0, -1.0, 1.0]],
 "elements": [{"type": "polynomial_spring", "name": "c0", "between": ["x1", "x2"], "coefficients": {"3": 0.5}}, {"type": "polynomial_spring", "name": "c1", "between": ["x2", "x3"], "coefficients": {"3": 0.5}}, {"type": "polynomial_spring", "name": "c2", "between": ["x3", "x4"], "coefficients": {"3": 0.5}}, {"type": "polynomial_spring", "name": "c3", "between": ["x4", "x5"], "coefficients": {"3": 0.5}}, {"type": "polynomial_spring", "name": "c4", "between": ["x5", "x6"], "coefficients": {"3": 0.5}}],
 "forcing": [{"dof": "x6", "amplitude": 0.02, "form": "cos"}], "output": "x6",
 "harmonics": "odd", "range": [0.05, 2.0]}
JSON
expect 0 "frf on a 6-DOF chain (NS on the upper branch)" -- \
  frf system --model chain6.json --harmonics 3 --json c.json --csv c.csv
grep '^  unstable for Omega in' out.txt > iv.txt
py "chain: every unstable CSV point inside an interval of the JSON and the summary" c.json c.csv iv.txt <<'PY'
import csv, json, re, sys
j = json.load(open(sys.argv[1])); rows = list(csv.DictReader(open(sys.argv[2])))
txt = [tuple(map(float, re.findall(r"[-0-9.e+]+", l)[-2:])) for l in open(sys.argv[3])]
iv = [tuple(x) for x in j["unstable"]]
assert len(txt) == len(iv) > 0, (txt, iv)
pts = [float(r["Omega"]) for r in rows if r["stable"] == "0"]
for ivs, name in ((iv, "JSON"), (txt, "summary")):
    out = [w for w in pts if not any(a <= w <= b for a, b in ivs)]
    assert not out, (name, len(out), out[:3], ivs)
print("%d unstable points in %d intervals" % (len(pts), len(iv)))
PY
tap_done
