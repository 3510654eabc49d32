#!/usr/bin/env bash
# The edit loop of docs/build-times.md: how long the rebuild takes after one core header changes.
#
#   tests/benchmarks/edit_loop.sh [BUILD [HEADER...]]
#
# BUILD is a configured build folder (default build); it is brought up to date first. Then each
# HEADER (default core/localization/localizer.hpp and core/common/error.hpp, relative to the
# source tree) is touched and BUILD rebuilt with the compiler cache off (an edit changes the
# text, so ccache would not help either). Prints, per header, how many objects (files or unity batches) include it, how
# many build steps ran and the wall time. A benchmark: run it on a quiet machine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build}
shift || true
headers=("$@")
if ((${#headers[@]} == 0)); then
  headers=(core/localization/localizer.hpp core/common/error.hpp)
fi
if [[ ! -f "$build/build.ninja" ]]; then
  echo "edit_loop.sh: $build is not a configured Ninja build folder (cmake -S . -B build -G Ninja)" >&2
  exit 2
fi
echo "bringing $build up to date first"
cmake --build "$build" -j2 >/dev/null
ms() { date +%s%3N; }
printf '%-36s %8s %7s %9s\n' header objects steps "wall (s)"
for h in "${headers[@]}"; do
  if [[ ! -f "$root/$h" ]]; then
    echo "edit_loop.sh: no header $root/$h" >&2
    exit 2
  fi
  # Objects (files, or unity batches of files) whose recorded includes name the header.
  includers=$(ninja -C "$build" -t deps | grep -cE "[ /]$h\$" || true)
  touch "$root/$h"
  t0=$(ms)
  steps=$(CCACHE_DISABLE=1 cmake --build "$build" -j2 | grep -c '^\[' || true)
  t1=$(ms)
  printf '%-36s %8d %7d %9.1f\n' "$h" "$includers" "$steps" "$(((t1 - t0) / 100))e-1"
done
