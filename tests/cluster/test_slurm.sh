#!/usr/bin/env bash
# ctest cluster.slurm_array: docs/cluster/slurm-evaluate.sh, without Slurm. The README's two
# sbatch lines run through tests/cluster/fake-sbatch (each array task in turn, with the SLURM_*
# variables Slurm sets) and give the unsharded report; the task-id arithmetic is checked with
# the variables set by hand.
#   test_slurm.sh FLOORCUE SOURCE_DIR WORK_DIR
source "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
script=$src/docs/cluster/slurm-evaluate.sh
ln -s "$src/tests/cluster/fake-sbatch" bin/sbatch
export PATH=$work/bin:$PATH FAKE_SBATCH_STATE=$work/sbatch.state FLOORCUE=$floorcue

jobid=$(sbatch --parsable --array=0-3 "$script" shard out "$map" "${logs[@]}" -- "${options[@]}")
sbatch --dependency=afterany:$jobid "$script" merge out > /dev/null
same_report out/report
for id in 0 1 2 3; do
  grep -q "shard $((id + 1))/4" "slurm-${jobid}_$id.out" || { cat "slurm-${jobid}_$id.out"; fail "task $id did not run shard $((id + 1))/4"; }
done

# By hand: --array=5-8 makes task 6 shard 2 of 4.
SLURM_ARRAY_JOB_ID=7 SLURM_ARRAY_TASK_ID=6 SLURM_ARRAY_TASK_MIN=5 SLURM_ARRAY_TASK_MAX=8 SLURM_ARRAY_TASK_COUNT=4 \
  bash "$script" shard by-hand "$map" "${logs[@]}" -- "${options[@]}" > by-hand.log
grep -q "task 6 of array 7: shard 2/4" by-hand.log || { cat by-hand.log; fail "task 6 of 5-8 is not shard 2/4"; }
[ -f by-hand/parts/part-2-of-4.json ] || fail "no by-hand/parts/part-2-of-4.json"
# ... and the merge of that one shard names the three missing ones.
if bash "$script" merge by-hand > merge.log 2>&1; then fail "merge of one shard of four succeeded"; fi
grep -q "shards 1/4 (part-1-of-4.json), 3/4 (part-3-of-4.json), 4/4 (part-4-of-4.json) are missing" merge.log || { cat merge.log; fail "merge did not name the missing shards"; }

# An array with a step (--array=0-6:2: ids 0, 2, 4, 6) is refused, and so is a job without an array.
if SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=6 SLURM_ARRAY_TASK_COUNT=4 \
  bash "$script" shard step "$map" "${logs[@]}" > step.log 2>&1; then fail "an array with a step was accepted"; fi
grep -q "give one range without steps" step.log || { cat step.log; fail "no message for an array with a step"; }
if bash "$script" shard none "$map" "${logs[@]}" > none.log 2>&1; then fail "a shard outside an array ran"; fi
grep -q "SLURM_ARRAY_TASK_ID is not set" none.log || { cat none.log; fail "no message outside an array"; }

# A failed task: the merge (afterany) runs and names it.
export FLOORCUE=$work/bin/floorcue-failing-shard-3
jobid=$(sbatch --parsable --array=0-3 "$script" shard failed "$map" "${logs[@]}" -- "${options[@]}")
merge_job=$(sbatch --parsable --dependency=afterany:$jobid "$script" merge failed)
grep -q "shard 3/4 (part-3-of-4.json) is missing" "slurm-$merge_job.out" || { cat "slurm-$merge_job.out"; fail "the merge did not name the failed task's shard"; }
[ ! -e failed/report/report.json ] || fail "a report was written without shard 3"
echo "slurm array: sbatch lines, task arithmetic, refused arrays and a failed task: OK"
