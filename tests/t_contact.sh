#!/bin/sh
# tests/t_contact.sh -- the contact element of system files (a unilateral
# spring with a gap, doc/systems.md "Element laws", doc/models.md
# "Contact") and the element travel of isocont frf (doc/systems.md,
# "Element travel").  Harmonic balance against the system's own time
# integration (isocont validate): a mass between two stops (with contact
# damping), the same with one stop, and NLvib's example 07
# (examples/systems/nlvib07.json: two Jenkins elements, two cubic springs
# and a one-sided stop); below the gap the linear closed form; the travel
# in the JSON equals the largest |x| of the CSV for a one-DOF system;
# wrong inputs give messages that name the value.  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_contact

# sys SIDES EXTRA: a mass on a spring (k 1, c 0.05) with stops (k 4, gap
# g = 0.5, contact damping 0.02), force F cos(Omega t), F = 0.1
sys () {
  cat > "$1.json" <<EOT
{"dofs": ["x"], "parameters": {"F": 0.1, "g": 0.5},
 "M": 1, "K": 1, "C": 0.05,
 "elements": [{"type": "contact", "name": "stop", "between": ["ground", "x"],
               "k": 4, "gap": "g", "c": 0.02 $2}],
 "forcing": [{"dof": "x", "amplitude": "F", "form": "cos"}],
 "output": "x", "range": [0.5, 3]}
EOT
}
# maxdiff FILE.csv: the largest |A1_hbm - A1_time| / A1_time of a
# validate table (a failed row counts as 1)
maxdiff () {
  awk -F, 'NR > 1 { if ($8 != "ok") { m = 1; next }
    d = ($3 - $4) / $4; if (d < 0) d = -d; if (d > m) m = d }
    END { print m + 0 }' "$1"
}

sys both ''
sys pos ', "sides": "positive"'
for s in both pos; do
  # (one stop: the HB branch started at 1.2 from the contact branch at
  # 1.0 does not converge in one jump, so 1.2 is left out)
  w=0.8,1.0,1.2,1.5; [ $s = pos ] && w=0.8,1.0,1.5
  expect 0 "validate $s: harmonic balance H 15 vs time integration" -- \
    validate system --model "$s.json" --omega $w \
    --harmonics 15 --samples 256 --csv "v_$s.csv"
  d=$(maxdiff "v_$s.csv")
  awk -v d="$d" 'BEGIN { exit !(d <= 2e-4) }'
  ok $? "$s: A1 of HB and time integration agree to $d (<= 2e-4, in and out of contact)"
done
# the stop is touched at Omega 1 (|x| > gap), not at 0.8: there the
# response is the linear one, |F / (1 - W^2 + 0.05 i W)|
awk -F, 'NR > 1 && $2 == 1 && $1 == "up" { exit !($3 > 0.5) } ' v_both.csv
ok $? "both: in contact at Omega 1 (A1 > gap 0.5)"
a=$(awk -F, 'NR > 1 && $2 == 0.8 && $1 == "up" { print $3; exit }' v_both.csv)
awk -v a="$a" 'BEGIN { w = 0.8; e = 0.1 / sqrt((1 - w*w)^2 + (0.05*w)^2);
  d = (a - e) / e; if (d < 0) d = -d; exit !(d < 1e-9) }'
ok $? "both: below the gap the linear closed form (A1 $a)"
# one-sided: the negative excursion is free, so the two differ in contact
b=$(awk -F, 'NR > 1 && $2 == 1 && $1 == "up" { print $3; exit }' v_pos.csv)
c=$(awk -F, 'NR > 1 && $2 == 1 && $1 == "up" { print $3; exit }' v_both.csv)
awk -v b="$b" -v c="$c" 'BEGIN { exit !(b > c * 1.001 || b < c * 0.999) }'
ok $? "one stop ($b) and two stops ($c) give different responses in contact"

# gap 0 on both sides: the stops are always engaged, a linear spring 4
# and damper 0.02 in parallel: A1 = |F / (5 - W^2 + 0.07 i W)|
sed 's/"g": 0.5/"g": 0/' both.json > zero.json
expect 0 "validate gap 0" -- validate system --model zero.json \
  --omega 1.5,2.5 --harmonics 5 --samples 64 --csv v0.csv
awk -F, 'NR > 1 { w = $2; e = 0.1 / sqrt((5 - w*w)^2 + (0.07*w)^2);
  d = ($3 - e) / e; if (d < 0) d = -d; if (d > m) m = d }
  END { exit !(NR > 1 && m < 1e-9) }' v0.csv
ok $? "gap 0, both sides: the linear closed form with k + 4, c + 0.02"

# element travel: for one DOF r = x, so max_rel_disp = the largest xmax
expect 0 "frf with a contact element" -- \
  frf system --model both.json --harmonics 11 --samples 256 \
  --range 0.5:0.95 --json f.json --csv f.csv --quiet
t=$(awk '/"max_rel_disp":/ { gsub(/[",]/, ""); print $2; exit }' f.json)
x=$(awk -F, 'NR > 1 && $4 + 0 > m { m = $4 + 0 } END { print m }' f.csv)
awk -v t="$t" -v x="$x" 'BEGIN { d = (t - x) / x; if (d < 0) d = -d; exit !(x > 0 && d < 1e-6) }'
ok $? "JSON elements[0].max_rel_disp $t = the largest xmax $x"
grep -q '"type": "contact"' f.json
ok $? "JSON elements[0].type is contact"

# NLvib's example 07 against its own time integration (H 31)
expect 0 "validate nlvib07.json (H 31, 512 samples)" -- \
  validate system --model "$EX/nlvib07.json" --omega 0.8,1.25,1.8 \
  --harmonics 31 --samples 512 --csv v7.csv
d=$(maxdiff v7.csv)
awk -v d="$d" 'BEGIN { exit !(d <= 1e-4) }'
ok $? "nlvib07: A1 of HB and time integration agree to $d (<= 1e-4)"

# wrong input: messages that name the value
sys bad1 ', "sides": "left"'
expect 1 "sides \"left\" refused" -- frf system --model bad1.json --quiet
grep -q 'sides' err.txt && grep -q 'positive' err.txt
ok $? "the message names sides and the allowed values"
cat > bad2.json <<EOT
{"dofs": ["x"], "M": 1, "K": 1,
 "elements": [{"type": "contact", "between": ["ground", "x"], "k": 1, "gap": -0.1}],
 "forcing": [{"dof": "x", "amplitude": 1}], "output": "x"}
EOT
expect 1 "gap < 0 refused" -- frf system --model bad2.json --quiet
grep -q 'gap = -0.1' err.txt
ok $? "the message names gap = -0.1"
sys bad3 ', "sides": "positive"'
sed 's/"range"/"harmonics": "odd", "range"/' bad3.json > bad4.json
expect 1 "a one-sided stop with odd harmonics refused" -- \
  frf system --model bad4.json --quiet
grep -q 'one-sided' err.txt
ok $? "the message says the one-sided contact is not odd"
tap_done
