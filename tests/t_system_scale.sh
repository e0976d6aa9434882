#!/bin/sh
# tests/t_system_scale.sh -- automatic continuation scaling of system files
# (doc/systems.md, "Automatic continuation scaling"): the two-mass Jenkins
# chain in SI units (examples/systems/two_mass_jenkins_si.json) at the
# defaults covers its whole range [30, 250] rad/s with 128 AFT samples and
# gives the peak of the hand-tuned run (--ds-max 5 --samples 256) to 1e-6
# relative; the same file through sweep; an explicit --samples wins.  TAP.
# Runs from the build directory; $ISOCONT overrides the binary.  (The
# timing of these runs is bench/bench_si_scale.sh, not a test.)
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
F=$EX/two_mass_jenkins_si.json
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_system_scale

# peak_a1 FILE.json: the A1 of the "peak" object
peak_a1 () {
  awk '/^  "peak": \{/ { p = 1 } p && /"A1":/ { gsub(/[",]/, ""); print $2; exit }' "$1"
}

expect 0 "frf two_mass_jenkins_si.json at the defaults" -- \
  frf system --model "$F" --json d.json --csv d.csv --quiet
grep -q '"status": "ok"' d.json
ok $? "default run: status ok (the range is covered)"
last=$(tail -n 1 d.csv | cut -d, -f1)
awk -v w="$last" 'BEGIN { exit !(w >= 250 * (1 - 1e-9)) }'
ok $? "default run reaches Omega = 250 (last point $last)"
grep -q '"samples": 128' d.json
ok $? "default run: 128 AFT samples for H 7 (16 per harmonic)"
expect 0 "the tuned run: --ds-max 5 --samples 256" -- \
  frf system --model "$F" --ds-max 5 --samples 256 --json t.json --quiet
a=$(peak_a1 d.json); b=$(peak_a1 t.json)
awk -v a="$a" -v b="$b" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d; exit !(b > 0.07 && d <= 1e-6) }'
ok $? "peak A1 of the default run $a = tuned $b to 1e-6"
grep -q '"samples": 256' t.json
ok $? "an explicit --samples wins"
expect 0 "--ds-max alone keeps the chosen samples" -- \
  frf system --model "$F" --ds-max 5 --harmonics 3 --stability none \
  --json h.json --quiet
grep -q '"samples": 64' h.json
ok $? "H 3: 64 samples"
tap_done
