#!/bin/sh
# tests/t_checks_cli.sh -- the run-time checks of isocont frf (doc/methods.md,
# "Run-time checks") on the cases independent shooting found wrong:
#   - Duffing with an even --harmonics (2, 4) on the odd-harmonic branch:
#     saddles between the folds reported stable, spurious NS: the Liouville,
#     structure and event checks fail on that branch, a warning on stderr,
#     exit 0; --strict exits 2; H = 3 and 7 pass
#     Liouville, structure, event and aliasing everywhere (H = 7: every
#     check, --strict exits 0);
#   - zeta 0.01, F 2, H 9: the NS reported at Omega 0.80844 (impossible for
#     one damped DOF: the pair's |mu|^2 = exp(-2 zeta T) < 1; the truth is a
#     pitchfork at 0.79653) fails Liouville or structure at that point;
#   - zeta 0.002, F 2, H 9: the point at Omega 0.838021 flagged stable
#     (max |mu| = 1.896 by shooting) fails its check;
#   - with --strict the CSV has a 'checks' column (ok or the failed names)
#     when a check failed, the JSON always "checks": {"passed", "failed",
#     "worst"}.
# TAP.  Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_checks_cli
if ! command -v python3 > /dev/null 2>&1; then
  skip "checks" "python3 not found"
  tap_done
fi
# py NAME SCRIPT ARGS...: a python3 check, exit status 0 = pass
py () {
  name=$1; shift
  python3 - "$@" > py.txt 2>&1
  st=$?
  ok $st "$name: $(tail -n 1 py.txt)"
  [ $st -eq 0 ] || diag py.txt
}

# ---- even H on the odd-harmonic Duffing branch -----------------------------
for H in 2 4; do
  expect 0 "frf duffing --harmonics $H (exit 0 without --strict)" -- \
    frf duffing --harmonics $H --quiet --json e$H.json
  grep -q 'warning: run-time checks failed: liouville' err.txt
  ok $? "H = $H: the Liouville failure is warned on stderr"
  expect 2 "frf duffing --harmonics $H --strict exits 2" -- \
    frf duffing --harmonics $H --quiet --strict --csv e$H.csv
  py "H = $H: liouville, structure and event fail on the saddle branch" e$H.json e$H.csv <<'EOF'
import csv, json, sys
j = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
failed = {f["check"]: f for f in j["checks"]["failed"]}
assert "liouville" in failed, failed
# the truth (H = 7): unstable between the folds 1.170 and 2.2115 on the
# middle branch, A1 from 0.41 to 2.2
bad = [r for r in rows if 1.2 < float(r["Omega"]) < 2.19
       and 0.6 < float(r["A1"]) < 2.1 and r["stable"] == "1"
       and r["event"] == ""]
caught = [r for r in bad if r["checks"] != "ok"]
for n in ("liouville", "structure", "event"):
    assert n in failed, (n, failed)
# the run fails where Hill's wrong pick changes the product of the
# multipliers; a complex pair of the wrong family can keep the product
# (-zeta +- i a): those saddles pass every check of their own point
assert len(bad) > 0, len(bad)
print("%d saddle points reported stable, %d of them fail a check; "
      "liouville fails at %d points (worst defect %.3g)"
      % (len(bad), len(caught), failed["liouville"]["count"],
         j["checks"]["worst"]["liouville"]))
EOF
done
for H in 3 7; do
  expect 0 "frf duffing --harmonics $H" -- frf duffing --harmonics $H \
    --quiet --json g$H.json --csv g$H.csv
  py "H = $H: liouville, structure, event and aliasing pass" g$H.json g$H.csv <<'EOF'
import csv, json, sys
j = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
names = [f["check"] for f in j["checks"]["failed"]]
for n in ("liouville", "structure", "event", "aliasing"):
    assert n not in names, names
# the column is written only when some point failed a check
assert all(r.get("checks", "ok") in ("ok", "methods") for r in rows)
assert j["checks"]["worst"]["liouville"] < 1e-9, j["checks"]["worst"]
print("%d checks passed, worst liouville %.2g"
      % (j["checks"]["passed"], j["checks"]["worst"]["liouville"]))
EOF
done
expect 0 "frf duffing (H = 7) --strict: every check passes" -- \
  frf duffing --quiet --strict --json g.json
grep -q 'run-time checks failed' err.txt; [ $? -ne 0 ]
ok $? "H = 7: no warning"
head -n 1 g7.csv | grep -q '^Omega,A1,phase_deg,xmax,stable,event$'
ok $? "H = 7: no checks column when every check passed"
head -n 1 e2.csv | grep -q '^Omega,A1,phase_deg,xmax,stable,event,checks$'
ok $? "H = 2: the checks column last"

# ---- the spurious NS of zeta 0.01, F 2, H 9 --------------------------------
expect 2 "frf duffing zeta 0.01, F 2, H 9 --strict" -- frf duffing \
  --set zeta=0.01 --set F=2 --harmonics 9 --quiet --strict --json ns.json \
  --csv ns.csv
grep -q 'warning: run-time checks failed' err.txt
ok $? "zeta 0.01, F 2: warned"
py "the NS near Omega 0.80844 fails a check" ns.csv <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ns = [r for r in rows if r["event"] == "NS"
      and abs(float(r["Omega"]) - 0.80844) < 1e-3]
assert ns, "no NS near 0.80844 (the stability method changed?)"
assert all(("liouville" in r["checks"] or "structure" in r["checks"])
           for r in ns), [r["checks"] for r in ns]
print("NS at %s: checks %s" % (ns[0]["Omega"], ns[0]["checks"]))
EOF

# ---- the false stable point of zeta 0.002, F 2, H 9 ------------------------
expect 2 "frf duffing zeta 0.002, F 2, H 9 --strict" -- frf duffing \
  --set zeta=0.002 --set F=2 --harmonics 9 --quiet --strict --json st.json \
  --csv st.csv
py "the stable point at Omega 0.838021 fails a check" st.csv <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
pt = [r for r in rows if abs(float(r["Omega"]) - 0.838021) < 2e-6]
assert pt, "no point at 0.838021"
bad = [r for r in pt if r["stable"] == "1" and r["checks"] == "ok"]
assert not bad, bad
print("Omega %s stable %s: checks %s" % (pt[0]["Omega"], pt[0]["stable"],
                                          pt[0]["checks"]))
EOF
tap_done
