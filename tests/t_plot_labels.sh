#!/bin/sh
# tests/t_plot_labels.sh -- the plots of the README tour read as a vibration
# engineer expects: every axis label has a unit, no text of the figure has a
# raw underscore or a CSV column name, and the runs in SI units (system
# files, the six-DOF mount) say rad/s, Hz and m.  Each tour command that
# writes a plot is run with an SVG output and the text elements of the SVG
# are read (the y labels are the rotated ones).  TAP.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/tap.sh"
if ! command -v gnuplot > /dev/null 2>&1 || ! command -v python3 > /dev/null 2>&1; then
  skip "plot labels" "gnuplot or python3 not installed"
  tap_done
fi
tap_tmpdir t_plot_labels

# svgtext FILE: one line per text element, "R|" (rotated: a y label) or
# "H|" then its text with the markup removed
svgtext () {
  python3 - "$1" <<'PY'
import re, sys, html
s = open(sys.argv[1], encoding="utf-8").read()
for m in re.finditer(r'<g transform="translate\([^)]*\)( rotate\([^)]*\))?"[^>]*>\s*<text>(.*?)</text>', s, re.S):
    t = html.unescape(re.sub(r"<[^>]+>", "", m.group(2))).strip()
    print(("R|" if m.group(1) else "H|") + t)
PY
}

# labels_ok NAME FILE: each y label has a unit "(...)" at its end, an x
# label with a unit exists, and no text has "_" (raw underscore, a
# column name)
labels_ok () {
  svgtext "$2" > txt 2> /dev/null || { ok 1 "$1: SVG readable"; return; }
  # the texts that are not tick numbers
  grep -v -E '^[RH]\|[ 0-9.eE+−-]*$' txt > words
  ! grep -q '_' words; r=$?
  [ $r -eq 0 ] || diag words
  ok $r "$1: no raw underscore or column name in any text"
  grep '^R|' words > ylab
  [ -s ylab ] && ! grep -v -E '\([^()]+\)$' ylab > /dev/null; r=$?
  [ $r -eq 0 ] || diag ylab
  ok $r "$1: every y label has a unit"
  grep -q -E '^H\|.*\((1|Hz|rad/s|s|m|deg)\)$' words; r=$?
  [ $r -eq 0 ] || diag words
  ok $r "$1: an x label with a unit"
}

I=$ISOCONT
M=$SRC/examples/mount/thesis_table2.json
"$I" frf --quiet --csv frf.csv --plot frf.svg > /dev/null 2>&1
labels_ok "frf (default job)" frf.svg
grep -q '^H|.*first-harmonic amplitude |x1| (m)' txt || grep -q '^R|first-harmonic amplitude |x1| (m)' txt
ok $? "frf duffing: the amplitude axis is |x1| in m"
"$I" frf qzs --preset table3-1 --set Zhat=0.045 --range 0.01:3 --csv qzs.csv --plot qzs.svg --quiet > /dev/null 2>&1
labels_ok "frf qzs" qzs.svg
grep -q '^R|transmissibility Ta (1)$' txt; ok $? "frf qzs: y is the transmissibility Ta (1)"
grep -q '^H|Ω = ω/ω0 (1)$' txt; ok $? "frf qzs: x is Omega = omega/omega0 (1)"
grep -q 'Ω = √2' txt; ok $? "frf qzs: the isolation frequency sqrt(2) is marked"
grep -q '^set logscale y' qzs.gp; ok $? "frf qzs: log transmissibility axis"
"$I" frf qzs --preset table3-1 --set Zhat=0.045 --range 0.01:3 --plot qzsp.svg --plot-phase --quiet > /dev/null 2>&1
labels_ok "frf qzs --plot-phase" qzsp.svg
grep -q '^R|phase (deg)$' txt; ok $? "frf --plot-phase: a phase panel"
[ "$(grep -c '^set lmargin at screen 0.11' qzsp.gp)" -ge 1 ] \
  && [ "$(grep -c '^set rmargin at screen 0.96' qzsp.gp)" -ge 1 ]
ok $? "frf --plot-phase: fixed margins, the panels share their Omega axis"
# SI parameters: a physical frequency axis, omega0 = sqrt(kv/m) = 100 rad/s
"$I" frf qzs --set m=2 --set kv=20000 --harmonics 3 --plot si.svg --quiet > /dev/null 2>&1
labels_ok "frf qzs in SI units" si.svg
grep -q '^H|frequency f = Ω ω0/2π (Hz), ω0 = 100 rad/s$' txt; ok $? "SI run: a Hz axis with omega0 = sqrt(kv/m) = 100 rad/s"
"$I" frf qzs --harmonics 3 --plot nosi.svg --quiet > /dev/null 2>&1
svgtext nosi.svg > txt2; ! grep -q '(Hz)' txt2; ok $? "dimensionless run: no Hz axis"
"$I" optimise friction2 --preset table3-6 --set Zhat=0.045 --vars Fs:1:40 --objective peak --harmonics 1 --plot opt.svg > /dev/null 2>&1
labels_ok "optimise" opt.svg
"$I" taylor-map --orders 3 --Zhat 0.030,0.034,0.036,0.040 --xi 0.015,0.017,0.02,0.022 --harmonics 1 --plot map.svg > /dev/null 2>&1
labels_ok "taylor-map" map.svg
"$I" mount harmonic --model "$M" --axis Z --range 5:60 --plot tz.svg > /dev/null 2>&1
labels_ok "mount harmonic" tz.svg
grep -q '^H|frequency f (Hz)$' txt; ok $? "mount harmonic: frequency in Hz"
! grep -q 'mag' txt; ok $? "mount harmonic: the legend names places, not columns"
"$I" mount shock --model "$M" --plot shock.svg > /dev/null 2>&1
labels_ok "mount shock" shock.svg
grep -q '^H|time t (s)$' txt && grep -q '^R|absolute acceleration (g)$' txt
ok $? "mount shock: time in s, acceleration in g"
grep -q '^set xrange \[-' shock.gp && grep -q '^set offsets' shock.gp
ok $? "mount shock: the whole pulse in view (axis from before its start, head room)"
"$I" frf system --model "$SRC/examples/systems/two_mass_cubic.json" --harmonics 5 --plot chain.svg --quiet > /dev/null 2>&1
labels_ok "frf system" chain.svg
grep -q '^H|.*(rad/s)$' txt && grep -q '^H|.*(Hz)$' txt; ok $? "system file: rad/s and Hz axes"
grep -q '^R||x2|, first harmonic (m)$' txt; ok $? "system file: the output x2 in m on the axis"
"$I" plot qzs.csv frf.csv --label qzs --label duffing --out cmp.svg > /dev/null 2>&1
labels_ok "plot" cmp.svg
grep -q '^set lmargin at screen' cmp.gp && [ "$(grep -c '^set tmargin at screen' cmp.gp)" -eq 2 ]
ok $? "plot: both panels at the same fixed margins"
tap_done
