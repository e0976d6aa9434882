#!/bin/sh
# tests/fuzz/run.sh -- runs every libFuzzer target for FUZZ_SECONDS seconds
# (default 60) on its committed seed corpus (tests/fuzz/corpus/TARGET,
# read-only: new inputs go to a scratch corpus) and exits non-zero if any
# target found a crash, leak, UB, timeout (> FUZZ_TIMEOUT s per input,
# default 10) or out-of-memory.  The reproducer is left under
# FUZZ_WORK/TARGET/ (default FUZZ_BIN/run); copy it to the corpus as a
# regression input once fixed.
#
# Usage: FUZZ_BIN=BUILDDIR/tests/fuzz [FUZZ_SECONDS=N] [FUZZ_TARGETS=...] run.sh
# ("make fuzz-run" sets FUZZ_BIN.)  FUZZ_SECONDS=0 only replays the corpus.
here=$(cd "$(dirname "$0")" && pwd)
bin=${FUZZ_BIN:-.}
secs=${FUZZ_SECONDS:-60}
tmo=${FUZZ_TIMEOUT:-10}
work=${FUZZ_WORK:-$bin/run}
targets=${FUZZ_TARGETS:-"fuzz_mount_json fuzz_psd fuzz_identify_csv fuzz_set fuzz_cli_args fuzz_system_json"}
FUZZ_MOUNT_MODEL=${FUZZ_MOUNT_MODEL:-$here/../../examples/mount/thesis_table2.json}
export FUZZ_MOUNT_MODEL
# Leaks are errors; UBSan findings abort (the targets are built with
# -fno-sanitize-recover=undefined).
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
OPENBLAS_NUM_THREADS=1
export ASAN_OPTIONS UBSAN_OPTIONS OPENBLAS_NUM_THREADS
fail=0
for t in $targets; do
  exe="$bin/$t"
  if [ ! -x "$exe" ]; then
    echo "fuzz: $t: not built (run 'make fuzz')" >&2
    fail=1
    continue
  fi
  mkdir -p "$work/$t/corpus"
  log="$work/$t/fuzz.log"
  if [ "$secs" -gt 0 ]; then
    set -- -max_total_time="$secs"
  else
    set -- -runs=0
  fi
  # -close_fd_mask=3: the CLI targets print tables and messages.
  if "$exe" "$@" -timeout="$tmo" -rss_limit_mb=2048 -max_len=65536 \
       -close_fd_mask=3 -print_final_stats=1 \
       -artifact_prefix="$work/$t/" "$work/$t/corpus" "$here/corpus/$t" \
       > "$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' "$log" | tail -1)
    echo "fuzz: $t: ok (${runs:-?} runs in ${secs}s, cov ${cov:-?})"
  else
    echo "fuzz: $t: FAILED (log $log)"
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" | head -10 | sed 's/^/  /'
    fail=1
  fi
done
exit $fail
