#!/bin/sh
# tests/t_refuse_wrong.sh -- inputs whose answers would be silently wrong are
# refused with a message naming the value (doc/errors.md, "isocont exit
# codes"), the commands run as a user would:
#   - sweep: every cell's values pass the model's own checks as --set does
#     (zeta = -0.01 refused by frf is refused by sweep too, also inside a
#     list, naming the value); a parameter swept twice (by its name or an
#     alias) is refused; valid lists still run;
#   - optimise: an optimum that violates a constraint exits 2 naming it;
#   - mount static: an acceleration whose force or deflection overflows
#     exits 1 (no -nan, no file); mount random: a PSD whose results
#     overflow exits 1 and writes no JSON with a key missing;
#   - taylor-map: xi <= 0 (undamped: unbounded resonance) refused;
#   - frf duffing --set beta=-1 (softening: the branch turns back and
#     leaves through the range start): no BP on the boundary point, no
#     point twice, the parts end at the range start, and at H = 1 every
#     point and the number of branches at Omega = 0.55 ... 2 agree with
#     the closed form A^2 ((1 - W^2 + 3/4 beta A^2)^2 + (2 zeta W)^2) = F^2;
#   - a quantity --set twice to different values (by its name or an
#     alias) warns; the same value twice, or a preset then --set, does not.
# TAP.  Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
MOUNT=${MOUNT_EXAMPLES:-$here/../examples/mount}
M=$MOUNT/thesis_table2.json
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_refuse_wrong
# has NAME STRING: err.txt contains STRING
has () {
  grep -F -e "$2" err.txt > /dev/null
  ok $? "$1: stderr names '$2'"
  grep -F -e "$2" err.txt > /dev/null || diag err.txt
}

expect 1 "frf refuses zeta = -0.01" -- frf duffing --set zeta=-0.01 --quiet
expect 1 "sweep refuses zeta = -0.01" -- sweep duffing --param zeta=-0.01 \
  --harmonics 1 --quiet --json s.json
has "sweep zeta = -0.01" "zeta = -0.01"
[ ! -e s.json ]; ok $? "sweep zeta = -0.01: no JSON written"
expect 1 "sweep refuses a list holding zeta = -0.01" -- sweep duffing \
  --param zeta=0.01,-0.01,0.02 --harmonics 1 --quiet
has "sweep list" "zeta = -0.01"
expect 1 "sweep refuses a negative value of a second parameter" -- sweep \
  duffing --param F=0.1,0.2 --param zeta=0.02:-0.02:3 --harmonics 1 --quiet
has "sweep range list" "zeta = -0.02"
expect 0 "sweep zeta = 0.01,0.02 runs" -- sweep duffing \
  --param zeta=0.01,0.02 --harmonics 1 --quiet --json ok.json
grep '"status": "ok"' ok.json > /dev/null; ok $? "sweep ok: JSON status ok"
expect 1 "sweep refuses --param zeta twice" -- sweep duffing \
  --param zeta=0.01 --param zeta=0.02 --harmonics 1 --quiet
has "--param twice" "--param zeta given twice"
expect 1 "sweep refuses zeta and its alias xi" -- sweep duffing \
  --param zeta=0.01 --param xi=0.02 --harmonics 1 --quiet
has "alias twice" "swept twice"

expect 2 "optimise: infeasible constraint exits 2" -- optimise duffing \
  --vars zeta:0.01:0.05 --objective peak --constraint 'peak<=0.001' \
  --maxeval 10 --harmonics 3 --json o.json
has "optimise infeasible" "peak<=0.001"
[ -s o.json ]; ok $? "optimise infeasible: the JSON is still written"
expect 0 "optimise: feasible constraint exits 0" -- optimise duffing \
  --vars zeta:0.01:0.05 --objective peak --constraint 'peak<=100' \
  --maxeval 10 --harmonics 3

expect 1 "mount static --accel 1e308 refused" -- mount static --model "$M" \
  --accel 1e308,0,0 --json st.json
has "mount static 1e308" "overflows"
[ ! -e st.json ]; ok $? "mount static 1e308: no JSON"
grep -i nan out.txt > /dev/null; [ $? -ne 0 ]; ok $? "mount static 1e308: no nan"
expect 0 "mount static --accel 1,0,0 runs" -- mount static --model "$M" \
  --accel 1,0,0

expect 1 "mount random 1e308 PSD refused" -- mount random --model "$M" \
  --psd 10:1e308,1000:1e308 --json r.json
has "mount random 1e308" "too large"
[ ! -e r.json ]; ok $? "mount random 1e308: no JSON with a key missing"
expect 0 "mount random 1e-3 PSD runs" -- mount random --model "$M" \
  --psd 10:1e-3,1000:1e-3 --json r.json
grep '"input_grms"' r.json > /dev/null; ok $? "mount random: input_grms key"

expect 1 "taylor-map --xi 0 refused" -- taylor-map --xi 0 --harmonics 1
has "taylor-map xi 0" "xi = 0"
expect 1 "taylor-map --xi -0.01 refused" -- taylor-map --xi 0.02,-0.01 \
  --harmonics 1
has "taylor-map xi < 0" "xi = -0.01"

expect 0 "frf duffing beta = -1 (softening)" -- frf duffing --set beta=-1 \
  --csv soft7.csv --json soft7.json
if command -v python3 > /dev/null 2>&1; then
  python3 - soft7.csv soft7.json > py.txt 2>&1 <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
d = json.load(open(sys.argv[2]))
pts = [(r["Omega"], r["A1"]) for r in rows]
bp = [r for r in rows if r["event"] == "BP"]
bj = [b for b in d["bifurcations"] if b.get("type") == "BP"]
ends = [s["end"] for s in d["segments"]]
print("%d points (%d distinct), %d BP rows, %d BP in the JSON, ends %s"
      % (len(pts), len(set(pts)), len(bp), len(bj), ends))
sys.exit(0 if len(set(pts)) == len(pts) and not bp and not bj
         and "range start" in ends else 1)
PY
  ok $? "softening H = 7: $(tail -n 1 py.txt)"
  "$ISOCONT" frf duffing --set beta=-1 --harmonics 1 --csv soft1.csv \
    > /dev/null 2> err.txt
  python3 - soft1.csv > py.txt 2>&1 <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
z, b, F = 0.01, -1.0, 0.1   # the defaults of duffing, beta set
def g(W, A):
    return A * A * ((1 - W * W + 0.75 * b * A * A) ** 2 + (2 * z * W) ** 2) - F * F
def roots(W):  # the amplitudes solving the H = 1 equation, A < 2/sqrt(3)
    out, N, Am = [], 20000, 1.15
    prev = g(W, 1e-9)
    for i in range(1, N + 1):
        A = Am * i / N
        v = g(W, A)
        if prev * v < 0:
            lo, hi = Am * (i - 1) / N, A
            for _ in range(60):
                m = 0.5 * (lo + hi)
                if g(W, lo) * g(W, m) <= 0:
                    hi = m
                else:
                    lo = m
            out.append(0.5 * (lo + hi))
        prev = v
    return out
worst = max(abs(g(float(r["Omega"]), float(r["A1"]))) / F ** 2 for r in rows)
pts = [(r["Omega"], r["A1"]) for r in rows]
ok = worst < 1e-6 and len(set(pts)) == len(pts)
ok = ok and not any(r["event"] == "BP" for r in rows)
for W in (0.55, 0.6, 0.7, 0.9, 1.2, 2.0):
    got = []
    for i in range(len(rows) - 1):
        if rows[i]["segment"] != rows[i + 1]["segment"]:
            continue
        w0, w1 = float(rows[i]["Omega"]), float(rows[i + 1]["Omega"])
        if (w0 - W) * (w1 - W) <= 0 and w0 != w1:
            a0, a1 = float(rows[i]["A1"]), float(rows[i + 1]["A1"])
            got.append(a0 + (a1 - a0) * (W - w0) / (w1 - w0))
    r = roots(W)
    got.sort()
    # linear interpolation between the CSV points: a few per mille off
    ok = ok and len(r) == len(got) and all(
        abs(x - y) < 0.05 * max(y, 0.05) for x, y in zip(r, got))
    if len(r) != len(got):
        print("Omega %g: %d branches, closed form %d" % (W, len(got), len(r)))
print("H = 1: worst closed-form residual %.3g over %d points: %s"
      % (worst, len(rows), "agree" if ok else "DISAGREE"))
sys.exit(0 if ok else 1)
PY
  ok $? "softening H = 1: $(tail -n 1 py.txt)"
else
  skip "softening FRF checks" "python3 not found"
  skip "softening FRF closed form" "python3 not found"
fi
# ---- a quantity set twice to different values warns (the last wins)
expect 0 "frf with zeta and its alias xi set to different values" -- frf \
  duffing --set zeta=0.1 --set xi=0.2 --harmonics 1 --quiet --csv c.csv
has "zeta then xi" "parameter 'zeta' is set twice (0.1, then 0.2"
expect 0 "frf with zeta set twice to the same value" -- frf duffing \
  --set zeta=0.1 --set zeta=0.1 --harmonics 1 --quiet --csv c.csv
grep -q "set twice" err.txt; [ $? -ne 0 ]; ok $? "the same value twice: no warning"
expect 0 "a preset and a --set of one of its quantities" -- frf qzs \
  --preset table3-1 --set Zhat=0.045 --harmonics 1 --quiet --csv c.csv
grep -q "set twice" err.txt; [ $? -ne 0 ]; ok $? "preset then --set: no warning"
tap_done
