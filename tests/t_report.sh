#!/bin/sh
# tests/t_report.sh -- isocont plot and isocont report: the overlay plot
# script, the HTML report's content (tables, images, command lines, version,
# no network references) and, in headless chromium, that the page renders
# with every image loaded and every table present.  TAP.
# Runs from the build directory; $ISOCONT overrides the binary, $CHROMIUM the
# browser.  Without chromium the browser checks are reported as # SKIP
# (install it with: apt-get install -y chromium).
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
srcdir=${srcdir:-.}
case $srcdir in /*) ;; *) srcdir=$(pwd)/$srcdir ;; esac
MOUNT=$srcdir/examples/mount/thesis_table2.json
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_report
have_gnuplot=0
"$ISOCONT" plot --help | grep -q 'usage: isocont plot'; ok $? "plot --help prints its usage"
"$ISOCONT" report --help | grep -q 'usage: isocont report'; ok $? "report --help prints its usage"

# ---- isocont plot: two Duffing FRFs overlaid ---------------------------
"$ISOCONT" frf duffing --set zeta=0.05 --harmonics 1 --csv a.csv --quiet 2> err.txt
ok $? "frf duffing zeta=0.05 (input of plot)"
"$ISOCONT" frf duffing --set zeta=0.02 --harmonics 1 --csv b.csv --quiet 2> err.txt
ok $? "frf duffing zeta=0.02 (input of plot)"
"$ISOCONT" plot a.csv b.csv --label 'zeta 0.05' --label 'zeta 0.02' --out cmp.png > out.txt 2> err.txt
ok $? "plot a.csv b.csv --out cmp.png exits 0"
[ -s cmp.gp ]; ok $? "plot writes the gnuplot script cmp.gp"
grep -q "title 'zeta 0.05'" cmp.gp && grep -q "title 'zeta 0.02'" cmp.gp
ok $? "the script carries both labels"
grep -q 'set logscale y' cmp.gp && grep -q "phase (deg)" cmp.gp
ok $? "two panels: log-scale amplitude and phase"
# every fold of the CSVs appears as a marked point: count the rows of the
# fold blocks of panel 0 against the CSV event column
want=$(cat a.csv b.csv | grep -c ',fold$')
got=$(awk '/^\$f[0-9]+_0 << EOD/ {on=1; next} /^EOD/ {on=0} on && $1 != "NaN" {c++} END {print c+0}' cmp.gp)
[ "$want" -ge 2 ] && [ "$got" = "$want" ]
ok $? "folds marked in the plot = folds in the CSVs ($got vs $want)"
# unstable (dashed) segments exist exactly when the CSV has stable = 0
ua=$(awk -F, 'NR > 1 && $5 == 0' a.csv | wc -l)
gu=$(awk '/^\$u0_0 << EOD/ {on=1; next} /^EOD/ {on=0} on && $1 != "NaN" {c++} END {print c+0}' cmp.gp)
[ "$ua" -gt 0 ] && [ "$gu" -ge "$ua" ]; ok $? "unstable points of a.csv drawn dashed ($gu >= $ua)"
if grep -q '^wrote cmp.png' out.txt; then
  have_gnuplot=1
  [ -s cmp.png ] && head -c 4 cmp.png | od -c | grep -q 'P   N   G'
  ok $? "gnuplot rendered cmp.png"
else
  grep -q 'gnuplot not found' out.txt; ok $? "without gnuplot, plot says only the script was written"
fi
"$ISOCONT" plot a.csv --out cmp.jpg > /dev/null 2> err.txt; [ $? -eq 1 ] && [ -s err.txt ]
ok $? "plot rejects an unknown image type (exit 1)"
"$ISOCONT" plot missing.csv --out x.png > /dev/null 2> err.txt; [ $? -eq 1 ] && [ -s err.txt ]
ok $? "plot: a missing CSV is an input error (exit 1)"
printf 'x,y\n1,2\n' > bad.csv
"$ISOCONT" plot bad.csv --out x.png > /dev/null 2> err.txt; [ $? -eq 1 ] && grep -q Omega err.txt
ok $? "plot: CSV without the FRF columns is rejected, naming them"

# ---- isocont report ----------------------------------------------------
"$ISOCONT" report --out rep --model duffing --set zeta=0.05 --harmonics 3 \
  --mount "$MOUNT" > out.txt 2> err.txt
st=$?
ok $st "report --model duffing --mount thesis_table2.json exits 0"
[ $st -eq 0 ] || diag err.txt
H=rep/index.html
[ -s $H ]; ok $? "report writes rep/index.html"
! grep -qi 'http://\|https://' $H; ok $? "index.html has no http:// or https:// reference"
! grep -qi '<link\|src="//\|url(' $H; ok $? "no external stylesheets or protocol-relative URLs"
for t in table-settings table-params table-peaks table-folds table-bifurcations \
         table-stability table-modal table-harmonic; do
  grep -q "<table id=\"$t\"" $H; ok $? "table $t present"
done
v=$("$ISOCONT" --version | sed 's/^isocont //')
grep -q "isocont $v" $H; ok $? "page states the version ($v)"
grep -q '<pre class="cmd">isocont frf duffing --set zeta=0.05 --harmonics 3' $H
ok $? "page shows the exact frf command line"
grep -q '<pre class="cmd">isocont mount modal --model' $H; ok $? "page shows the mount command line"
# the natural frequencies in the table are those of the modal JSON (Table 2-4)
freqs=$(sed -n '/<table id="table-modal"/,/<\/table>/s|^<tr><td>[1-6]</td><td>\([0-9.]*\)</td>.*|\1|p' $H | tr '\n' ' ')
echo "$freqs" | awk '{ split("10.474 11.401 13.983 24.078 24.799 25.080", t, " ");
  bad = (NF != 6); for (i = 1; i <= NF; i++) { d = $i / t[i] - 1; if (d < 0) d = -d; if (d > 1e-4) bad = 1 }
  exit bad }'
ok $? "modal table holds Table 2-4 to 0.01 % ($freqs)"
# the folds in the table are the folds of frf.json, to its printed digits
f1=$(sed -n 's/.*"folds": *\[ *{[^}]*"Omega": *\([0-9.e+-]*\).*/\1/p' rep/frf.json | head -n 1)
[ -z "$f1" ] && f1=$(tr -d '\n ' < rep/frf.json | sed -n 's/.*"folds":\[{[^}]*"Omega":\([0-9.e+-]*\).*/\1/p')
f1t=$(printf '%.10g' "$f1")
[ -n "$f1" ] && grep -q "<td>$f1t</td>" $H; ok $? "fold Omega of frf.json ($f1t) in the folds table"
nimg=$(grep -o '<img src="[^"]*"' $H | wc -l)
missing=0
for f in $(grep -o '<img src="[^"]*"' $H | sed 's/<img src="//; s/"$//'); do
  [ -s "rep/$f" ] || missing=1
done
ok $missing "every <img> of the page exists beside it ($nimg images)"
if [ $have_gnuplot -eq 1 ]; then
  [ "$nimg" -eq 3 ]; ok $? "three plots with gnuplot (frf, T_a/phase, mount harmonic)"
else
  skip "three plots" "gnuplot not installed"
fi
"$ISOCONT" report --model duffing > /dev/null 2> err.txt; [ $? -eq 1 ] && [ -s err.txt ]
ok $? "report without --out is a usage error"
"$ISOCONT" report --out rep2 --model nosuchmodel > /dev/null 2> err.txt; [ $? -eq 1 ] && [ -s err.txt ]
ok $? "report with an unknown model is a usage error"

# a long command line: 70 --set options (the child frf run once lost the
# arguments past 127, its --csv/--json/--plot among them)
sets=""
i=0
while [ $i -lt 70 ]; do sets="$sets --set zeta=0.0$((i % 5 + 1))"; i=$((i + 1)); done
# shellcheck disable=SC2086
"$ISOCONT" report --out rep70 --harmonics 1 $sets > out.txt 2> err.txt
st=$?
ok $st "report with 70 --set options exits 0"
[ $st -eq 0 ] || diag err.txt
[ -s rep70/frf.csv ] && [ -s rep70/frf.json ] && [ -s rep70/frf.gp ]
ok $? "report with 70 --set options: the frf run keeps --csv, --json and --plot"
c=$(grep '<pre class="cmd">isocont frf duffing' rep70/index.html | head -n 1)
[ "$(echo "$c" | grep -o -- '--set zeta' | wc -l)" -eq 70 ] && echo "$c" | grep -q -- '--plot rep70/frf\.png --quiet'
ok $? "the page's frf command line has all 70 settings and the output options"
[ "$(grep -o -- '--set zeta' rep70/index.html | wc -l)" -ge 210 ]
ok $? "the page's own command line lists all 70 settings too"

# ---- the page in headless chromium -------------------------------------
B=${CHROMIUM:-}
if [ -z "$B" ]; then
  for c in chromium chromium-browser google-chrome; do
    if command -v $c > /dev/null 2>&1; then B=$(command -v $c); break; fi
  done
fi
if [ -z "$B" ]; then
  for t in "page loads in chromium" "every image loads" "every table rendered" "screenshot"; do
    skip "$t" "chromium not installed (apt-get install -y chromium)"
  done
else
  prof=$(mktemp -d "$tmp/prof.XXXXXX")
  run_chromium () {
    timeout 120 "$B" --headless --no-sandbox --disable-gpu --disable-quic \
      --no-first-run --disable-background-networking --disable-component-update \
      --disable-sync --disable-dev-shm-usage --user-data-dir="$prof" "$@" 2> chromium.err
  }
  run_chromium --dump-dom "file://$tmp/$H" > dom.html
  grep -q '<body' dom.html; ok $? "page loads in chromium (--dump-dom)"
  [ -s dom.html ] || diag chromium.err | tail -n 5
  grep -q 'data-images="ok"' dom.html && grep -q "data-nimages=\"$nimg\"" dom.html
  ok $? "every image loads (complete and naturalWidth > 0 for all $nimg)"
  grep -q 'data-ntables="8"' dom.html; ok $? "every table rendered (8 in the DOM)"
  run_chromium --screenshot="$tmp/shot.png" --window-size=1000,3000 "file://$tmp/$H" > /dev/null
  [ -s shot.png ]; ok $? "chromium renders a screenshot of the page"
fi
tap_done
