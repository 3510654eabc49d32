#!/usr/bin/env bash
#SBATCH --job-name=floorcue-evaluate
#SBATCH --cpus-per-task=4
#SBATCH --output=floorcue-evaluate-%A_%a.out
# floorcue evaluate as a Slurm job array (docs/evaluation.md, "Many logs, many machines"):
#
#   jobid=$(sbatch --parsable --array=0-3 docs/cluster/slurm-evaluate.sh shard OUT MAP LOG... [-- OPTIONS...])
#   sbatch --dependency=afterany:$jobid docs/cluster/slurm-evaluate.sh merge OUT
#
# shard: array task SLURM_ARRAY_TASK_ID runs shard K = ID - SLURM_ARRAY_TASK_MIN + 1 of
#   N = SLURM_ARRAY_TASK_COUNT (the array must be one range, --array=0-(N-1) or 1-N, with or
#   without a %limit), `floorcue evaluate MAP LOG... OPTIONS --shard K/N -o OUT/parts`, on
#   SLURM_CPUS_PER_TASK threads unless OPTIONS say --threads.
# merge: `floorcue evaluate merge OUT/parts/part-*.json -o OUT/report`. afterany, not afterok:
#   the merge runs after a failed task too and fails naming the missing shard, instead of
#   waiting forever.
# Paths are as the tasks see them (a shared file system); FLOORCUE names the floorcue binary.
set -euo pipefail

usage() {
  echo "usage: $0 shard OUT MAP LOG... [-- OPTIONS...]   (as an array task of sbatch --array=0-(N-1))" >&2
  echo "       $0 merge OUT" >&2
  exit 2
}
floorcue=${FLOORCUE:-floorcue}
[ $# -ge 2 ] || usage
mode=$1 out=$2
shift 2

case $mode in
  shard)
    for v in SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX SLURM_ARRAY_TASK_COUNT; do
      [ -n "${!v:-}" ] || { echo "$0: $v is not set: run the shard step as a job array (sbatch --array=0-(N-1))" >&2; exit 2; }
    done
    id=$SLURM_ARRAY_TASK_ID min=$SLURM_ARRAY_TASK_MIN max=$SLURM_ARRAY_TASK_MAX n=$SLURM_ARRAY_TASK_COUNT
    if [ $((max - min + 1)) -ne "$n" ]; then
      echo "$0: the array $min-$max has $n tasks: give one range without steps, e.g. --array=0-$((n - 1))" >&2
      exit 2
    fi
    k=$((id - min + 1))
    [ $# -ge 2 ] || usage
    map=$1
    shift
    logs=()
    while [ $# -gt 0 ] && [ "$1" != "--" ]; do logs+=("$1"); shift; done
    [ "${1:-}" = "--" ] && shift
    options=("$@")
    threads=()
    if [ -n "${SLURM_CPUS_PER_TASK:-}" ] && [[ " ${options[*]} " != *" --threads "* ]]; then
      threads=(--threads "$SLURM_CPUS_PER_TASK")
    fi
    echo "task $id of array ${SLURM_ARRAY_JOB_ID:-?}: shard $k/$n"
    exec "$floorcue" evaluate "$map" "${logs[@]}" "${options[@]}" "${threads[@]}" -q --shard "$k/$n" -o "$out/parts"
    ;;
  merge)
    [ $# -eq 0 ] || usage
    shopt -s nullglob
    parts=("$out/parts"/part-*-of-*.json)
    [ ${#parts[@]} -gt 0 ] || { echo "$0: no partial result in $out/parts: did every shard fail?" >&2; exit 1; }
    exec "$floorcue" evaluate merge "${parts[@]}" -o "$out/report"
    ;;
  *) usage ;;
esac
