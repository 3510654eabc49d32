# Sourced by the cluster tests: `source common.sh FLOORCUE SOURCE_DIR WORK_DIR`. Makes a fresh
# WORK_DIR holding a copy of maps/demo-office and two short simulated logs, evaluates them once
# unsharded into WORK_DIR/whole, and leaves the shell in WORK_DIR, where every path is relative
# (reports record paths as given).
set -euo pipefail
floorcue=$1 src=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/map" "$work/logs" "$work/bin"
cp "$src/maps/demo-office/demo-office.floorcue.json" "$src/maps/demo-office/demo-office.png" "$work/map/"
cd "$work"
map=map/demo-office.floorcue.json
logs=(logs/run-1.jsonl.gz logs/run-2.jsonl.gz)
for seed in 1 2; do
  "$floorcue" simulate "$map" --seed "$seed" --duration 6 -q -o "logs/run-$seed.jsonl.gz" > /dev/null
done
# 2 logs x 2 methods x 2 runs: 8 runs, 2 in each of 4 shards.
options=(--methods mcl,smcl --runs 2 --particles 300 --threads 1)
"$floorcue" evaluate "$map" "${logs[@]}" "${options[@]}" -q -o whole > /dev/null
# Everything but the wall-clock times is the unsharded run's, byte for byte.
same_report() {
  diff -r -x timings.json whole "$1" > /dev/null || { diff -r -x timings.json whole "$1" | head -5; fail "$1 differs from the unsharded report"; }
  [ -f "$1/timings.json" ] || fail "$1/timings.json is missing"
}
# A floorcue whose shard 3/4 fails, as a crashed or killed shard would.
cat > bin/floorcue-failing-shard-3 <<FAILING
#!/usr/bin/env bash
for a in "\$@"; do [ "\$a" = 3/4 ] && { echo "shard 3/4: simulated failure" >&2; exit 1; }; done
exec "$floorcue" "\$@"
FAILING
chmod +x bin/floorcue-failing-shard-3
