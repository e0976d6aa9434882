#!/bin/sh
# tests/t_bounded_input.sh -- every input is bounded and every refusal has a
# message (doc/errors.md, "isocont exit codes"), run as a user would:
#   - special files (/dev/zero, a directory, a pipe of NUL bytes) given as
#     a system file, mount file, PSD, identify CSV or plot CSV are refused
#     at once with exit 1 naming the file, never read without end;
#   - 100 000 system-file parameters are read in seconds (names checked for
#     duplicates by sorting, not pairwise);
#   - options out of their range say so on stderr (exit 1): folds
#     --omega-max 0, sweep --threads 100000, optimise --multistart 0 and
#     --xtol 0, identify --eta-degree 9, --harmonics 1000000, a value below
#     the smallest normal double (1e-310, "too small", not "not a number");
#   - mount work is capped: frequencies beyond 1e7 Hz (a PSD breakpoint or
#     --range) and grids or shock runs of more than 1e6 frequencies,
#     samples or cycles are refused before any work;
#   - a missing input file exits 1 in every command (plot, identify, frf,
#     mount), and outputs create no directories (exit 3 naming the missing
#     directory in frf, folds, sweep, taylor-map and plot), report --out on
#     an existing file says it is no directory.
# TAP.  Runs from the build directory; $ISOCONT overrides the binary.
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
M=${MOUNT_EXAMPLES:-$here/../examples/mount}/thesis_table2.json
SYS=$here/../examples/systems/two_mass_cubic.json
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
. "$(dirname "$0")/tap.sh"
tap_tmpdir t_bounded_input
# expect_t STATUS NAME -- ARGS: as expect, killed after 30 s (a hang fails)
expect_t () {
  want=$1; name=$2; shift 3
  timeout -k 2 30 "$ISOCONT" "$@" > out.txt 2> err.txt
  got=$?
  if [ "$got" -eq "$want" ] && { [ "$want" -eq 0 ] || [ -s err.txt ]; }; then
    ok 0 "$name (exit $got)"
  else
    ok 1 "$name (exit $got, want $want)"; diag err.txt
  fi
}
has () {
  grep -F -e "$2" err.txt > /dev/null
  ok $? "$1: stderr says '$2'"
  grep -F -e "$2" err.txt > /dev/null || diag err.txt
}

# ---- special files
expect_t 1 "frf system --model /dev/zero" -- frf system --model /dev/zero
has "--model /dev/zero" "is a device or socket, not a file"
expect_t 1 "frf system --model DIR" -- frf system --model .
has "--model ." "is a directory"
expect_t 1 "mount modal --model /dev/zero" -- mount modal --model /dev/zero
expect_t 1 "mount random --psd /dev/zero" -- mount random --model "$M" \
  --psd /dev/zero
has "--psd /dev/zero" "not a file"
expect_t 1 "identify --csv /dev/zero" -- identify --csv /dev/zero
expect_t 1 "plot /dev/zero" -- plot /dev/zero --out p.png
mkfifo zpipe 2> /dev/null
if [ -p zpipe ]; then
  (head -c 50000000 /dev/zero > zpipe &)
  expect_t 1 "frf system --model FIFO of NUL bytes" -- frf system \
    --model zpipe
  has "FIFO of NUL bytes" "contains a NUL byte"
else
  skip "frf system --model FIFO of NUL bytes" "mkfifo failed"
  skip "FIFO of NUL bytes: message" "mkfifo failed"
fi

# ---- 100 000 parameters: read and refused or run in seconds, not minutes
awk -v n=100000 'BEGIN { printf "{\"dofs\": [\"x\"], \"M\": 1, \"K\": 1, "
  printf "\"C\": 0.1, \"parameters\": {"
  for (i = 0; i < n; i++) printf "%s\"p%d\": 1", (i ? ", " : ""), i
  printf "}, \"forcing\": [{\"dof\": \"x\", \"amplitude\": 1}], "
  printf "\"range\": [0.5, 1.5]}\n" }' > many.json
expect_t 0 "frf of a file with 100 000 parameters (within 30 s)" -- frf \
  system --model many.json --quiet --stability none

# ---- out-of-range options have a message
expect_t 1 "folds --omega-max 0" -- folds duffing --set zeta=0.05 --param F \
  --range 0.01:0.2 --omega-max 0
has "folds --omega-max 0" "--omega-max '0': must be greater than 0"
expect_t 1 "sweep --threads 100000" -- sweep duffing --param F=1:2:2 \
  --threads 100000
has "sweep --threads" "must be an integer from 0 to 1024"
expect_t 1 "optimise --multistart 0" -- optimise friction2 --vars Fs:1:40 \
  --multistart 0
expect_t 1 "optimise --xtol 0" -- optimise friction2 --vars Fs:1:40 --xtol 0
expect_t 1 "identify --eta-degree 9" -- identify --eta-degree 9
has "identify --eta-degree 9" "from 0 to 4"
expect_t 1 "frf --harmonics 1000000" -- frf --harmonics 1000000
has "frf --harmonics 1000000" "from 1 to 1000"
expect_t 1 "sweep --harmonics 1000000" -- sweep duffing --param F=1:2:2 \
  --harmonics 1000000
expect_t 1 "frf --set zeta=1e-310" -- frf --set zeta=1e-310
has "zeta=1e-310" "too small"
expect_t 1 "mount --amplitude 1e-310" -- mount shock --model "$M" \
  --amplitude 1e-310
has "mount --amplitude 1e-310" "too small"

# ---- mount work capped
expect_t 1 "mount random, PSD up to 1e300 Hz" -- mount random --model "$M" \
  --psd 1e-300:1,1e300:1
has "PSD up to 1e300 Hz" "at most 1e7 Hz"
expect_t 1 "mount harmonic --range 5:1e300" -- mount harmonic --model "$M" \
  --range 5:1e300
expect_t 1 "mount harmonic --npoints 10000000" -- mount harmonic \
  --model "$M" --range 5:60 --npoints 10000000
has "harmonic --npoints 10000000" "more than the 1e+06 allowed"
expect_t 1 "mount shock --duration 1e308" -- mount shock --model "$M" \
  --duration 1e308
expect_t 0 "mount shock at the defaults still runs" -- mount shock \
  --model "$M" --json shock.json

# ---- missing inputs exit 1 everywhere; no directory is created
expect_t 1 "plot of a missing CSV" -- plot nosuch.csv --out p.png
expect_t 1 "identify of a missing CSV" -- identify --csv nosuch.csv
expect_t 1 "frf of a missing system file" -- frf system --model nosuch.json
expect_t 1 "mount of a missing mount file" -- mount modal --model nosuch.json
for c in "frf duffing --quiet --csv nd/x.csv" \
         "folds duffing --set zeta=0.05 --param F --range 0.01:0.2 --harmonics 1 --json nd/x.json" \
         "sweep duffing --param F=2:3:2 --harmonics 1 --csv nd/x.csv" \
         "taylor-map --orders 3 --Zhat 0.03 --xi 0.02 --harmonics 1 --csv nd/x.csv"; do
  set -- $c
  expect_t 3 "$1 into a missing directory" -- $c
  [ ! -e nd ]; ok $? "$1 created no directory"; rm -rf nd
done
echo "Omega,A1" > c.csv; echo "1,1" >> c.csv; echo "2,0.5" >> c.csv
expect_t 3 "plot into a missing directory" -- plot c.csv --out nd/p.png
[ ! -e nd ]; ok $? "plot created no directory"
: > existing.txt
expect_t 1 "report --out EXISTING_FILE" -- report --out existing.txt
has "report --out EXISTING_FILE" "is not a directory"
tap_done
