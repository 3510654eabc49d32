# ctest cmake.git_commit: cmake/FloorcueGitCommit.cmake names the checkout's commit, and says
# "unknown" outside a git checkout (a source tarball).
#   cmake -DSOURCE_DIR=<checkout> -DWORK_DIR=<empty scratch folder> -P git_commit_test.cmake
include("${SOURCE_DIR}/cmake/FloorcueGitCommit.cmake")

floorcue_git_commit(commit "${SOURCE_DIR}")
if(EXISTS "${SOURCE_DIR}/.git" AND NOT commit MATCHES "^[0-9a-f]+(-dirty)?$")
  message(FATAL_ERROR "commit of the checkout ${SOURCE_DIR}: '${commit}', expected a hash")
endif()

# A folder outside any checkout: git must not look above it (the build folder may be inside one).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/tarball")
set(ENV{GIT_CEILING_DIRECTORIES} "${WORK_DIR}")
floorcue_git_commit(outside "${WORK_DIR}/tarball")
if(NOT outside STREQUAL "unknown")
  message(FATAL_ERROR "commit outside a checkout: '${outside}', expected 'unknown'")
endif()
message(STATUS "checkout: ${commit}; outside a checkout: ${outside}")
