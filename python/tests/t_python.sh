#!/bin/sh
# python/tests/t_python.sh -- the pytest suite of the Python binding
# (python/tests, doc/python.md) as TAP, one line per pytest test.  Skipped,
# saying why, when configure did not build the binding (no Python 3
# headers or numpy: ISOCONT_PYTHON_WHY) or pytest is missing.
# Runs from the build directory (make check sets the environment).
PY=${ISOCONT_PYTHON:-/usr/bin/python3}
SRC=${top_srcdir:-.}
if [ -n "$ISOCONT_PYTHON_WHY" ]; then
  echo "1..0 # SKIP Python binding not built: $ISOCONT_PYTHON_WHY"
  exit 0
fi
if [ ! -f python/isocont/_isocont.so ]; then
  echo "1..0 # SKIP Python binding not built (no python/isocont/_isocont.so)"
  exit 0
fi
if ! "$PY" -c "import pytest" > /dev/null 2>&1; then
  echo "1..0 # SKIP pytest for $PY is missing (apt-get install python3-pytest)"
  exit 0
fi
log=python/tests/pytest.log
mkdir -p python/tests
PYTHONDONTWRITEBYTECODE=1 PYTHONPATH="$(pwd)/python" ISOCONT_CLI="$(pwd)/cli/isocont" \
ISOCONT_SRCDIR="$SRC" OPENBLAS_NUM_THREADS=1 \
  "$PY" -m pytest -p no:cacheprovider -q -rA "$SRC/python/tests" > "$log" 2>&1
rc=$?
# -rA: one "PASSED|FAILED|ERROR|SKIPPED ..." line per test in the summary
"$PY" - "$log" "$rc" <<'EOF'
import re, sys
log, rc = sys.argv[1], int(sys.argv[2])
lines = open(log, errors="replace").read().splitlines()
res = []
for l in lines:
    m = re.match(r"^(PASSED|FAILED|ERROR|XFAIL|XPASS) (\S+)(.*)$", l)
    if m:
        res.append((m.group(1), m.group(2), m.group(3)))
        continue
    m = re.match(r"^SKIPPED \[\d+\] (\S+): (.*)$", l)
    if m:
        res.append(("SKIPPED", m.group(1), m.group(2)))
print("1..%d" % max(len(res), 1))
if not res:
    print("not ok 1 - pytest ran no test (exit %d)" % rc)
    for l in lines[-40:]:
        print("# " + l)
    sys.exit(0)
bad = False
for i, (kind, name, rest) in enumerate(res, 1):
    if kind in ("PASSED", "XFAIL"):
        print("ok %d - %s" % (i, name))
    elif kind == "SKIPPED":
        print("ok %d - %s # SKIP %s" % (i, name, rest))
    else:
        bad = True
        print("not ok %d - %s%s" % (i, name, rest))
if bad or rc not in (0, 5):
    for l in lines[-80:]:
        print("# " + l)
EOF
