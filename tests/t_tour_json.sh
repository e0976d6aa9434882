#!/bin/sh
# tests/t_tour_json.sh -- every command of the README's tour ("A 5-minute
# tour"; plot and report, which read the others' files, left out), and the
# demo (isocont frf), run with --json (their --plot and --csv dropped): no
# JSON reports a maximum on a range end as exact.  Checked on every object
# with "exact": "at_range_end" must not be true where "exact" is, and an
# exact peak's Omega must lie inside the run's "range" (W0 < Omega < W1).
# TAP; skips without python3.  Runs from the build directory; $ISOCONT
# overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
top=$here/..
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
if ! command -v python3 > /dev/null 2>&1; then
  skip "tour JSON" "python3 not found"
  tap_done
fi
tap_tmpdir t_tour_json
# the tour's commands, from the README's code block
sed -n '/^## A 5-minute tour/,/^```$/p' "$top/README.md" | sed -n '/^```sh$/,/^```$/p' \
  | grep '^\./cli/isocont ' | sed 's/#.*$//; s|^\./cli/isocont ||' \
  | grep -v -E '^(plot|report) ' > cmds.txt
echo "frf" >> cmds.txt
[ "$(wc -l < cmds.txt)" -ge 8 ]
ok $? "README tour: $(wc -l < cmds.txt) commands"
k=0
# run in the temporary directory (the demo writes out/), the example
# files reached as from the source directory
ln -s "$top/examples" examples
while read -r line; do
  k=$((k + 1))
  # shellcheck disable=SC2086
  set -- $(echo "$line" | sed -E 's/ --(plot|csv) [^ ]+//g')
  "$ISOCONT" "$@" --json "$tmp/t$k.json" --quiet > "$tmp/o$k.txt" 2>&1 \
    || "$ISOCONT" "$@" --json "$tmp/t$k.json" > "$tmp/o$k.txt" 2>&1
  st=$?
  if [ $st -ne 0 ] || [ ! -s "$tmp/t$k.json" ]; then
    ok 1 "$line: exit $st"; diag "$tmp/o$k.txt"; continue
  fi
  python3 - "$tmp/t$k.json" > "$tmp/p$k.txt" 2>&1 <<'PY'
import json, sys
root = json.load(open(sys.argv[1]))
bad, n = [], 0
def walk(o, rng, path):
    global n
    if isinstance(o, dict):
        r = o.get("range")
        if isinstance(r, list) and len(r) == 2 and all(isinstance(x, (int, float)) for x in r):
            rng = r
        if "exact" in o:
            n += 1
            if o.get("exact") is True and o.get("at_range_end") is True:
                bad.append(path + ": exact and at_range_end")
            w = o.get("Omega")
            if o.get("exact") is True and rng and isinstance(w, (int, float)):
                a, b = rng; tol = 1e-9 * (b - a)
                if not (a + tol < w < b - tol):
                    bad.append("%s: exact peak at Omega %g on the range end %s" % (path, w, rng))
        for k, v in o.items():
            walk(v, rng, path + "." + k)
    elif isinstance(o, list):
        for i, v in enumerate(o):
            walk(v, rng, "%s[%d]" % (path, i))
walk(root, None, "")
print("%d peak object(s), %d bad %s" % (n, len(bad), "; ".join(bad[:3])))
sys.exit(1 if bad else 0)
PY
  ok $? "$line: $(tail -n 1 "$tmp/p$k.txt")"
done < cmds.txt
tap_done
