#!/usr/bin/env bash
# ctest install.debian_package: `cpack -G DEB` of the build, then the .deb's control data
# (dpkg-deb --info: Depends from dpkg-shlibdeps) and files (dpkg-deb --contents), its desktop
# file (desktop-file-validate), and `floorcue --version` run from the unpacked files (the core
# is linked statically: no LD_LIBRARY_PATH, no RUNPATH).
#   check_package.sh BUILD_DIR WORK_DIR EDITOR(ON|OFF)
set -euo pipefail
build=$1 work=$2 editor=$3
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }
# shellcheck source=tests/install/no_build_paths.sh
source "$src/tests/install/no_build_paths.sh"
rm -rf "$work"
mkdir -p "$work"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack -G DEB"; }
debs=("$work"/floorcue_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one floorcue_*.deb in $work"
deb=${debs[0]}

dpkg-deb --info "$deb" > "$work/info.txt"
grep -qx " Package: floorcue" "$work/info.txt" || fail "Package: floorcue missing"
grep -q "^  floorcue builds, lints .* Long-Term Localization using Semantic Cues" "$work/info.txt" || fail "Description mangled"
depends=$(sed -n 's/^ Depends: //p' "$work/info.txt")
[ -n "$depends" ] || { cat "$work/info.txt"; fail "no Depends: (dpkg-shlibdeps)"; }
# libgdal and libopencv-imgcodecs come from the formats plugin (lib/floorcue/), which
# dpkg-shlibdeps reads like the binaries.
for lib in libc6 libstdc++6 libopencv-core libopencv-imgcodecs libyaml-cpp zlib1g libpng16; do
  [[ $depends == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
if [ "$editor" = ON ]; then [[ $depends == *libqt6widgets6* ]] || fail "Depends lacks libqt6widgets6: $depends"; fi

dpkg-deb --contents "$deb" | awk '{print $6}' > "$work/contents.txt"
expected=(./usr/bin/floorcue ./usr/lib/libfloorcue_core.a ./usr/lib/floorcue/libfloorcue_formats.so ./usr/include/floorcue/core/map/semantic_map.hpp
          ./usr/lib/cmake/floorcue/floorcueConfig.cmake ./usr/lib/cmake/floorcue/floorcueTargets.cmake
          ./usr/share/floorcue/schemas/semantic-map.schema.json)
if [ "$editor" = ON ]; then
  expected+=(./usr/bin/floorcue-editor ./usr/share/applications/floorcue-editor.desktop
             ./usr/share/icons/hicolor/scalable/apps/floorcue-editor.svg)
fi
for f in "${expected[@]}"; do grep -qxF "$f" "$work/contents.txt" || fail "not in the package: $f"; done

dpkg-deb -x "$deb" "$work/root"
for bin in "$work"/root/usr/bin/*; do
  if readelf -d "$bin" | grep -qE 'RPATH|RUNPATH'; then fail "$bin has an RPATH/RUNPATH"; fi
done
version=$("$work/root/usr/bin/floorcue" --version) || fail "floorcue --version from the package"
echo "$version"
loaded=$(LD_DEBUG=files "$work/root/usr/bin/floorcue" --version 2>&1 >/dev/null)
grep -qF "file=$work/root/usr/lib/floorcue/libfloorcue_formats.so " <<< "$loaded" ||
  fail "the unpacked floorcue did not load the package's formats plugin"
[[ $(head -1 <<< "$version") =~ ^floorcue\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "unexpected --version: $version"
# No path of the build machine, and no absolute path to a plugin, in the package's binaries
# (issue 23): they look for the plugin beside themselves only.
no_build_paths "$work"/root/usr/bin/* "$work"/root/usr/lib/*.a "$work"/root/usr/lib/floorcue/*.so
# Issue 23's reproduction: without the package's plugin, a command that needs it fails naming it,
# and loads no other (the build tree's, an old /usr/local one).
plugin=$work/root/usr/lib/floorcue/libfloorcue_formats.so
mv "$plugin" "$work/plugin.so"
printf '\377\330\377\340 not a whole JPEG' > "$work/plan.jpg"  # a JPEG's magic: needs the plugin
if out=$(cd "$work" && LD_DEBUG=files env -u FLOORCUE_FORMATS_PLUGIN root/usr/bin/floorcue new plan.jpg \
         --resolution 0.05 -o plan.floorcue.json 2>&1); then
  fail "floorcue new of a JPEG succeeded without the formats plugin"
fi
grep -qF "the formats plugin $plugin (no such file)" <<< "$out" || fail "no clear error without the plugin: $out"
if grep -E 'file=.*libfloorcue_formats' <<< "$out"; then fail "loaded a formats plugin from elsewhere"; fi
# A plugin that others can write is refused, even beside the program.
mv "$work/plugin.so" "$plugin"
chmod o+w "$plugin"
if out=$(cd "$work" && LD_DEBUG=files env -u FLOORCUE_FORMATS_PLUGIN root/usr/bin/floorcue new plan.jpg \
         --resolution 0.05 -o plan.floorcue.json 2>&1); then
  fail "floorcue new loaded a world-writable formats plugin"
fi
grep -qF "the formats plugin $plugin (refused: it is writable by others" <<< "$out" ||
  fail "no clear error for a world-writable plugin: $out"
if grep -E 'file=.*libfloorcue_formats' <<< "$out"; then fail "loaded a world-writable formats plugin"; fi
chmod o-w "$plugin"
if [ "$editor" = ON ]; then
  desktop-file-validate "$work/root/usr/share/applications/floorcue-editor.desktop" || fail "desktop file"
fi
echo "$(basename "$deb"): $(du -h "$deb" | cut -f1); Depends: $depends"
