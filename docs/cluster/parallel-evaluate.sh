#!/usr/bin/env bash
# floorcue evaluate on all cores of one or several machines with GNU parallel (docs/evaluation.md,
# "Many logs, many machines"):
#
#   docs/cluster/parallel-evaluate.sh [-S SSHLOGINS] [-j JOBS] N OUT MAP LOG... [-- OPTIONS...]
#
# runs the N shards `floorcue evaluate MAP LOG... OPTIONS --shard K/N -o OUT/parts` (K = 1..N)
# through GNU parallel, then `floorcue evaluate merge OUT/parts/part-*-of-N.json -o OUT/report`.
#   -S SSHLOGINS  parallel's --sshlogin: the machines, e.g. host1,host2 or 2/host1,: (":" is this
#                 machine, without ssh; the default). They must see MAP, the LOGs and OUT at the
#                 same paths (a shared file system) and have floorcue at the same path.
#   -j JOBS       shards at a time per machine (default 1: each shard uses the machine's cores,
#                 see --threads).
# FLOORCUE names the floorcue binary (default: floorcue on the PATH). A shard that fails is
# listed in OUT/parts/joblog.tsv; the merge then fails, naming the missing shard, and so does
# this script.
set -euo pipefail

usage() { echo "usage: $0 [-S SSHLOGINS] [-j JOBS] N OUT MAP LOG... [-- OPTIONS...]" >&2; exit 2; }
sshlogin=":"
jobs=1
while getopts "S:j:h" opt; do
  case $opt in
    S) sshlogin=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 4 ] || usage
n=$1 out=$2 map=$3
shift 3
logs=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do logs+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
options=("$@")
[[ $n =~ ^[1-9][0-9]*$ ]] || { echo "$0: N must be a positive number, not '$n'" >&2; exit 2; }
[ ${#logs[@]} -gt 0 ] || usage
floorcue=${FLOORCUE:-floorcue}
command -v parallel >/dev/null || { echo "$0: GNU parallel is not installed (Debian: parallel)" >&2; exit 2; }

mkdir -p "$out/parts"
rm -f "$out/parts"/part-*-of-"$n".json  # no part of an earlier run stands in for a failed shard
status=0
seq 1 "$n" | parallel --will-cite -q -S "$sshlogin" -j "$jobs" --workdir "$PWD" \
  --joblog "$out/parts/joblog.tsv" --tagstring "shard {}/$n" \
  "$floorcue" evaluate "$map" "${logs[@]}" "${options[@]}" -q --shard "{}/$n" -o "$out/parts" || status=$?
[ "$status" -eq 0 ] || echo "$0: $status shard(s) failed (see $out/parts/joblog.tsv); merging shows which" >&2

shopt -s nullglob
parts=("$out/parts"/part-*-of-"$n".json)
if [ ${#parts[@]} -eq 0 ]; then
  echo "$0: no shard wrote its partial result into $out/parts" >&2
  exit 1
fi
"$floorcue" evaluate merge "${parts[@]}" -o "$out/report"
exit "$status"
