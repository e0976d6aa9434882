#!/bin/sh
# bench/bench_si_scale.sh -- automatic continuation scaling on the two-mass
# Jenkins chain in SI units (examples/systems/two_mass_jenkins_si.json,
# doc/systems.md, "Automatic continuation scaling"): the wall-clock and
# CPU time of isocont frf at the defaults and of the hand-tuned run
# (--ds-max 5 --samples 256), the relative difference of their peaks, and
# the targets: the default run within 2 s of CPU, its peak A1 equal to
# the tuned one to 1e-6.  BEFORE=1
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
  /usr/bin/time -f '%U %S' -o "$tmp/$name.cpu" \
    "$ISOCONT" frf system --model "$F" --quiet --json "$tmp/$name.json" "$@" \
    > /dev/null 2>&1
  st=$?
  t1=$(now)
  cpu=$(awk '{ print $1 + $2 }' "$tmp/$name.cpu")
  pts=$(awk -F'[:,]' '/"points":/ { print $2 + 0; exit }' "$tmp/$name.json")
  nt=$(awk -F'[:,]' '/"samples":/ { print $2 + 0; exit }' "$tmp/$name.json")
  printf '%-8s %8.2f s wall %6.2f s CPU  exit %d  %4s points  %5s samples  peak Omega, A1 = %s\n' \
    "$name" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$cpu" "$st" "$pts" "$nt" \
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
  printf "peak difference default vs tuned: A1 %.2e, Omega %.2e (relative)\n", da, dw;
  printf "target A1 difference <= 1e-6: %s\n", da <= 1e-6 ? "met" : "NOT met" }'
awk '{ printf "target default run <= 2 s CPU: %s (%.2f s)\n", $1 + $2 <= 2 ? "met" : "NOT met", $1 + $2 }' "$tmp/default.cpu"
