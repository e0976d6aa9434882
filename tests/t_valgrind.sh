#!/bin/sh
# tests/t_valgrind.sh -- runs the library test programs under valgrind
# memcheck (leaks, invalid reads/writes, uninitialised values); one TAP line
# per program.  Skips (TAP SKIP) when valgrind is not installed.
progs="t_cont t_hb t_flq_linear t_flq_errors t_td_errors t_mount_modal t_mount_stiffness t_nsys_jac t_nsys_linear t_mount_nl_file"
n=0
fail=0
top=${top_builddir:-.}
for p in $progs; do
  n=$((n + 1))
  exe="$top/tests/$p"
  if ! command -v valgrind >/dev/null 2>&1; then
    echo "ok $n - valgrind $p # SKIP valgrind not installed"
    continue
  fi
  if [ ! -x "$exe" ]; then
    echo "ok $n - valgrind $p # SKIP not built"
    continue
  fi
  log="$top/tests/valgrind-$p.log"
  if "$top/libtool" --mode=execute valgrind -q --leak-check=full \
       --errors-for-leak-kinds=definite,indirect --error-exitcode=99 \
       "$exe" > /dev/null 2> "$log"; then
    echo "ok $n - valgrind $p: no leaks, no invalid accesses"
  else
    echo "not ok $n - valgrind $p (see $log)"
    sed 's/^/# /' "$log" | head -20
    fail=1
  fi
done
echo "1..$n"
exit $fail
