# One GoogleTest binary per module folder: tests/core/<module>/ -> test_core_<module>,
# tests/cli/ -> test_cli. The editor's QtTest binary lives in tests/editor/.
# Test programs keep line tables only (-g1): enough for a backtrace and for breakpoints by line,
# and a quarter less compile time than RelWithDebInfo's full -g (a unity batch of the lint
# tests: 21.8 s of CPU with -g, 17.1 s with -g1). floorcue's own code keeps full -g. (Sanitizer
# builds have line tables everywhere already.)
if(NOT FLOORCUE_SANITIZE)
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

add_library(floorcue_test_support STATIC support/test_support.cpp)
# The tests check images against OpenCV's own codecs (the programs do not link them).
target_link_libraries(floorcue_test_support PUBLIC floorcue_core OpenCV::imgcodecs GTest::gtest)
target_compile_definitions(floorcue_test_support PUBLIC
  FLOORCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOORCUE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  FLOORCUE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FLOORCUE_CLI_BINARY="$<TARGET_FILE:floorcue>"
  FLOORCUE_TEST_PROJECT_VERSION="${PROJECT_VERSION}")
floorcue_set_warnings(floorcue_test_support)

function(floorcue_add_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE floorcue_test_support floorcue_cli_lib GTest::gtest_main GTest::gmock)
  floorcue_set_warnings(${name})
  add_dependencies(${name} floorcue)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB core_modules LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/core/*")
foreach(dir ${core_modules})
  if(IS_DIRECTORY "${dir}")
    get_filename_component(module "${dir}" NAME)
    floorcue_add_test_binary(test_core_${module} "${dir}")
  endif()
endforeach()
floorcue_add_test_binary(test_cli "${CMAKE_CURRENT_SOURCE_DIR}/cli")
# tests/cli/test_documented_commands.cpp runs the editor command lines of the docs too (skipped
# when the editor is not built).
if(TARGET floorcue-editor)
  target_compile_definitions(test_cli PRIVATE FLOORCUE_EDITOR_BINARY="$<TARGET_FILE:floorcue-editor>")
endif()
# The fuzz targets, replayed on the inputs that once crashed them (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

if(FLOORCUE_BUILD_EDITOR AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt")
  add_subdirectory(editor)
endif()

# `floorcue --version`'s commit, in and outside a git checkout.
add_test(NAME cmake.git_commit COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/git-commit-test -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit_test.cmake)

# docs/experiments/paper-jmap/run.sh at a toy size, on the real JMap (skipped without it).
add_test(NAME experiment.paper_jmap
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_paper_jmap.sh $<TARGET_FILE:floorcue>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/experiment-paper-jmap)
set_tests_properties(experiment.paper_jmap PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)

# Sharded evaluation on the two engines of docs/cluster/: GNU parallel and a Slurm job array.
foreach(engine parallel slurm)
  set(name gnu_parallel)
  if(engine STREQUAL "slurm")
    set(name slurm_array)
  endif()
  add_test(NAME cluster.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_${engine}.sh $<TARGET_FILE:floorcue>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cluster-${engine})
  set_tests_properties(cluster.${name} PROPERTIES TIMEOUT 300)
endforeach()

# Installing and packaging (README "Install"). Not in sanitizer builds: a program linking the
# instrumented static core needs the sanitizer runtime, and these check the layout, not memory.
if(NOT FLOORCUE_SANITIZE)
  add_test(NAME install.find_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install-test ${FLOORCUE_BUILD_EDITOR})
  add_test(NAME install.debian_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_package.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/package-test ${FLOORCUE_BUILD_EDITOR})
  set_tests_properties(install.find_package install.debian_package PROPERTIES TIMEOUT 600)
endif()
