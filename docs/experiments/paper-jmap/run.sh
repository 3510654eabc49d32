#!/usr/bin/env bash
# The paper's ablation (Zimmerman et al., Sec. IV, Tables III-V) on simulated sequences of the
# real JMap (../shared/data/hsmcl-jmap) with a door sign for each named room: 11 sequences over
# both floors, a world that differs from the map as the paper's did (world.json), amcl / mcl /
# tmcl / hmcl / smcl / hsmcl x 5 seeds at 10,000 particles. The room classifier of hmcl / hsmcl is trained on 5 further sequences (the
# paper's T1-T5 were training recordings too). See README.md beside this script.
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
duration="${DURATION:-150}"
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

# Sequence name, start (map metres) and seed. Seven start on the upper floor, four on the lower.
sequences=(
  "S01 1.4,-7.0 101"   "S02 -2.2,-1.0 102"  "S03 2.0,-3.5 103"   "S04 8.6,-6.5 104"
  "S05 -11.5,-9.5 105" "S06 -4.0,-7.5 106"  "S07 8.0,-20.0 107"  "S08 -1.5,-20.5 108"
  "S09 6.0,-13.0 109"  "S10 -2.7,-14.0 110" "S11 -8.0,-18.0 111"
)
# The simulations are independent (each has its own seed), so they run $threads at a time.
running=0
simulate() {
  if ((running >= threads)); then wait -n; running=$((running - 1)); fi
  "$floorcue" simulate "$out/jmap.floorcue.json" --world "$here/world.json" "$@" &
  running=$((running + 1))
}
logs=()
for s in "${sequences[@]}"; do
  read -r name start seed <<<"$s"
  simulate --start "$start" --seed "$seed" --duration "$duration" --random-route 12 -q \
    -o "$out/logs/$name.jsonl.gz" >"$out/logs/$name.txt"
  logs+=("$out/logs/$name.jsonl.gz")
done
training=()
for seed in 201 202 203 204 205; do
  simulate --seed "$seed" --duration "$duration" --random-route 12 -q -o "$out/training/T$seed.jsonl.gz" >/dev/null
  training+=("$out/training/T$seed.jsonl.gz")
done
while ((running > 0)); do wait -n; running=$((running - 1)); done
"$floorcue" train-rooms "$out/jmap.floorcue.json" "${training[@]}" -o "$out/rooms.knn.json" >"$out/training/train-rooms.txt"
echo "simulated ${#logs[@]} sequences and ${#training[@]} training runs in $(( $(date +%s) - start_s )) s" >&2

"$floorcue" evaluate "$out/jmap.floorcue.json" "${logs[@]}" --methods "${METHODS:-amcl,mcl,tmcl,hmcl,smcl,hsmcl}" --runs "$runs" \
  --particles "$particles" --threads "$threads" --rooms "$out/rooms.knn.json" -o "$out/report"
echo "whole experiment: $(( $(date +%s) - start_s )) s; report in $out/report" >&2
cat "$out/report/report.md"
