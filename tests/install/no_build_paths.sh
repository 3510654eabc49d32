# Sourced by check_install.sh and check_package.sh, which set $src, $build, $work and fail().
#   no_build_paths FILE...
# Fails when a binary, its debug information left out (objcopy --strip-debug: file names of the
# sources there are for debuggers, nothing runs them), names the source or build tree, or holds
# an absolute path to a formats plugin: the programs look for it beside themselves only
# (docs/install.md, "The formats plugin"; issue 23).
no_build_paths() {
  local f stripped="$work/stripped" build_abs
  build_abs=$(cd "$build" && pwd)
  for f in "$@"; do
    objcopy --strip-debug "$f" "$stripped" || fail "objcopy --strip-debug $f"
    if grep -aqF -e "$src" -e "$build_abs" "$stripped"; then
      fail "$f names the source or build tree: $(strings -a "$stripped" | grep -F -e "$src" -e "$build_abs" | head -3)"
    fi
    if strings -a "$stripped" | grep -qE '^/.*libfloorcue_formats\.so'; then
      fail "$f holds an absolute path to the formats plugin: $(strings -a "$stripped" | grep -E '^/.*libfloorcue_formats\.so')"
    fi
    rm -f "$stripped"
  done
}
