#!/bin/sh
# bench/bench_fe.sh -- condensed systems on FE beam models (doc/systems.md,
# "Condensed systems"; doc/methods.md, "Condensation of the linear DOFs"):
# examples/fe/beam.py writes a cantilever beam of n DOFs as Matrix Market
# files with 2 cubic contacts; isocont frf (H 7, Hill stability at every
# point, the range of the file) runs it condensed.  Prints a table of n,
# points, wall time, time per point and peak memory, and the peak Omega.
# FULL=N also runs the full (uncondensed) system for n <= N (slow: the
# dense HB Jacobian has (n (H + 1))^2 entries).
# Usage, from the build directory: sh bench/bench_fe.sh [N1 N2 ...]
# (default n = 250 500 1000 2000; even n).
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
GEN=$here/../examples/fe/beam.py
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench_fe.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
sizes=${*:-250 500 1000 2000}

field () {   # field FILE.json KEY -> the value of a top-level number
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d$2)" \
    "$1" 2>/dev/null || echo NaN
}
run () {   # run N MODE
  n=$1; mode=$2; d=$tmp/n$n
  [ -f "$d/beam.json" ] || python3 "$GEN" $((n / 2)) -o "$d" || return 1
  /usr/bin/time -f "%e %M" -o "$d/$mode.time" "$ISOCONT" frf system \
    --model "$d/beam.json" --harmonics 7 --condense "$mode" --quiet \
    --json "$d/$mode.json" > /dev/null 2> "$d/$mode.err"
  set -- $(cat "$d/$mode.time" | tail -1)
  pts=$(field "$d/$mode.json" "['points']")
  wpk=$(field "$d/$mode.json" "['peak']['Omega']")
  unk=$(field "$d/$mode.json" "['condense']['unknown_dofs']")
  awk -v n="$n" -v m="$mode" -v t="$1" -v kb="$2" -v p="$pts" -v w="$wpk" \
      -v u="$unk" 'BEGIN { printf "%7d %-5s %8s %6d %9.2f %10.4f %8.0f  %s\n",
      n, m, u, p, t, (p > 0 ? t / p : 0), kb / 1024, w }'
}
printf "%7s %-5s %8s %6s %9s %10s %8s  %s\n" n mode unknowns points time_s \
  s_per_pt RSS_MB peak_Omega
for n in $sizes; do
  run "$n" on
  if [ -n "$FULL" ] && [ "$n" -le "$FULL" ]; then run "$n" off; fi
done
