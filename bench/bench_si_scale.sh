#!/bin/sh
# bench/bench_si_scale.sh -- automatic continuation scaling on the two-mass
# Jenkins chain in SI units (examples/systems/two_mass_jenkins_si.json,
# doc/systems.md, "Automatic continuation scaling"): the wall-clock time
# of isocont frf at the defaults and of the hand-tuned run (--ds-max 5
# --samples 256), and the relative difference of their peaks.  BEFORE=1
# also runs the unscaled settings of the earlier defaults (--ds-max 0.15
# --samples 1024: about 10 minutes, limited to $BEFORE_MAX s).
# Usage, from the build directory: sh bench/bench_si_scale.sh
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
F=${SYSTEM_FILE:-$here/../examples/systems/two_mass_jenkins_si.json}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench_si_scale.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

now () { date +%s.%N; }
peak () {   # peak FILE.json -> "Omega A1"
  awk '/^  "peak": \{/ { p = 1 }
       p && /"Omega":/ { gsub(/[",]/, ""); w = $2 }
       p && /"A1":/ { gsub(/[",]/, ""); print w, $2; exit }' "$1"
}
run () {   # run NAME ARGS...: prints NAME, time, points, samples, peak
  name=$1; shift
  t0=$(now)
  "$ISOCONT" frf system --model "$F" --quiet --json "$tmp/$name.json" "$@" \
    > /dev/null 2>&1
  st=$?
  t1=$(now)
  pts=$(awk -F'[:,]' '/"points":/ { print $2 + 0; exit }' "$tmp/$name.json")
  nt=$(awk -F'[:,]' '/"samples":/ { print $2 + 0; exit }' "$tmp/$name.json")
  printf '%-8s %8.2f s  exit %d  %4s points  %5s samples  peak Omega, A1 = %s\n' \
    "$name" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$st" "$pts" "$nt" \
    "$(peak "$tmp/$name.json")"
}

echo "# $F"
run default
run tuned --ds-max 5 --samples 256
if [ "${BEFORE:-0}" = 1 ]; then
  run before --ds-max 0.15 --samples 1024 --max-points 100000 &
  pid=$!
  ( sleep "${BEFORE_MAX:-900}"; kill -INT $pid 2> /dev/null ) &
  wait $pid
fi
peak "$tmp/default.json" > "$tmp/d"; peak "$tmp/tuned.json" > "$tmp/t"
paste "$tmp/d" "$tmp/t" | awk '{ dw = ($1 - $3) / $3; da = ($2 - $4) / $4;
  if (dw < 0) dw = -dw; if (da < 0) da = -da;
  printf "peak difference default vs tuned: A1 %.2e, Omega %.2e (relative)\n", da, dw }'
