#!/bin/sh
# tests/t_system_cli.sh -- isocont on system files (doc/systems.md):
# frf on the example files prints the same peak, folds and unstable ranges
# (to the printed 10 digits) as the built-in models they describe, --set
# reaches the file's parameters, --per-dof adds the DOF amplitudes, the
# JSON names the output and the file; validate, folds, sweep and optimise
# run on a system file; bad files and bad usage exit 1 with the
# FILE:LINE:COL message.  TAP.  Runs from the build directory; $ISOCONT
# overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_system_cli

# same NAME BUILTIN-ARGS -- SYSTEM-ARGS: both exit 0 and print the same
# peak / fold / unstable lines of the summary
same () {
  name=$1; shift
  b=""
  while [ "$1" != "--" ]; do b="$b $1"; shift; done
  shift
  # shellcheck disable=SC2086
  "$ISOCONT" frf $b > b.txt 2> be.txt; sb=$?
  "$ISOCONT" frf "$@" > s.txt 2> se.txt; ss=$?
  grep -E '^  (peak|fold|unstable|PD|NS|BP)' b.txt > b.lines
  grep -E '^  (peak|fold|unstable|PD|NS|BP)' s.txt > s.lines
  if [ "$sb" -eq 0 ] && [ "$ss" -eq 0 ] && [ -s b.lines ] && cmp -s b.lines s.lines; then
    ok 0 "$name: $(head -n 1 s.lines | sed 's/^  //')"
  else
    ok 1 "$name (exit $sb / $ss)"
    sed 's/^/# built-in: /' b.txt be.txt; sed 's/^/# system:   /' s.txt se.txt
  fi
}

# ---- the built-in models as system files, via the CLI ----
same "duffing.json = frf duffing (H 5)" duffing --harmonics 5 -- \
  system --model "$EX/duffing.json" --harmonics 5
same "duffing.json --set F=0.05 = frf duffing --set F=0.05" \
  duffing --harmonics 3 --set F=0.05 -- \
  system --model "$EX/duffing.json" --harmonics 3 --set F=0.05
same "qzs_sdof.json --set delta=1.9 = frf qzs --set delta=1.9 (H 5)" \
  qzs --harmonics 5 --set delta=1.9 -- \
  system --model "$EX/qzs_sdof.json" --harmonics 5 --set delta=1.9
same "qzs_sdof.json --set Zhat=0.05 = frf qzs --set Zhat=0.05" \
  qzs --harmonics 3 --set Zhat=0.05 -- \
  system --model "$EX/qzs_sdof.json" --harmonics 3 --set Zhat=0.05
same "friction2_sdof.json = frf friction2 (H 3, 256 samples)" \
  friction2 --harmonics 3 --samples 256 --stability none --range 0.3:0.5 -- \
  system --model "$EX/friction2_sdof.json" --harmonics 3 --samples 256 \
  --stability none --range 0.3:0.5
expect 0 "--model FILE without the name 'system'" -- \
  frf --model "$EX/duffing.json" --harmonics 3 --quiet --json j0.json
grep -q '"model_file": ".*duffing.json"' j0.json
ok $? "JSON summary names the model file"

# ---- the two-mass chain: per-DOF amplitudes, output name --------------
expect 0 "frf two_mass_cubic.json --per-dof" -- frf system \
  --model "$EX/two_mass_cubic.json" --harmonics 5 --per-dof --csv c.csv \
  --json j.json
head -n 1 c.csv | grep -q '^Omega,A1,phase_deg,xmax,stable,event,A1_x1,phase_x1,A1_x2,phase_x2$'
ok $? "--per-dof adds A1_x1,phase_x1,A1_x2,phase_x2 to the CSV"
# the output is x2 (not normalised): A1 is A1_x2 on every row
awk -F, 'NR > 1 { n++; d = $2 - $9; if (d < 0) d = -d; if (d > 1e-9 * (1 + $2)) bad++ }
         END { exit !(n > 20 && bad == 0) }' c.csv
ok $? "A1 = A1_x2 on every row (output x2)"
awk -F, 'NR > 1 && $7 > 0 { n++ } END { exit !(n > 20) }' c.csv
ok $? "A1_x1 > 0 (the coupled mass moves)"
grep -q '"output": "x2"' j.json; ok $? "JSON \"output\": \"x2\""
grep -q '"model_file": ".*two_mass_cubic.json"' j.json
ok $? "JSON \"model_file\""
[ "$(grep -c '^  fold' out.txt)" -ge 2 ]
ok $? "two-mass chain: folds found ($(grep -c '^  fold' out.txt))"
grep -q "unstable for Omega" out.txt
ok $? "two-mass chain: unstable range between the folds"

# ---- a six-DOF mount file through --model (read by the mount reader) ----
MOUNT=${MOUNT_EXAMPLES:-$here/../examples/mount}
expect 0 "frf system --model a nonlinear mount file" -- frf system \
  --model "$MOUNT/thesis_nonlinear.json" --harmonics 1 --range 20:30 \
  --per-dof --csv m.csv --json m.json
grep -q '"output": "P.z"' m.json; ok $? "mount: the output is point P along z"
head -n 1 m.csv | grep -q ',A1_z,phase_z,' ; ok $? "mount: --per-dof names the six DOFs (A1_z)"
# Continuation in the mount's units (metres, rad/s): scaled automatically,
# the resonance range gives 4 folds and no spurious branch points (the
# unscaled norm reported a BP next to every fold, in ~1300 points).
expect 0 "frf of the nonlinear mount over its resonance" -- frf system \
  --model "$MOUNT/thesis_nonlinear.json" --harmonics 5 --range 40:70 --json s.json
grep -q "continuation scaled to the system's units" err.txt
ok $? "mount: the continuation is scaled (x_ref, Omega_ref printed)"
nf=$(grep -c '^  fold at' out.txt); nb=$(grep -c '^  BP at' out.txt)
[ "$nf" -eq 4 ] && [ "$nb" -eq 0 ]
ok $? "mount: 4 folds, no branch points ($nf folds, $nb BP)"
np=$(sed -n 's/.*"points": *\([0-9]*\).*/\1/p' s.json)
[ -n "$np" ] && [ "$np" -lt 400 ]
ok $? "mount: a scaled trace needs few points ($np < 400)"
pk=$(sed -n 's/^  peak T_a = \([^ ]*\) at.*/\1/p' out.txt)
# sweep and optimise scale the same way (cli_system_scale_type)
expect 0 "sweep of the nonlinear mount" -- sweep system \
  --model "$MOUNT/thesis_nonlinear.json" --param Z=0.0005 --harmonics 5 \
  --range 40:70 --csv sw.csv
grep -q "isocont sweep: continuation scaled to the system's units" err.txt
ok $? "mount: sweep scales the continuation"
spk=$(awk -F, 'NR == 2 { printf "%.10g", $2 }' sw.csv)
[ -n "$pk" ] && [ "$spk" = "$pk" ]
ok $? "mount: the sweep cell's peak equals the frf peak ($spk, $pk)"
expect 0 "optimise on the nonlinear mount" -- optimise system \
  --model "$MOUNT/thesis_nonlinear.json" --vars Z:0.0003:0.0006 \
  --objective peak --harmonics 3 --range 40:70 --maxeval 3
grep -q "isocont optimise: continuation scaled to the system's units" err.txt
ok $? "mount: optimise scales the continuation"

# ---- the other analyses on a system file ------------------------------
expect 0 "validate system (time integration)" -- validate system \
  --model "$EX/duffing.json" --omega 0.8,1.2 --harmonics 5
tail -n +2 out.txt > v.txt
"$ISOCONT" validate duffing --omega 0.8,1.2 --harmonics 5 2> /dev/null | tail -n +2 > vb.txt
[ "$(wc -l < v.txt)" -eq 5 ] && cmp -s v.txt vb.txt
ok $? "validate: the same HB and time-integration table as validate duffing"
expect 0 "folds system --param F" -- folds system \
  --model "$EX/duffing.json" --param F --range 0.05:0.15 --quiet --csv f.csv
"$ISOCONT" folds duffing --param F --range 0.05:0.15 --quiet --csv fb.csv 2> /dev/null
# the same continuation steps; the values agree to round-off (1e-9)
[ "$(wc -l < f.csv)" -gt 10 ] && [ "$(wc -l < f.csv)" -eq "$(wc -l < fb.csv)" ] &&
  paste -d, f.csv fb.csv | awk -F, 'NR > 1 { for (j = 1; j <= 5; j++) {
      d = $j - $(j + 5); if (d < 0) d = -d; a = $(j + 5); if (a < 0) a = -a;
      if (d > 1e-9 * (1 + a)) bad++ } } END { exit bad > 0 }'
ok $? "folds: the same fold curves as folds duffing ($(wc -l < f.csv) rows, 1e-9)"
expect 0 "sweep system --param F" -- sweep system \
  --model "$EX/duffing.json" --param F=0.05,0.1 --harmonics 3 --threads 1 \
  --quiet --csv sw.csv
[ "$(wc -l < sw.csv)" -eq 3 ]; ok $? "sweep: one row per cell"
"$ISOCONT" sweep duffing --param F=0.05,0.1 --harmonics 3 --threads 1 \
  --quiet --csv swb.csv 2> /dev/null
cmp -s sw.csv swb.csv; ok $? "sweep: the same cells as sweep duffing"
expect 0 "optimise system --vars gamma" -- optimise system \
  --model "$EX/qzs_sdof.json" --set Zhat=0.05 --vars gamma:0.8:1.0 \
  --objective peak --harmonics 1 --maxeval 8 --quiet --json o.json
"$ISOCONT" optimise qzs --set Zhat=0.05 --vars gamma:0.8:1.0 \
  --objective peak --harmonics 1 --maxeval 8 --quiet --json ob.json 2> /dev/null
grep -E '"(objective|A1|Omega|gamma)"' o.json > o.lines
grep -E '"(objective|A1|Omega|gamma)"' ob.json > ob.lines
# the same to 1e-9 (the file's model and the built-in one round differently
# in the last digits)
[ -s o.lines ] && paste -d ' ' o.lines ob.lines | tr -d ',' | awk '
  $1 != $3 { bad = 1 }
  { d = $2 - $4; if (d < 0) d = -d; a = $2 < 0 ? -$2 : $2;
    if (d > 1e-9 * (a + 1e-300)) bad = 1 }
  END { exit bad }'
ok $? "optimise: the same design, objective and peak as optimise qzs ($(grep '"objective"' o.lines | tr -d ' ,'))"
grep -q '"model_file": ".*qzs_sdof.json"' o.json && grep -q '"output": "x"' o.json
ok $? "optimise JSON names the model file and the output"

# ---- errors ---------------------------------------------------------
printf '{"dofs": ["x"],\n "M": 1,,}\n' > bad.json
expect 1 "frf on a file with a syntax error" -- frf system --model bad.json
grep -q "bad.json:2:9: JSON syntax error" err.txt
ok $? "the message names bad.json:2:9"
printf '{"dofs": ["x"], "M": 1,\n "forcing": [{"dof": "x", "amplitud": 1}]}\n' > key.json
expect 1 "frf on a file with an unknown key" -- frf system --model key.json
grep -q "key.json:2:27: key forcing\[0\].amplitud: unknown key" err.txt
ok $? "the message names key.json:2:27 and the key"
expect 1 "missing file" -- frf system --model nonexistent.json
grep -q "nonexistent.json: cannot open" err.txt; ok $? "the message names the file"
expect 1 "--model with a built-in model name" -- frf qzs --model "$EX/qzs_sdof.json"
expect 1 "system without --model" -- frf system
grep -q "needs --model" err.txt; ok $? "the message asks for --model"
expect 1 "--set of an unknown parameter" -- frf system \
  --model "$EX/duffing.json" --set Fhat=1
expect 1 "--per-dof on a built-in model" -- frf duffing --per-dof
expect 1 "hysteretic system with a dense Jacobian beyond 1 GB" -- frf system \
  --model "$EX/friction2_sdof.json" --samples 16384
grep -q "needs .* MB for the dense Jacobian" err.txt
ok $? "the message gives the memory and the largest --samples"
expect 1 "validate system without --model" -- validate system --omega 1
expect 1 "folds with a bad file" -- folds system --model bad.json --param F --range 0:1
for c in frf validate folds sweep optimise; do
  "$ISOCONT" $c --help > h.txt 2>&1; hs=$?
  grep -q -e "--model" h.txt; st=$?
  ok $st "$c --help mentions --model"
  [ $st -eq 0 ] || { echo "# exit $hs, $(wc -c < h.txt) bytes"; diag h.txt | head -5; }
done

tap_done
