#!/bin/sh
# tests/t_names.sh -- names a user can guess: zeta and xi for the damping
# ratio of every model, kh_each / kh_total and the old kh, optimize for
# optimise, and "did you mean" for misspelt parameters, presets, models,
# commands and options.  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_names

# param MODEL NAME SETTINGS...: the value of group NAME in the JSON of a
# one-point run (--json -)
param () {
  model=$1; name=$2; shift 2
  "$ISOCONT" frf "$model" "$@" --harmonics 1 --range 1:1.001 --max-points 3 \
    --quiet --json - 2> /dev/null \
    | sed -n "s/^ *\"$name\": \([-0-9.eE+]*\),*$/\1/p" | head -n 1
}

for m in linear duffing duffing-base qzs rubber friction1 friction2; do
  z=$(param $m zeta --set zeta=0.037); x=$(param $m xi --set xi=0.037)
  [ "$z$x" = "0.037" ]; ok $? "$m: zeta=0.037 and xi=0.037 set the damping ratio ($z$x)"
done
"$ISOCONT" models qzs > models.txt
grep -q 'zeta = xi' models.txt && grep -q 'kh = kh_each' models.txt
ok $? "isocont models lists the aliases"
"$ISOCONT" models > all.txt
! awk 'length > 79 { bad = 1 } END { exit !bad }' all.txt
ok $? "isocont models: no line of any model runs past 79 columns"
# the wrapped preset settings still join into the preset's setting list
tr -d ' \n' < all.txt | grep -q '(m=7,kv=11500,kstc=92000,a=0.0475,L0=0.05,xi=0.01,kdyn_A=-67.39,'
ok $? "isocont models: wrapped preset settings lose no character"
# gamma = 2 kh_each/kv (qzs) and kh_total/kv (friction1): the same springs
g1=$(param qzs gamma --set kv=20000 --set kh=9000)
g2=$(param qzs gamma --set kv=20000 --set kh_each=9000)
[ "$g1" = "0.9" ] && [ "$g2" = "0.9" ]; ok $? "qzs: kh is kh_each, gamma = 2 kh_each/kv ($g1, $g2)"
g1=$(param friction1 gamma --set kv=20000 --set kh=18000)
g2=$(param friction1 gamma --set kv=20000 --set kh_total=18000)
[ "$g1" = "0.9" ] && [ "$g2" = "0.9" ]; ok $? "friction1: kh is kh_total, gamma = kh_total/kv ($g1, $g2)"
g1=$(param friction2 gamma --set kv=18000 --set kf=2000 --set kh=18000)
[ "$g1" = "0.9" ]; ok $? "friction2: kh is kh_total, gamma = kh_total/(kv + kf) ($g1)"

expect 0 "optimize is optimise" -- optimize --help
grep -q 'usage: isocont optimise' out.txt; ok $? "optimize prints the optimise usage"
! grep -q optimize out.txt; ok $? "optimize is not listed twice in --help"

expect 1 "misspelt parameter" -- frf qzs --set zta=0.02
grep -q "did you mean 'zeta'" err.txt; ok $? "--set zta: did you mean 'zeta'"
expect 1 "misspelt parameter (case)" -- frf qzs --set zhat=0.02
grep -q "did you mean 'Zhat'" err.txt; ok $? "--set zhat: did you mean 'Zhat'"
expect 1 "a name far from every parameter" -- frf qzs --set frobnicate=1
! grep -q "did you mean" err.txt; ok $? "no suggestion for a name far from all"
expect 1 "misspelt preset" -- frf qzs --preset table31
grep -q "did you mean 'table3-1'" err.txt; ok $? "--preset table31: did you mean 'table3-1'"
expect 1 "misspelt model" -- frf frictoin2
grep -q "did you mean 'friction2'" err.txt; ok $? "frf frictoin2: did you mean 'friction2'"
expect 1 "misspelt model (models)" -- models duffin
grep -q "did you mean 'duffing'" err.txt; ok $? "models duffin: did you mean 'duffing'"
expect 1 "misspelt command" -- sweeep
grep -q "did you mean 'sweep'" err.txt; ok $? "sweeep: did you mean 'sweep'"
expect 1 "misspelt option" -- frf qzs --harmonic 3
grep -q "did you mean '--harmonics'" err.txt; ok $? "--harmonic: did you mean '--harmonics'"
expect 1 "misspelt option with a value" -- folds duffing --rnage=0.1:0.2 --param F
grep -q "did you mean '--range'" err.txt; ok $? "--rnage=...: did you mean '--range'"
expect 0 "folds takes an alias as its parameter" -- folds duffing --set xi=0.05 --param F --range 0.01:0.2 --harmonics 1
grep -q 'cusp' out.txt; ok $? "folds duffing --set xi=0.05 finds the cusp"
tap_done
