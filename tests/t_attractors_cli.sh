#!/bin/sh
# tests/t_attractors_cli.sh -- isocont attractors as a user types it
# (doc/methods.md, "Attractor scan"): the QZS isolator delta 2, gamma 1,
# xi 0.015, Zhat 0.045 at Omega 1.0 has, besides its isolating response,
# a stable 1/3 subharmonic; the same seed gives the same table; JSON and
# CSV carry every attractor; wrong input is refused with a message.  The
# numbers are checked against direct integration in t_attractors.  TAP.
# Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_attractors_cli
Q="qzs --set delta=2 --set gamma=1 --set xi=0.015 --set Zhat=0.045"

expect 0 "attractors at Omega 1" -- attractors $Q --omega 1.0 --starts 20 \
  --json a.json --csv a.csv
grep -q '"period": 3' a.json && grep -q '"period": 1' a.json
ok $? "JSON: a period-1 and a period-3 attractor"; diag out.txt
grep -q '"A_sub": 9\.12' a.json
ok $? "JSON: the Omega/3 amplitude 9.12 Zhat"
head -1 a.csv | grep -q '^Omega,period,basin,A1,A_sub,mean,stable$'
ok $? "CSV header"
cp out.txt first.txt
expect 0 "the same seed again" -- attractors $Q --omega 1.0 --starts 20
cmp -s out.txt first.txt
ok $? "the same seed gives the same table"
expect 0 "another seed" -- attractors $Q --omega 1.0 --starts 20 --seed 7
grep -q '^1 *3 ' out.txt
ok $? "another seed still finds the period-3 attractor"

expect 1 "no --omega" -- attractors qzs
grep -q "need MODEL and --omega LIST" err.txt
ok $? "the message says what is missing"
expect 1 "a bad list" -- attractors qzs --omega 1,-2
grep -q "'1,-2' is not a list of frequencies > 0" err.txt
ok $? "the message names the value"
expect 1 "a model that cannot be integrated pointwise" -- attractors rubber \
  --omega 1
grep -q "cannot be integrated pointwise" err.txt
ok $? "the message says why"
expect 1 "--starts 0" -- attractors qzs --omega 1 --starts 0
tap_done
