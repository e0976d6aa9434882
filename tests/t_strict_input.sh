#!/bin/sh
# tests/t_strict_input.sh -- inputs that cannot be meant are refused with a
# message, never a crash: system files with a subnormal, tiny or huge
# diagonal mass (exit 1, the value named); a mount file with a misspelt key
# (exit 1, the nearest valid key named).  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_strict_input

# mass M: the examples' duffing.json with "M": M
for m in 1e-310 4.9e-324 1e-13 2e9 '[1e-310]' '[[1e-310]]'; do
  sed "s/\"M\": 1,/\"M\": $m,/" "$SRC/examples/systems/duffing.json" > sys.json
  expect 1 "system file with M = $m: exit 1 with a message" -- \
    frf system --model sys.json --quiet --csv out.csv
  grep -q "a diagonal mass must lie in \[1e-12, 1e+09\] in the file's units" err.txt \
    && grep -q "mass of DOF 'x' is" err.txt
  ok $? "M = $m: the message names the DOF, the value and the range"
done
sed 's/"M": \[\[1, 0\], \[0, 0.5\]\]/"M": [[1, 0], [0, 1e-300]]/' \
  "$SRC/examples/systems/two_mass_cubic.json" > sys2.json
expect 1 "two masses, M[1][1] = 1e-300: exit 1" -- \
  frf system --model sys2.json --quiet --csv out.csv
grep -q "key M\[1\]\[1\]: mass of DOF 'x2' is 1e-300" err.txt
ok $? "the message locates the entry M[1][1]"
# the limits themselves are accepted
for m in 1e-12 1e9; do
  sed "s/\"M\": 1,/\"M\": $m,/" "$SRC/examples/systems/duffing.json" > sys.json
  "$ISOCONT" frf system --model sys.json --quiet --range 1:1.001 --max-points 3 \
    --csv out.csv 2> err.txt
  st=$?
  ! grep -q "diagonal mass" err.txt && [ "$st" -ne 134 ]
  ok $? "M = $m (a limit) is not refused as implausible (exit $st)"
done

# a misspelt key of a mount file
sed 's/"loss_factor"/"loss_factr"/' "$SRC/examples/mount/thesis_table2.json" > m.json
expect 1 "mount file with loss_factr: exit 1" -- mount modal --model m.json
grep -q "key 'isolators\[0\].loss_factr': unknown key 'loss_factr', did you mean 'loss_factor'?" err.txt
ok $? "the message names the key path and the nearest valid key"
diag err.txt
tap_done
