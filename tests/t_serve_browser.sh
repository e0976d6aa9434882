#!/bin/sh
# tests/t_serve_browser.sh -- the page of isocont serve in headless
# chromium (tests/browser/serve_tour.js, over the DevTools protocol on a
# pipe: node and chromium only, no npm package): slider -> redrawn FRF
# with a new peak, a pinned curve, the mount designer on
# examples/mount/thesis_table2.json with a stiffness changed, an
# optimisation started and stopped.  Screenshots in the test's folder
# (SERVE_TOUR_OUT=DIR copies them there, e.g. doc/tour).  TAP; skipped,
# saying why, without libmicrohttpd, node or chromium.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_serve_browser
why=""
"$ISOCONT" serve --help 2>/dev/null | grep -q "Not built" && why="isocont built without libmicrohttpd (apt-get install -y libmicrohttpd-dev)"
NODE=$(command -v node || command -v nodejs)
[ -n "$why" ] || [ -n "$NODE" ] || why="node not installed (apt-get install -y nodejs)"
CHROMIUM=""
for c in chromium chromium-browser google-chrome; do
  command -v $c > /dev/null 2>&1 && { CHROMIUM=$(command -v $c); break; }
done
[ -n "$why" ] || [ -n "$CHROMIUM" ] || why="chromium not installed (apt-get install -y chromium)"
if [ -n "$why" ]; then
  skip "the designer page in headless chromium" "$why"
  tap_done; exit 0
fi
mkdir -p start/examples/mount shots
cp "$SRC/examples/mount/thesis_table2.json" start/examples/mount/
(cd start && exec "$ISOCONT" serve --port 0 --quiet > ../serve.out 2> ../serve.err) &
pid=$!
i=0
while [ $i -lt 100 ] && ! grep -q 'http://' serve.out 2> /dev/null; do sleep 0.1; i=$((i + 1)); done
url=$(sed -n 's|.*\(http://127.0.0.1:[0-9]*/\).*|\1|p' serve.out)
[ -n "$url" ]; ok $? "serve --port 0 prints its address"
CHROMIUM=$CHROMIUM "$NODE" "$SRC/tests/browser/serve_tour.js" "$url" "$(pwd)/shots" > tour.tap 2>&1
r=$?
while IFS= read -r line; do
  case $line in
    "ok "*) ok 0 "${line#ok * - }" ;;
    "not ok "*) ok 1 "${line#not ok * - }" ;;
  esac
done < tour.tap
grep '^#' tour.tap
[ $r -eq 0 ]; ok $? "the browser scenario passes (every step above)"
[ $r -eq 0 ] || { diag tour.tap; diag serve.err; }
kill $pid 2> /dev/null; wait $pid 2> /dev/null
[ -f shots/serve-isolator.png ] && [ -f shots/serve-mount.png ] && [ -f shots/serve-optimiser.png ]
ok $? "screenshots of the three views"
if [ -n "$SERVE_TOUR_OUT" ]; then cp shots/serve-*.png "$SERVE_TOUR_OUT"/; fi
tap_done
