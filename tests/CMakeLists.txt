# One GoogleTest binary per module folder: tests/core/<module>/ -> test_core_<module>,
# tests/cli/ -> test_cli. The editor's QtTest binary lives in tests/editor/.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(floorcue_test_support STATIC support/test_support.cpp)
target_link_libraries(floorcue_test_support PUBLIC floorcue_core GTest::gtest)
target_compile_definitions(floorcue_test_support PUBLIC
  FLOORCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOORCUE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  FLOORCUE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FLOORCUE_CLI_BINARY="$<TARGET_FILE:floorcue>")
floorcue_set_warnings(floorcue_test_support)

# tests/known_failures.txt names gtest cases (Suite.Name, one a line) that fail at this commit
# and are excluded from ctest until fixed; every entry is explained there.
set(FLOORCUE_KNOWN_FAILURES "")
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt")
  file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt" lines REGEX "^[A-Za-z0-9_]+\\.[A-Za-z0-9_/]+")
  foreach(line ${lines})
    string(REGEX MATCH "^[^ ]+" case "${line}")
    list(APPEND FLOORCUE_KNOWN_FAILURES "${case}")
  endforeach()
endif()
list(JOIN FLOORCUE_KNOWN_FAILURES ":" FLOORCUE_KNOWN_FAILURES_FILTER)

function(floorcue_add_test_binary name dir)
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE floorcue_test_support floorcue_cli_lib GTest::gtest_main GTest::gmock)
  floorcue_set_warnings(${name})
  add_dependencies(${name} floorcue)
  if(FLOORCUE_KNOWN_FAILURES_FILTER)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
                         TEST_FILTER "-${FLOORCUE_KNOWN_FAILURES_FILTER}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()

file(GLOB core_modules LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/core/*")
foreach(dir ${core_modules})
  if(IS_DIRECTORY "${dir}")
    get_filename_component(module "${dir}" NAME)
    floorcue_add_test_binary(test_core_${module} "${dir}")
  endif()
endforeach()
floorcue_add_test_binary(test_cli "${CMAKE_CURRENT_SOURCE_DIR}/cli")

if(FLOORCUE_BUILD_EDITOR AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt")
  add_subdirectory(editor)
endif()
