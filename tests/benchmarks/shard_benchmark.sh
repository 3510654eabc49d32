#!/usr/bin/env bash
# Sharded vs unsharded evaluation on this machine (README "Benchmarks", docs/benchmarks.md):
# 16 simulated logs in maps/demo-office, evaluated once in one process and once split into 4
# shards run by GNU parallel (docs/cluster/parallel-evaluate.sh) and merged; checks that the
# two reports are identical (timings.json apart) and prints both wall times.
#
#   tests/benchmarks/shard_benchmark.sh [BUILD_DIR [WORK_DIR]]
#
# Defaults: build/, build/shard-benchmark. The environment can change the work: LOGS (16),
# DURATION (seconds per log, 30), METHODS (mcl,hmcl,smcl,hsmcl), RUNS (1), PARTICLES (2000),
# SHARDS (4), THREADS (cores for each of the two evaluations, default: all).
set -euo pipefail
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
work=${2:-$build/shard-benchmark}
floorcue=$build/cli/floorcue
logs_n=${LOGS:-16} duration=${DURATION:-30} methods=${METHODS:-mcl,hmcl,smcl,hsmcl}
runs=${RUNS:-1} particles=${PARTICLES:-2000} shards=${SHARDS:-4} threads=${THREADS:-$(nproc)}

rm -rf "$work"
mkdir -p "$work/map" "$work/logs"
cp "$src/maps/demo-office/demo-office.floorcue.json" "$src/maps/demo-office/demo-office.png" "$work/map/"
cd "$work"
map=map/demo-office.floorcue.json
logs=()
for seed in $(seq 1 "$logs_n"); do
  "$floorcue" simulate "$map" --seed "$seed" --duration "$duration" -q -o "logs/run-$seed.jsonl.gz" > /dev/null
  logs+=("logs/run-$seed.jsonl.gz")
done
options=(--methods "$methods" --runs "$runs" --particles "$particles")
# The localizer's visibility cache beside the map, made once by a small run, so that neither
# timing includes building it.
"$floorcue" evaluate "$map" "${logs[0]}" --methods smcl --runs 1 --particles 100 -q -o warm-up > /dev/null
jobs=$((logs_n * $(tr ',' '\n' <<< "$methods" | wc -l) * runs))
echo "$logs_n logs of ${duration} s, $methods x $runs run(s), $particles particles: $jobs runs; $(nproc) cores"

# Wall time, and the CPU time (user + system) of all processes, which the other load on a shared
# machine disturbs less.
TIMEFORMAT='%R %U %S'
{ time "$floorcue" evaluate "$map" "${logs[@]}" "${options[@]}" --threads "$threads" -q -o whole > whole.log; } 2> whole.time
# Each shard on one thread, $threads shards at a time: the same cores as the unsharded run.
{ time FLOORCUE=$floorcue "$src/docs/cluster/parallel-evaluate.sh" -j "$threads" "$shards" split "$map" "${logs[@]}" \
  -- "${options[@]}" --threads 1 > split.log 2>&1; } 2> split.time
if ! diff -r -x timings.json whole split/report > diff.txt; then
  head -20 diff.txt
  echo "FAIL: the merged report differs from the unsharded one ($work/diff.txt)" >&2
  exit 1
fi
read -r whole_wall whole_user whole_sys < whole.time
read -r split_wall split_user split_sys < split.time
printf 'unsharded, --threads %s:                           %6.1f s wall, %6.1f s CPU\n' "$threads" "$whole_wall" \
  "$(echo "$whole_user + $whole_sys" | bc)"
printf '%s shards, GNU parallel -j %s, --threads 1, + merge: %6.1f s wall, %6.1f s CPU\n' "$shards" "$threads" \
  "$split_wall" "$(echo "$split_user + $split_sys" | bc)"
echo "reports identical (report.json, report.md, plots, trajectories; timings.json apart)"
