#!/bin/sh
# tests/t_cli.sh -- the isocont command line: help, models, the default job,
# CSV/JSON outputs and the error paths (exit status and message).  TAP.
# Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_cli

expect 0 "isocont --help" -- --help
grep -q "frf" out.txt && grep -q "models" out.txt && grep -q validate out.txt
ok $? "--help lists frf, models, validate"
expect 0 "isocont --version" -- --version
grep -q "^isocont [0-9]" out.txt; ok $? "--version prints isocont VERSION"
for c in frf models validate demo; do
  expect 0 "isocont $c --help" -- $c --help
  grep -q "usage: isocont $c" out.txt; ok $? "$c --help prints its usage"
done
expect 1 "no command" --
expect 1 "unknown command" -- frobnicate

expect 0 "isocont models" -- models
for m in linear duffing duffing-base; do
  grep -q "^$m\$" out.txt; ok $? "models lists $m"
done
grep -q "dimensionless groups" out.txt && grep -q "physical parameters" out.txt \
  && grep -q "presets:" out.txt && grep -q "N s/m" out.txt
ok $? "models prints both parameter sets, units and presets"

# the default job
expect 0 "isocont frf without MODEL (default job)" -- frf
[ -s out/frf.csv ] && [ -s out/frf.json ] && [ -s out/frf.gp ]
ok $? "default job writes out/frf.csv, out/frf.json, out/frf.gp"
if command -v gnuplot > /dev/null 2>&1; then
  [ -s out/frf.png ]; ok $? "default job renders out/frf.png (gnuplot found)"
else
  n=$((n + 1)); echo "ok $n - out/frf.png # SKIP gnuplot not installed"
fi
[ "$(head -n 1 out/frf.csv)" = "Omega,A1,phase_deg,xmax,stable,event" ]
ok $? "CSV header is the contract"
grep -c ',fold$' out/frf.csv | grep -q '^2$'; ok $? "CSV marks two folds"
grep -c ',peak$' out/frf.csv | grep -q '^1$'; ok $? "CSV marks one peak"
for k in model params harmonics samples points peak folds bifurcations unstable time_s; do
  grep -q "\"$k\"" out/frf.json; ok $? "JSON has \"$k\""
done
grep -q '"Omega": 2.21149' out/frf.json; ok $? "JSON peak at Omega 2.21149 (doc/validation.md)"
grep -q '"Omega": 1.17016' out/frf.json; ok $? "JSON lower fold at 1.17016 (doc/validation.md)"
expect 0 "isocont demo" -- demo
grep -q "peak A1 = 2.2357" out.txt; ok $? "demo summary prints the peak"

# frf with options, JSON to stdout
expect 0 "frf linear --json -" -- frf linear --set xi=0.05 --harmonics 1 --range 0.1:3 --json - --quiet
grep -q '"model": "linear"' out.txt; ok $? "JSON on stdout names the model"
grep -q '"A1": 10.0' out.txt; ok $? "linear xi = 0.05: peak T_a = 10.0... on stdout"
expect 0 "frf duffing --coeffs --csv" -- frf duffing --preset spec9-z005 --set F=0.05 --harmonics 3 --csv c.csv --coeffs --quiet
head -n 1 c.csv | grep -q '^Omega,A1,phase_deg,xmax,stable,event,a1,b1,a3,b3$'
ok $? "--coeffs adds a1,b1,a3,b3"
expect 0 "frf --plot FILE.svg" -- frf duffing --harmonics 1 --plot p.svg --quiet
[ -s p.gp ]; ok $? "plot script p.gp written beside p.svg"
grep -q "dt 2" p.gp && grep -q "folds" p.gp && grep -q "peak" p.gp
ok $? "plot: unstable dashed, folds and peak marked"
expect 0 "frf --stability none" -- frf duffing --harmonics 1 --stability none --csv n.csv --quiet
sed -n 2p n.csv | grep -q ',-1,'; ok $? "stability none: stable column -1"

# bad input: clear message, non-zero exit
expect 1 "unknown model" -- frf nosuchmodel
grep -q "unknown model" err.txt; ok $? "message says unknown model"
expect 1 "unknown parameter" -- frf duffing --set gamma=2
grep -q "gamma" err.txt; ok $? "message names the parameter"
expect 1 "NaN value" -- frf duffing --set zeta=nan
expect 1 "not a number" -- frf duffing --set zeta=abc
expect 1 "negative damping" -- frf duffing --set zeta=-0.1
grep -q "zeta" err.txt; ok $? "message names zeta"
expect 1 "negative mass" -- frf linear --set m=-1
expect 1 "H = 0" -- frf duffing --harmonics 0
expect 1 "W0 >= W1" -- frf duffing --range 2:1
if "$ISOCONT" models friction2 > /dev/null 2>&1; then
  expect 1 "monodromy on a hysteretic model" -- frf friction2 --stability monodromy
  grep -q "monodromy" err.txt; ok $? "message says monodromy is not available"
else
  n=$((n + 1)); echo "ok $n - monodromy on a hysteretic model # SKIP no friction2"
fi
expect 1 "too few samples" -- frf duffing --harmonics 7 --samples 10
expect 1 "negative ds" -- frf duffing --ds -1
expect 1 "H = -1" -- frf duffing --harmonics -1
expect 1 "bad range syntax" -- frf duffing --range 2
expect 1 "bad stability" -- frf duffing --stability maybe
expect 1 "unknown preset" -- frf duffing --preset nope
expect 1 "unknown option" -- frf duffing --frobnicate
expect 1 "missing value" -- frf duffing --set
expect 1 "bad plot extension" -- frf duffing --harmonics 1 --plot p.jpg 2>/dev/null
[ -d nodir ] && rmdir nodir
expect 3 "unwritable CSV" -- frf duffing --harmonics 1 --csv nodir/x.csv
expect 2 "point budget spent (stops early)" -- frf duffing --harmonics 1 --max-points 5 --csv early.csv
[ "$(wc -l < early.csv)" -ge 6 ]; ok $? "early stop keeps its points in the CSV"
grep -q "budget" err.txt; ok $? "early stop says why"
expect 1 "validate without --omega" -- validate duffing
expect 1 "validate bad list" -- validate duffing --omega 1,,2
expect 1 "validate unknown model" -- validate nosuch --omega 1

# validate: HBM vs time integration, up and down sweep
expect 0 "validate duffing" -- validate duffing --set zeta=0.05 --harmonics 5 --omega 0.8,1.4
[ "$(grep -c '^up ' out.txt)" -eq 2 ] && [ "$(grep -c '^down ' out.txt)" -eq 2 ]
ok $? "validate prints the up and the down sweep"
awk '$1 == "up" || $1 == "down" { if ($5 + 0 > 1e-5) bad = 1 } END { exit bad }' out.txt
ok $? "validate: HBM and time integration agree to 1e-5"

# output safety: atomic files, devices in place, links kept
expect 0 "frf --help" -- frf --help
grep -q "130/143" out.txt && grep -q "renamed" out.txt
ok $? "frf --help mentions the exit statuses 130/143 and the atomic files"
for c in sweep taylor-map optimise validate folds report; do
  "$ISOCONT" $c --help > out.txt 2>&1
  grep -q "130/143" out.txt; ok $? "$c --help mentions 130/143"
done
echo old > target.csv
ln -s target.csv link.csv
expect 0 "frf --csv through a symbolic link" -- frf duffing --quiet --csv link.csv
[ -L link.csv ] && head -1 target.csv | grep -q "^Omega,A1"
ok $? "a symbolic link stays a link; the file it points to is replaced"
"$ISOCONT" frf duffing --quiet --json /dev/stdout > dev.json 2> err.txt
python3 -c 'import json, sys; json.load(open(sys.argv[1]))' dev.json 2> /dev/null
ok $? "--json /dev/stdout is written in place (valid JSON)"
( umask 027; "$ISOCONT" frf duffing --quiet --csv mode.csv > /dev/null 2>&1 )
[ "$(stat -c %a mode.csv 2> /dev/null)" = 640 ]
ok $? "a new file has mode 0666 less the umask (027 -> 640)"
[ -z "$(ls -A | grep -E '^\..+\.[A-Za-z0-9]{6}$')" ]
ok $? "no temporary .NAME.XXXXXX left"

tap_done
