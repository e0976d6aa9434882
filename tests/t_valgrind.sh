#!/bin/sh
# tests/t_valgrind.sh -- runs the library test programs under valgrind
# memcheck (leaks, invalid reads/writes, uninitialised values); one TAP line
# per program.  Skips (TAP SKIP) when valgrind is not installed.
progs="t_cont t_hb t_flq_linear t_flq_errors t_td_errors t_mount_modal t_mount_stiffness t_nsys_jac t_nsys_linear t_mount_nl_file t_io_elements t_iso_model"
. "$(dirname "$0")/tap.sh"
top=${top_builddir:-.}
for p in $progs; do
  exe="$top/tests/$p"
  if ! command -v valgrind >/dev/null 2>&1; then
    skip "valgrind $p" "valgrind not installed"
    continue
  fi
  if [ ! -x "$exe" ]; then
    skip "valgrind $p" "not built"
    continue
  fi
  log="$top/tests/valgrind-$p.log"
  if "$top/libtool" --mode=execute valgrind -q --leak-check=full \
       --errors-for-leak-kinds=definite,indirect --error-exitcode=99 \
       "$exe" > /dev/null 2> "$log"; then
    ok 0 "valgrind $p: no leaks, no invalid accesses"
  else
    ok 1 "valgrind $p (see $log)"
    diag "$log" | head -20
  fi
done
tap_done
