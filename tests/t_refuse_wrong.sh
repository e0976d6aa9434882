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
#   - taylor-map: xi <= 0 (undamped: unbounded resonance) refused.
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
tap_done
