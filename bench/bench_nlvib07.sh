#!/bin/sh
# bench/bench_nlvib07.sh -- NLvib's example 07 (a 3-DOF chain with two
# Jenkins elements, two cubic springs and a unilateral spring;
# examples/systems/nlvib07.json, doc/systems.md "Worked examples"): the
# CPU time, points and peak of isocont frf at 256 and 1024 AFT samples,
# with and without the unilateral spring (nlvib07_nocontact.json), and,
# when Octave and an NLvib checkout are available (NLVIB_DIR=/path/to/NLvib,
# the directory with SRC/; not part of isocont, never installed by CI),
# the same FRF by NLvib's HB_residual and solve_and_continue (H 7, the
# example's step 0.005), with the per-FRF time ratio.  The Octave driver
# below is written for this benchmark; it only calls NLvib's functions.
# Usage, from the build directory: NLVIB_DIR=... sh bench/bench_nlvib07.sh
# (SAMPLES="256 1024" by default).
ISOCONT=${ISOCONT:-$(pwd)/cli/isocont}
here=$(cd "$(dirname "$0")" && pwd)
EX=${SYSTEM_EXAMPLES:-$here/../examples/systems}
SAMPLES=${SAMPLES:-"256 1024"}
OPENBLAS_NUM_THREADS=1
export OPENBLAS_NUM_THREADS
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench_nlvib07.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

# cpu CMD...: runs CMD, prints its user + system CPU seconds to $tmp/cpu
cpu () {
  /usr/bin/time -f '%U %S' -o "$tmp/cpu.raw" "$@" > "$tmp/out.txt" 2>&1
  st=$?
  awk '{ print $1 + $2 }' "$tmp/cpu.raw" > "$tmp/cpu"
  return $st
}
peak () {   # peak FILE.json -> "Omega A1"
  awk '/^  "peak": \{/ { p = 1 }
       p && /"Omega":/ { gsub(/[",]/, ""); w = $2 }
       p && /"A1":/ { gsub(/[",]/, ""); print w, $2; exit }' "$1"
}

cat > "$tmp/nlvib07.m" <<'EOM'
% driver of bench_nlvib07.sh: the FRF of NLvib's example 07 (parameters
% of the example), timed in CPU seconds
nl = getenv ('NLVIB_DIR');
addpath ([nl '/SRC']); addpath ([nl '/SRC/MechanicalSystems']);
N = str2double (getenv ('NS')); withstop = str2double (getenv ('STOP'));
mi = [1 1 1]; ki = [1 1 1 1]; di = .02 * ki; Fex1 = [0; 1; 0];
el = {};
el{1} = struct ('type', 'elasticDryFriction', 'stiffness', 20, ...
  'friction_limit_force', 1, 'ishysteretic', true, 'force_direction', [1; 0; 0]);
el{2} = struct ('type', 'elasticDryFriction', 'stiffness', 20, ...
  'friction_limit_force', 1, 'ishysteretic', true, 'force_direction', [-1; 1; 0]);
el{3} = struct ('type', 'cubicSpring', 'stiffness', 1, 'force_direction', [0; 1; 0]);
el{4} = struct ('type', 'cubicSpring', 'stiffness', 1, 'force_direction', [0; -1; 1]);
if withstop
  el{5} = struct ('type', 'unilateralSpring', 'stiffness', 1, 'gap', .25, ...
    'force_direction', [0; 0; 1]);
end
S = ChainOfOscillators (mi, di, ki, el, Fex1);
H = 7; Om_s = .5; Om_e = 2; n = 3;
dK = 20 * ([1;0;0] * [1 0 0] + [-1;1;0] * [-1 1 0]);
Q1 = (-Om_s^2 * S.M + 1i * Om_s * S.D + S.K + dK) \ Fex1;
x0 = zeros ((2 * H + 1) * n, 1);
x0(n + (1:2*n)) = [real(Q1); -imag(Q1)];
t0 = cputime;
% Octave's optimset does not take @fsolve (solve_and_continue's default),
% so the solver options of the default are passed explicitly
so = optimset ('Display', 'off', 'Jacobian', 'on', 'MaxIter', 50);
X = solve_and_continue (x0, @(Y) HB_residual (Y, S, H, N, 'FRF'), Om_s, Om_e, ...
  .005, struct (), {}, so);
t = cputime - t0;
A = sqrt (X(n + 2, :).^2 + X(2 * n + 2, :).^2);
[a, i] = max (A);
printf ('NLVIB %d %.3f %.10g %.10g %.10g\n', size (X, 2), t, X(end, i), a, X(end, end));
EOM

have_nlvib=0
if command -v octave > /dev/null 2>&1 && [ -n "$NLVIB_DIR" ] \
   && [ -f "$NLVIB_DIR/SRC/HB_residual.m" ]; then
  have_nlvib=1
else
  echo "# NLvib part skipped (needs octave and NLVIB_DIR with SRC/HB_residual.m)"
fi

printf '%-18s %5s  %-8s %6s %9s  %-30s %s\n' system samples tool points cpu_s "peak Omega, A1" "ratio NLvib/isocont"
for f in nlvib07_nocontact nlvib07; do
  stop=0; [ $f = nlvib07 ] && stop=1
  for ns in $SAMPLES; do
    cpu "$ISOCONT" frf system --model "$EX/$f.json" --samples "$ns" \
      --json "$tmp/i.json" --quiet
    ti=$(cat "$tmp/cpu")
    pi=$(awk -F'[:,]' '/"points":/ { print $2 + 0; exit }' "$tmp/i.json")
    printf '%-18s %5s  %-8s %6s %9.2f  %-30s\n' $f $ns isocont "$pi" "$ti" "$(peak "$tmp/i.json")"
    if [ $have_nlvib = 1 ]; then
      NS=$ns STOP=$stop NLVIB_DIR=$NLVIB_DIR cpu octave --no-gui --quiet \
        --eval "run('$tmp/nlvib07.m')"
      line=$(grep '^NLVIB' "$tmp/out.txt")
      if [ -n "$line" ]; then
        set -- $line
        printf '%-18s %5s  %-8s %6s %9.2f  %-30s %.1f (Omega end %s)\n' $f $ns NLvib \
          "$2" "$3" "$4 $5" "$(awk -v a="$3" -v b="$ti" 'BEGIN { print a / b }')" "$6"
      else
        printf '%-18s %5s  %-8s failed: %s\n' $f $ns NLvib "$(tail -n 1 "$tmp/out.txt")"
      fi
    fi
  done
done
