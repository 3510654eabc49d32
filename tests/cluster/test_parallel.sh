#!/usr/bin/env bash
# ctest cluster.gnu_parallel: docs/cluster/parallel-evaluate.sh with GNU parallel gives the
# unsharded report, on this machine (-S :) and on "two machines" (-S host1,host2: GNU
# parallel's ssh path, with ssh replaced by tests/cluster/fake-ssh, which runs here); a failed
# shard makes the script fail, naming it.
#   test_parallel.sh FLOORCUE SOURCE_DIR WORK_DIR
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
script=$src/docs/cluster/parallel-evaluate.sh

FLOORCUE=$floorcue "$script" -j 2 4 out "$map" "${logs[@]}" -- "${options[@]}" > here.log 2>&1 || { cat here.log; fail "parallel-evaluate.sh here"; }
same_report out/report
[ "$(ls out/parts/part-*-of-4.json | wc -l)" -eq 4 ] || fail "expected 4 partial results"

export FAKE_SSH_LOG=$work/ssh.log PARALLEL_SSH=$src/tests/cluster/fake-ssh
FLOORCUE=$floorcue "$script" -S host1,host2 4 out-ssh "$map" "${logs[@]}" -- "${options[@]}" > ssh.out 2>&1 || { cat ssh.out; fail "parallel-evaluate.sh -S host1,host2"; }
same_report out-ssh/report
grep -qx host1 ssh.log && grep -qx host2 ssh.log || fail "the shards did not go to both hosts: $(sort ssh.log | uniq -c)"
unset PARALLEL_SSH

if FLOORCUE=$work/bin/floorcue-failing-shard-3 "$script" -j 2 4 out-failed "$map" "${logs[@]}" -- "${options[@]}" > failed.log 2>&1; then
  fail "parallel-evaluate.sh succeeded with a failed shard"
fi
grep -q "shard 3/4 (part-3-of-4.json) is missing" failed.log || { cat failed.log; fail "the merge did not name the failed shard"; }
[ ! -e out-failed/report/report.json ] || fail "a report was written without shard 3"
echo "gnu parallel: here, over (fake) ssh, and with a failed shard: OK"
