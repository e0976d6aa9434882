#!/bin/sh
# bench/bench_serve.sh [N] -- slider -> redrawn FRF latency of isocont
# serve (target: under 100 ms on the 2-core machine for Duffing H 7 and
# QZS H 5), measured in headless chromium by bench/bench_serve.js, and
# the same FRFs run by the CLI alone for comparison.  Run from the build
# tree after make; needs node and chromium.
N=${1:-15}
SRC=$(cd "$(dirname "$0")/.." && pwd)
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
LIBTOOL=${LIBTOOL:-$(pwd)/libtool}
tmp=$(mktemp -d); trap 'kill $pid 2> /dev/null; rm -rf "$tmp"' EXIT
(cd "$tmp" && exec "$ISOCONT" serve --port 0 --quiet > serve.out 2> serve.err) &
pid=$!
i=0; while [ $i -lt 100 ] && ! grep -q http:// "$tmp/serve.out" 2> /dev/null; do sleep 0.1; i=$((i + 1)); done
url=$(sed -n 's|.*\(http://127.0.0.1:[0-9]*/\).*|\1|p' "$tmp/serve.out")
echo "isocont serve at $url; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
node "$SRC/bench/bench_serve.js" "$url" "$N"
# the job alone: CPU time of the child the server runs (process start
# included; on a loaded machine the wall time is this divided by the CPU
# share the job gets)
if command -v perf > /dev/null 2>&1 && perf stat -e task-clock true > /dev/null 2>&1; then
  for run in "frf duffing --harmonics 7" "frf qzs --preset table3-1 --harmonics 5"; do
    (cd "$tmp" && "$ISOCONT" $run --csv /dev/null --quiet > /dev/null 2>&1)
    echo "job CPU time, isocont $run:"
    (cd "$tmp" && "$LIBTOOL" --mode=execute perf stat -r 5 -e task-clock "$ISOCONT" $run --csv /dev/null --quiet 2>&1 \
      | grep -E 'task-clock|elapsed' | sed 's/^ */  /') || true
  done
fi
