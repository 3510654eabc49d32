#!/usr/bin/env bash
# The paper's ablation (Zimmerman et al., Sec. IV, Tables III-V) on simulated sequences of the
# real JMap (../shared/data/hsmcl-jmap) with a door sign for each named room: 11 sequences that
# tour the upper floor, a world that differs from the map as the paper's did (world.json),
# amcl / mcl / tmcl / hmcl / smcl / hsmcl x 5 seeds at 10,000 particles (Tables III-V), then
# amcl / mcl / smcl tracking at 1,500 particles (Table VI). The room classifier of hmcl / hsmcl
# is trained on 5 further sequences (the paper's T1-T5 were training recordings too). See
# README.md beside this script.
#
#   docs/experiments/paper-jmap/run.sh [OUT_DIR]      (default build/experiment-paper-jmap)
#
# Environment: FLOORCUE (binary, default build/cli/floorcue), JMAP (default ../shared/data/
# hsmcl-jmap), PARTICLES (10000), RUNS (5), DURATION (seconds per sequence, 150), THREADS (all),
# METHODS (amcl,mcl,tmcl,hmcl,smcl,hsmcl).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
out="${1:-$root/build/experiment-paper-jmap}"
floorcue="${FLOORCUE:-$root/build/cli/floorcue}"
jmap="${JMAP:-$root/../shared/data/hsmcl-jmap}"
particles="${PARTICLES:-10000}"
runs="${RUNS:-5}"
duration="${DURATION:-300}"
threads="${THREADS:-$(nproc)}"

[[ -x "$floorcue" ]] || { echo "run.sh: no floorcue binary at $floorcue (build first, see README.md)" >&2; exit 2; }
[[ -d "$jmap" ]] || { echo "run.sh: the real JMap is not at $jmap (set JMAP)" >&2; exit 2; }
mkdir -p "$out/logs" "$out/training"
start_s=$(date +%s)

# The map once in floorcue's own format (the import repairs the MAPhisto file's known defects
# and says so on stderr; docs/lint-rules.md, "The real JMap").
"$floorcue" import maphisto "$jmap" -o "$out/jmap.floorcue.json" 2>"$out/import-warnings.txt"
# Each room's name "corresponds to a text sign" (Sec. III-B): a door sign for every named room
# (docs/signs.md), which the simulator reads and tmcl (and hsmcl) use.
"$floorcue" signs place "$out/jmap.floorcue.json" --in-place >"$out/signs.txt" 2>&1

# Like the paper's R1-R11, which "traverse all the rooms in the second floor", every sequence
# tours the upper floor (`simulate --tour`), each from a different room: name, start (map
# metres) and seed. A world closes 10 % of its doors; a seed whose closed doors leave fewer
# than $min_rooms rooms to tour (a robot shut in its start room) gives way to seed + 100, up to
# four times, and the log's .txt says which seed it used.
min_rooms="${MIN_ROOMS:-9}"
sequences=(
  "S01 1.4,-7.0 101"   "S02 -2.2,-1.0 102"  "S03 2.0,-3.5 103"   "S04 8.6,-6.5 104"
  "S05 -11.5,-9.5 105" "S06 -4.0,-7.5 106"  "S07 -7.9,-7.9 107"  "S08 6.4,0.1 108"
  "S09 2.7,0.1 109"    "S10 -6.9,0.1 110"   "S11 -11.1,0.1 111"
)
# The simulations are independent (each has its own seed), so they run $threads at a time.
running=0
simulate() {
  if ((running >= threads)); then wait -n; running=$((running - 1)); fi
  "$floorcue" simulate "$out/jmap.floorcue.json" --world "$here/world.json" "$@" &
  running=$((running + 1))
}
tour() {  # NAME START SEED: the first seed whose tour visits at least $min_rooms rooms
  local name=$1 start=$2 seed=$3 try
  for try in 0 1 2 3 4; do
    "$floorcue" simulate "$out/jmap.floorcue.json" --world "$here/world.json" --start "$start" \
      --seed $((seed + 100 * try)) --duration "$duration" --tour -q -o "$out/logs/$name.jsonl.gz" \
      >"$out/logs/$name.txt"
    (($(sed -n 's/^tour: *\([0-9]*\) rooms.*/\1/p' "$out/logs/$name.txt") >= min_rooms)) && return 0
  done
  echo "run.sh: $name: no seed of $seed + 100 k (k < 5) tours $min_rooms rooms from $start" >&2
  return 1
}
logs=()
for s in "${sequences[@]}"; do
  read -r name start seed <<<"$s"
  if ((running >= threads)); then wait -n; running=$((running - 1)); fi
  tour "$name" "$start" "$seed" &
  running=$((running + 1))
  logs+=("$out/logs/$name.jsonl.gz")
done
training=()
for seed in 201 202 203 204 205; do
  simulate --seed "$seed" --duration "$duration" --tour -q -o "$out/training/T$seed.jsonl.gz" >"$out/training/T$seed.txt"
  training+=("$out/training/T$seed.jsonl.gz")
done
while ((running > 0)); do wait -n || exit 1; running=$((running - 1)); done
"$floorcue" train-rooms "$out/jmap.floorcue.json" "${training[@]}" -o "$out/rooms.knn.json" >"$out/training/train-rooms.txt"
echo "simulated ${#logs[@]} sequences and ${#training[@]} training runs in $(( $(date +%s) - start_s )) s" >&2

# No random injection (paper.json), as in the paper's code and nav2's defaults: floorcue's
# augmented-MCL recovery lets the kitchen's furniture-blocked scans throw a tracked belief away
# (README.md beside this script, "Recovery").
"$floorcue" evaluate "$out/jmap.floorcue.json" "${logs[@]}" --methods "${METHODS:-amcl,mcl,tmcl,hmcl,smcl,hsmcl}" --runs "$runs" \
  --particles "$particles" --config "${CONFIG:-$here/paper.json}" --threads "$threads" --rooms "$out/rooms.knn.json" -o "$out/report"
# Table VI: tracking from the first ground-truth pose, amcl adaptive 1,500-5,000 particles
# (tracking.json) and the others a fixed 1,500, as the paper's.
"$floorcue" evaluate "$out/jmap.floorcue.json" "${logs[@]}" --methods "${TRACK_METHODS:-amcl,mcl,smcl}" \
  --runs "$runs" --particles "${TRACK_PARTICLES:-1500}" --config "$here/tracking.json" --track 0.2,0.2,0.1 \
  --threads "$threads" -o "$out/tracking"
echo "whole experiment: $(( $(date +%s) - start_s )) s; reports in $out/report and $out/tracking" >&2
cat "$out/report/report.md" "$out/tracking/report.md"
