#!/bin/sh
# tests/t_interrupt.sh -- output safety: SIGINT/SIGTERM stop the
# long runs cleanly (exit 130 / 143, what was finished is written, JSON
# "status": "interrupted"), every file left is complete, no temporary
# .NAME.XXXXXX is left behind, and a failing write leaves no file (and
# keeps an older file of that name).  TAP.
# Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
. "$(dirname "$0")/tap.sh"
command -v python3 > /dev/null 2>&1 || { echo "1..0 # SKIP python3 not found"; exit 0; }
tap_tmpdir t_interrupt

# Background jobs of a non-interactive shell start with SIGINT ignored,
# which isocont (rightly) keeps; start them through python3 with SIGINT
# at its default so that the test can send it.
bg_run () {   # bg_run ARGS... -> $pid
  python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$ISOCONT" "$@" > out.txt 2> err.txt &
  pid=$!
}

# interrupt SIG DELAY: sends SIG after DELAY s (if still running), waits at
# most 40 s more (then SIGKILL), sets $rc.
interrupt () {
  sig=$1
  # wait (at most 30 s) until isocont itself runs with its handlers for
  # SIGINT and SIGTERM installed (SigCgt bits 0x2 and 0x4000), so that a
  # slow start on a loaded machine (python3, the libtool wrapper) does not
  # receive the signal instead
  i=0
  while [ $i -lt 300 ]; do
    cgt=$(awk '/^SigCgt:/ { print $2 }' /proc/"$pid"/status 2> /dev/null)
    [ -n "$cgt" ] || break
    [ $((0x$cgt & 0x4002)) -eq $((0x4002)) ] && break
    sleep 0.1
    i=$((i + 1))
  done
  sleep "$2"
  if kill -0 "$pid" 2> /dev/null; then running=0; else running=1; fi
  kill -"$sig" "$pid" 2> /dev/null
  ( sleep 40; kill -KILL "$pid" 2> /dev/null ) > /dev/null 2>&1 &
  dog=$!
  wait "$pid"
  rc=$?
  kill "$dog" 2> /dev/null
  wait "$dog" 2> /dev/null
  ok $running "$3: still running when SIG$sig was sent"
}

# check CSV JSON KEY: one python3 run (they are slow to start on a loaded
# machine) sets rows, status, value: rows the data rows of CSV if it is
# complete (a header, every row with the header's column count, the last
# line ends with a newline; 0 rows if the signal came before the first
# point) else "bad", status the JSON's "status" ("bad" if it does not
# parse), value its KEY ("-" if none).
cat > check.py <<'EOF'
import json, sys
def rows(path):
    try:
        d = open(path, newline="").read()
    except OSError:
        return "bad"
    lines = d.split("\n")[:-1]
    if not d.endswith("\n") or not lines:
        return "bad"
    nc = lines[0].count(",")
    # (message fields of the history contain no commas here)
    if any(l.count(",") != nc for l in lines[1:]):
        return "bad"
    return str(len(lines) - 1)
try:
    j = json.load(open(sys.argv[2]))
    st, v = j.get("status", "-"), j.get(sys.argv[3], "-")
except (OSError, ValueError):
    st, v = "bad", "-"
print(rows(sys.argv[1]), st, v)
EOF
check () {
  set -- $(python3 "$tmp/check.py" "$@")
  rows=$1; status=$2; value=$3
}
num () { [ "$1" -eq "$1" ] 2> /dev/null; }

no_temps () {   # no temporary .NAME.XXXXXX left in the directory
  [ -z "$(ls -A | grep -E '^\..+\.[A-Za-z0-9]{6}$')" ]
}

# ---- frf: SIGINT during a slow trace --------------------------------------
mkdir frf && cd frf || exit 1
bg_run frf friction1 --harmonics 15 --ds-max 0.001 --max-points 100000 \
  --csv f.csv --json f.json --plot f.svg --quiet
interrupt INT 1 "frf friction1 H=15"
[ "$rc" -eq 130 ]; ok $? "frf: SIGINT exits 130 (got $rc)"
check f.csv f.json points
num "$rows"; ok $? "frf: the CSV is complete ($rows rows)"
[ "$status" = interrupted ]
ok $? "frf: the JSON parses and says \"status\": \"interrupted\""
[ "$value" = "$rows" ]; ok $? "frf: JSON points ($value) = CSV rows ($rows)"
grep -q "isocont frf: interrupted by signal, wrote $rows points" err.txt
ok $? "frf: says 'interrupted by signal, wrote $rows points'"
[ -s f.gp ] && grep -q "^EOD" f.gp; ok $? "frf: the gnuplot script is complete"
if grep -q "gnuplot not found" err.txt; then
  ok 0 "frf: # SKIP gnuplot not installed"
else
  [ -s f.svg ] && grep -q "</svg>" f.svg; ok $? "frf: the rendered SVG is complete"
fi
no_temps; ok $? "frf: no temporary file left"
cd .. || exit 1

# ---- frf: SIGTERM ----------------------------------------------------------
mkdir term && cd term || exit 1
bg_run frf friction1 --harmonics 15 --ds-max 0.001 --max-points 100000 \
  --csv t.csv --json t.json --quiet
interrupt TERM 1 "frf (SIGTERM)"
[ "$rc" -eq 143 ]; ok $? "frf: SIGTERM exits 143 (got $rc)"
check t.csv t.json points
num "$rows" && [ "$value" = "$rows" ]
ok $? "frf: after SIGTERM the CSV is complete ($rows rows)"
[ "$status" = interrupted ]; ok $? "frf: after SIGTERM the JSON says interrupted"
no_temps; ok $? "frf (SIGTERM): no temporary file left"
cd .. || exit 1

# ---- sweep: SIGINT between cells -------------------------------------------
mkdir sweep && cd sweep || exit 1
bg_run sweep friction1 --param xi=0.01:0.05:8 --param Fs_hat=0.1:0.5:8 \
  --harmonics 15 --quiet --csv s.csv --json s.json
interrupt INT 1 "sweep friction1 64 cells"
[ "$rc" -eq 130 ]; ok $? "sweep: SIGINT exits 130 (got $rc)"
check s.csv s.json cells_done
num "$rows"; ok $? "sweep: the CSV is complete ($rows rows)"
[ "$rows" = 64 ]; ok $? "sweep: one row per cell (64)"
done_cells=$value
[ "$status" = interrupted ] && num "$done_cells"
ok $? "sweep: the JSON parses and says interrupted ($done_cells cells done)"
stopped=$(grep -c "stopped by request" s.csv)
num "$done_cells" && [ "$done_cells" -lt 64 ] \
  && [ $((done_cells + stopped)) -eq 64 ]
ok $? "sweep: cells not computed are marked in the CSV ($stopped)"
grep -q "isocont sweep: interrupted by signal, wrote $done_cells cells" err.txt
ok $? "sweep: says 'interrupted by signal, wrote $done_cells cells'"
no_temps; ok $? "sweep: no temporary file left"
cd .. || exit 1

# ---- folds: SIGINT during a fold curve -------------------------------------
mkdir folds && cd folds || exit 1
bg_run folds duffing --set zeta=0.05 --harmonics 9 --param F --range 0.001:0.5 \
  --ds 0.0002 --ds-max 0.0002 --max-points 100000 --csv d.csv --json d.json \
  --quiet
interrupt INT 1 "folds duffing H=9 (about 39 000 points)"
[ "$rc" -eq 130 ]; ok $? "folds: SIGINT exits 130 (got $rc)"
check d.csv d.json param
num "$rows"; ok $? "folds: the CSV is complete ($rows rows)"
[ "$status" = interrupted ]; ok $? "folds: the JSON parses and says interrupted"
grep -q "isocont folds: interrupted by signal, wrote $rows fold-curve points" err.txt
ok $? "folds: says 'interrupted by signal, wrote $rows fold-curve points'"
grep -q '"stopped by request"' d.json
ok $? "folds: the map stopped inside a curve (a curve's status is 'stopped by request')"
no_temps; ok $? "folds: no temporary file left"
cd .. || exit 1

# ---- taylor-map: SIGINT between cells --------------------------------------
mkdir map && cd map || exit 1
bg_run taylor-map --Zhat 0.01:0.05:40 --xi 0.01:0.03:40 --harmonics 9 \
  --quiet --csv m.csv --json m.json --plot m.png
interrupt INT 1 "taylor-map 1600 cells"
[ "$rc" -eq 130 ]; ok $? "taylor-map: SIGINT exits 130 (got $rc)"
check m.csv m.json cells_done
[ "$rows" = 1600 ]; ok $? "taylor-map: the CSV is complete, one row per cell ($rows)"
[ "$status" = interrupted ] && num "$value" && [ "$value" -lt 1600 ]
ok $? "taylor-map: the JSON parses and says interrupted ($value cells done)"
no_temps; ok $? "taylor-map: no temporary file left"
cd .. || exit 1

# ---- optimise: SIGINT between evaluations ----------------------------------
mkdir opt && cd opt || exit 1
bg_run optimise qzs --vars xi:0.01:0.1,Zhat:0.01:0.05 --objective peak \
  --eval trace --maxeval 5000 --multistart 10 --harmonics 15 --quiet \
  --history h.csv --json o.json --csv o.csv
interrupt INT 1 "optimise qzs"
[ "$rc" -eq 130 ]; ok $? "optimise: SIGINT exits 130 (got $rc)"
check h.csv o.json evaluations
num "$rows"; ok $? "optimise: the history is complete ($rows evaluations)"
[ "$status" = interrupted ]; ok $? "optimise: the JSON parses and says interrupted"
[ "$value" = "$rows" ]; ok $? "optimise: JSON evaluations ($value) = history rows"
check o.csv o.json evaluations
num "$rows"; ok $? "optimise: the FRF of the best design so far is complete"
no_temps; ok $? "optimise: no temporary file left"
cd .. || exit 1

# ---- a failing write leaves no file ----------------------------------------
mkdir io && cd io || exit 1
"$ISOCONT" frf duffing --quiet --csv keep.csv > /dev/null 2>&1
cp keep.csv keep.orig
# a file-size limit of 4 blocks, 2 or 4 KiB (512- or 1024-byte blocks by
# shell): above the JSON, below the CSV (SIGXFSZ ignored: write() fails
# with EFBIG)
( trap '' XFSZ; ulimit -f 4; exec "$ISOCONT" frf duffing --quiet --csv big.csv \
    --json small.json ) > /dev/null 2> err.txt
rc=$?
[ "$rc" -eq 3 ]; ok $? "a write error (EFBIG) exits 3 (got $rc)"
[ ! -e big.csv ]; ok $? "a failed CSV write leaves no file"
check keep.csv small.json points
[ "$status" = ok ]; ok $? "the other output is still written"
( trap '' XFSZ; ulimit -f 2; exec "$ISOCONT" frf duffing --quiet --csv keep.csv ) \
  > /dev/null 2>&1
[ $? -eq 3 ] && cmp -s keep.csv keep.orig
ok $? "a failed rewrite keeps the older file intact"
"$ISOCONT" frf duffing --quiet --csv nodir/x.csv > /dev/null 2>&1
[ $? -eq 3 ] && [ ! -e nodir ]; ok $? "an output in a missing directory exits 3"
"$ISOCONT" frf duffing --quiet --csv /dev/full > /dev/null 2> err.txt
[ $? -eq 3 ] && grep -q "No space left" err.txt
ok $? "a device is written in place: /dev/full gives ENOSPC, exit 3"
no_temps; ok $? "no temporary file left after the failures"
cd .. || exit 1

tap_done
