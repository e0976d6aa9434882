#!/bin/sh
# tests/t_hset_cli.sh -- the harmonic set chosen for the user and the
# fold map's search for folds, run exactly as a user types them
# (doc/methods.md, "The harmonic set a model needs", "Fold maps: the
# search for folds"): frf qzs --set w_hat=1.1 traces on all harmonics and
# says so (an explicit --harmonic-set odd is kept, with a warning); folds
# qzs ... --param Zhat --range 0.025:0.06, whose start FRF has no fold,
# finds the cusp near Zhat = 0.0327 and lists the values it scanned; an
# empty map says why; folds runs on the QZS system file.  The numbers are
# checked against independent references in t_harmonic_set and
# t_folds_search.  TAP.  Runs from the build directory; $ISOCONT
# overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_hset_cli

# ---- case: frf with a load deviation ----
expect 0 "frf qzs --set w_hat=1.1" -- frf qzs --set w_hat=1.1 --json f.json
grep -q "harmonic set 'all' chosen" err.txt && ! grep -q "warning" err.txt
ok $? "it says the set was chosen (no warning)"; diag err.txt
grep -q '"harmonic_set": "all"' f.json && grep -q '"A1": 21.066941' f.json
ok $? "traced on all harmonics, the peak T_a 21.0669 at Omega 0.6824"
expect 2 "an explicit --harmonic-set odd is kept and fails" -- \
  frf qzs --set w_hat=1.1 --harmonic-set odd
grep -q "warning: --harmonic-set odd is wrong for this model" err.txt
ok $? "with a warning that the odd set is wrong for the model"
expect 0 "frf qzs --set w_hat=0.9" -- frf qzs --set w_hat=0.9 --json g.json
grep -q '"A1": 21.066941' g.json
ok $? "w_hat = 0.9 mirrors 1.1: the same peak"
expect 0 "frf qzs (no load deviation)" -- frf qzs --json q.json
grep -q '"harmonic_set": "odd"' q.json && ! [ -s err.txt ]
ok $? "the odd set as before, nothing on stderr"

# ---- case: folds whose start FRF has no fold ----
expect 0 "folds qzs ... --param Zhat --range 0.025:0.06" -- folds qzs \
  --set delta=2 --set gamma=1 --set xi=0.015 --param Zhat --range 0.025:0.06 \
  --json m.json
cusp=$(sed -n 's/^  cusp: Zhat = \([0-9.e-]*\),.*/\1/p' out.txt)
awk -v c="$cusp" 'BEGIN { exit !(c > 0.0325 && c < 0.0329) }'
ok $? "cusp at Zhat = $cusp (~0.0327)"; diag out.txt
grep -q "no fold at Zhat = 0.03; searched the range" out.txt \
  && grep -q "FRF fold counts at Zhat = 0.025: 0," out.txt
ok $? "the summary says where the folds were found and lists the scan"
grep -q '"traced_from": 0.03375' m.json && grep -q '"scan": \[' m.json \
  && grep -q '"note": "no fold at Zhat = 0.03' m.json
ok $? "the JSON has the scan, the value traced from and the note"
expect 0 "folds below the cusp" -- folds qzs --param Zhat --range 0.025:0.032 \
  --json e.json
grep -q "no fold at any of the 18 values of Zhat" out.txt \
  && grep -q '"note": "no fold at any of the 18 values' e.json \
  && grep -q '"curves": \[\]' e.json
ok $? "an empty map says why: $(sed -n 2p out.txt)"
expect 0 "folds on the QZS system file" -- folds system \
  --model "$EX/qzs_sdof.json" --param Zhat --range 0.025:0.06
grep -q "^  cusp: Zhat = 0.03269" out.txt
ok $? "the system file finds the same cusp: $(grep '^  cusp' out.txt)"
tap_done
