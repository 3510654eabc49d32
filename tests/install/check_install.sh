#!/usr/bin/env bash
# ctest install.find_package: `cmake --install` of the build into a fresh prefix; the layout and
# public headers are checked, then tests/install/consumer, an outside project, is built against
# the installed tree only (find_package(floorcue CONFIG REQUIRED), floorcue::core) and loads
# maps/demo-office and runs one localizer step.
#   check_install.sh BUILD_DIR WORK_DIR EDITOR(ON|OFF)
set -euo pipefail
build=$1 work=$2 editor=$3
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }
# shellcheck source=tests/install/no_build_paths.sh
source "$src/tests/install/no_build_paths.sh"
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }

expected=(bin/floorcue lib/libfloorcue_core.a lib/floorcue/libfloorcue_formats.so include/floorcue/core/map/semantic_map.hpp
          include/floorcue/core/localization/localizer.hpp include/floorcue/core/common/build_info.hpp
          lib/cmake/floorcue/floorcueConfig.cmake lib/cmake/floorcue/floorcueConfigVersion.cmake
          lib/cmake/floorcue/floorcueTargets.cmake lib/cmake/floorcue/FindOpenCVMinimal.cmake
          share/floorcue/schemas/semantic-map.schema.json share/floorcue/schemas/eval-partial.schema.json)
if [ "$editor" = ON ]; then
  expected+=(bin/floorcue-editor share/applications/floorcue-editor.desktop
             share/icons/hicolor/scalable/apps/floorcue-editor.svg)
fi
for f in "${expected[@]}"; do [ -e "$prefix/$f" ] || fail "not installed: $f"; done
for f in core/cad/gdal/gdal_support.hpp core/common/write_faults.hpp core/common/json_duplicates.hpp; do
  [ ! -e "$prefix/include/floorcue/$f" ] || fail "a private header is installed: $f"
done
# The public headers are closed: each one they include is installed too.
missing=$(cd "$prefix/include/floorcue" && grep -rhoE '^#include "[^"]+"' . | sed -E 's/^#include "(.*)"$/\1/' |
          sort -u | while read -r h; do [ -f "$h" ] || echo "$h"; done)
[ -z "$missing" ] || fail "installed headers include headers that are not installed: $missing"
# Nothing installed points back into the source or build tree.
if leaks=$(grep -rlF -e "$src" -e "$(cd "$build" && pwd)" "$prefix/lib/cmake" "$prefix/include"); then
  fail "installed files name the source or build tree: $leaks"
fi
# Nor does any installed binary, the debug information aside (issue 23): the programs look for
# the formats plugin relative to their own folder only, so no path of the build machine, and no
# absolute path to a plugin, is compiled into them.
no_build_paths "$prefix"/bin/* "$prefix"/lib/*.a "$prefix"/lib/floorcue/*.so
"$prefix/bin/floorcue" --version | head -1 | grep -qx "floorcue [0-9.]*" || fail "installed floorcue --version"
# The installed program loads the installed formats plugin (beside it), not the build tree's.
loaded=$(LD_DEBUG=files "$prefix/bin/floorcue" --version 2>&1 >/dev/null)
grep -qF "file=$prefix/lib/floorcue/libfloorcue_formats.so " <<< "$loaded" ||
  fail "installed floorcue did not load $prefix/lib/floorcue/libfloorcue_formats.so"

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DFLOORCUE_EXPECTED_INCLUDE_DIR="$prefix/include/floorcue" \
  "${launcher[@]}" > "$work/consumer-configure.log" 2>&1 || { cat "$work/consumer-configure.log"; fail "configure the consumer"; }
grep -q "floorcue 0\.[0-9.]* from $prefix/lib/cmake/floorcue" "$work/consumer-configure.log" ||
  { cat "$work/consumer-configure.log"; fail "the consumer did not find the installed floorcue"; }
cmake --build "$work/consumer" > "$work/consumer-build.log" 2>&1 || { cat "$work/consumer-build.log"; fail "build the consumer"; }
out=$("$work/consumer/consumer" "$src/maps/demo-office/demo-office.floorcue.json") || fail "the consumer failed: $out"
echo "$out"
[[ $out == *"one localizer step: 500 particles"* ]] || fail "unexpected consumer output: $out"
