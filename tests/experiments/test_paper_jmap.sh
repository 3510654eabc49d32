#!/usr/bin/env bash
# ctest experiment.paper_jmap: docs/experiments/paper-jmap/run.sh at a toy size (the real run
# takes a quarter of an hour): every step runs on the real JMap, each sequence is a tour, and
# both reports (Tables III-V, Table VI) name every method asked for. Skips (77) without
# ../shared/data/hsmcl-jmap.
#   test_paper_jmap.sh FLOORCUE SOURCE_DIR WORK_DIR
set -uo pipefail
floorcue=$1 src=$2 work=$3
jmap="${JMAP:-$src/../shared/data/hsmcl-jmap}"
[[ -d "$jmap" ]] || { echo "no JMap at $jmap: skipped"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
FLOORCUE=$floorcue JMAP=$jmap RUNS=1 PARTICLES=400 DURATION=20 MIN_ROOMS=2 METHODS=mcl,tmcl \
  TRACK_METHODS=amcl,smcl TRACK_PARTICLES=300 THREADS=2 \
  "$src/docs/experiments/paper-jmap/run.sh" "$work/out" >"$work/run.log" 2>&1 || { cat "$work/run.log"; fail "run.sh"; }
for s in S01 S05 S11; do
  grep -q "^tour: *[0-9]* rooms reachable" "$work/out/logs/$s.txt" || fail "$s is not a tour: $(cat "$work/out/logs/$s.txt")"
  rooms=$(sed -n 's/^rooms: *\([0-9]*\) visited.*/\1/p' "$work/out/logs/$s.txt")
  ((rooms >= 2)) || fail "$s visited $rooms rooms in 20 s"
done
grep -q "^| tmcl |" "$work/out/report/report.md" || fail "Table V has no tmcl row"
grep -q "^| S11 |" "$work/out/report/report.md" || fail "Table III has no S11 row"
for m in amcl smcl; do grep -q "^| $m |" "$work/out/tracking/report.md" || fail "Table VI has no $m row"; done
grep -q "tracking" "$work/out/tracking/report.md" || fail "the tracking report does not say it tracks"
echo "paper-jmap run.sh at toy size: OK"
