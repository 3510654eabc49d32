# floorcue_git_commit(<var> <dir>): the commit of the git checkout holding <dir>, as
# `git describe --always --dirty --abbrev=12` prints it ("a92a506c1d2e", "a92a506c1d2e-dirty"),
# or "unknown" when <dir> is not in a git checkout or git is not installed. Read at configure
# time: `floorcue --version` names the commit of the last CMake configure.
function(floorcue_git_commit var dir)
  set(commit "unknown")
  find_program(FLOORCUE_GIT_EXECUTABLE git)
  if(FLOORCUE_GIT_EXECUTABLE)
    # --match with a pattern no tag has: always the hash, never a tag name.
    execute_process(COMMAND "${FLOORCUE_GIT_EXECUTABLE}" -C "${dir}" describe --always --dirty --abbrev=12
                            --match=floorcue-no-tag-matches-this
                    OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(rc EQUAL 0 AND out MATCHES "^[0-9a-f]+(-dirty)?$")
      set(commit "${out}")
    endif()
  endif()
  set(${var} "${commit}" PARENT_SCOPE)
endfunction()
