#!/bin/sh
# tests/t_nsys_mtx.sh -- matrices from Matrix Market files and condensed
# FE models through the command line (doc/systems.md, "Matrices from
# Matrix Market files", "Condensed systems").  TAP.
#   - examples/systems/two_mass_cubic.json with M, C, K as .mtx files
#     (general and symmetric) gives the same peak and folds as inline;
#   - bad files are refused naming the file and the entry;
#   - the FE beam of examples/fe/beam.py, 20 DOFs: --condense on and off
#     give the same peak and folds (1e-8); "condense" in the JSON;
#   - the 60-DOF beam is condensed by default (auto), with Hill stability,
#     its two folds bound the unstable range, and its peak equals the
#     20-DOF mesh's to 1e-5 (mesh convergence of the first bending mode).
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_nsys_mtx

num () {   # num FILE.json EXPR -> the value (python3)
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$1" "$2"
}
close () {   # close A B TOL: |A - B| <= TOL |B|
  awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
    s = b < 0 ? -b : b; exit !(d <= t * s && a == a) }'
}
if ! command -v python3 > /dev/null 2>&1; then
  skip "Matrix Market and condensed FE models" "python3 not installed"
  tap_done
  exit 0
fi

# ---- the two-mass chain, inline and from .mtx ----
cat > M.mtx <<'E'
%%MatrixMarket matrix coordinate real general
2 2 2
1 1 1
2 2 0.5
E
cat > K.mtx <<'E'
%%MatrixMarket matrix coordinate real symmetric
% lower triangle; the 1.8 split in two entries (summed)
2 2 4
1 1 1.0
1 1 0.8
2 1 -0.8
2 2 0.8
E
cat > C.mtx <<'E'
%%MatrixMarket matrix coordinate real general
2 2 4
1 1 0.03
1 2 -0.01
2 1 -0.01
2 2 0.01
E
python3 - "$SRC/examples/systems/two_mass_cubic.json" <<'E'
import json, sys
d = json.load(open(sys.argv[1]))
for k in "MCK":
    d[k] = {"mtx": k + ".mtx"}
json.dump(d, open("mtx.json", "w"))
E
"$ISOCONT" frf system --model "$SRC/examples/systems/two_mass_cubic.json" \
  --quiet --json inline.json > /dev/null 2>&1
"$ISOCONT" frf system --model mtx.json --quiet --json mtx_out.json \
  > /dev/null 2>&1
ok $? "two-mass chain from .mtx files runs"
[ "$(num inline.json "d['peak']['Omega'], d['peak']['A1'], [f['Omega'] for f in d['folds']]")" \
  = "$(num mtx_out.json "d['peak']['Omega'], d['peak']['A1'], [f['Omega'] for f in d['folds']]")" ]
ok $? "same peak and folds as the inline matrices"

# ---- refusals ----
sed 's/coordinate real general/array real general/' C.mtx > C_bad.mtx
sed 's/"C.mtx"/"C_bad.mtx"/' mtx.json > bad1.json
expect 1 "array format refused" -- frf system --model bad1.json --quiet
grep -q "C_bad.mtx.*coordinate only" err.txt; ok $? "message names the file and the format"
sed 's/^2 2 0.01$/3 2 0.01/' C.mtx > C_bad.mtx
expect 1 "index out of range refused" -- frf system --model bad1.json --quiet
grep -q "entry 4: index (3, 2) outside 1..2" err.txt; ok $? "message names the entry"
sed 's/"C.mtx"/"missing.mtx"/' mtx.json > bad2.json
expect 1 "missing file refused" -- frf system --model bad2.json --quiet
grep -q "missing.mtx: cannot open" err.txt; ok $? "message names the missing file"

# ---- the FE beam: condensed against full ----
python3 "$SRC/examples/fe/beam.py" 10 -o b20 || exit 1
for c in on off; do
  "$ISOCONT" frf system --model b20/beam.json --harmonics 5 --stability none \
    --condense $c --quiet --json b20_$c.json > /dev/null 2> b20_$c.err
  ok $? "20-DOF beam, --condense $c"
done
[ "$(num b20_on.json "d['condense']['used'], d['condense']['unknown_dofs']")" = "(True, 4)" ] \
  && [ "$(num b20_off.json "d['condense']['used']")" = "False" ]
ok $? "JSON condense: used with 2 nonlinear DOFs + 2 modes, and not"
w_on=$(num b20_on.json "d['peak']['Omega']"); w_off=$(num b20_off.json "d['peak']['Omega']")
close "$w_on" "$w_off" 1e-8; ok $? "peak Omega $w_on (condensed) = $w_off (full)"
for i in 0 1; do
  f_on=$(num b20_on.json "d['folds'][$i]['Omega']"); f_off=$(num b20_off.json "d['folds'][$i]['Omega']")
  close "$f_on" "$f_off" 1e-8; ok $? "fold $((i + 1)) Omega $f_on (condensed) = $f_off (full)"
done

# ---- the 60-DOF beam, condensed by default, with stability ----
python3 "$SRC/examples/fe/beam.py" 30 -o b60 || exit 1
"$ISOCONT" frf system --model b60/beam.json --harmonics 5 --quiet \
  --json b60.json > /dev/null 2> b60.err
ok $? "60-DOF beam at the defaults (Hill stability)"
[ "$(num b60.json "d['condense']['used'], d['condense']['dofs']")" = "(True, 60)" ]
ok $? "condensed automatically"
[ "$(num b60.json "len(d['folds']) == 2 and len(d['unstable']) == 1 and abs(min(f['Omega'] for f in d['folds']) - d['unstable'][0][0]) < 1e-6 and abs(max(f['Omega'] for f in d['folds']) - d['unstable'][0][1]) < 1e-6")" = True ]
ok $? "two folds bounding the one unstable range"
w60=$(num b60.json "d['peak']['Omega']")
close "$w60" "$w_off" 1e-5; ok $? "peak Omega $w60 (60 DOFs) = $w_off (20 DOFs) to 1e-5"
tap_done
