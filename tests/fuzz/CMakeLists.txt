# libFuzzer targets, one per reader (docs/fuzzing.md): every fuzz_<name>.cpp here is one.
#
# - Fuzzing build (-DFLOORCUE_FUZZ=ON, clang): each target is linked with libFuzzer's main;
#   tests/fuzz/run runs them.
# - Every other build: each target is linked with replay_main.cpp instead.
# In both, the ctest test fuzz_replay.<name> runs it on regressions/<name>/ (every crash the
# fuzzer found, kept after its fix) under the same compiler and sanitizers as the rest.
file(GLOB FLOORCUE_FUZZ_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
add_library(floorcue_fuzz_support STATIC support.cpp maphisto_fixture.cpp)
target_link_libraries(floorcue_fuzz_support PUBLIC floorcue_core OpenCV::imgcodecs)
target_compile_definitions(floorcue_fuzz_support PUBLIC FLOORCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
floorcue_set_warnings(floorcue_fuzz_support)
if(NOT FLOORCUE_FUZZ)
  add_library(floorcue_fuzz_replay STATIC replay_main.cpp)
  floorcue_set_warnings(floorcue_fuzz_replay)
endif()
foreach(source ${FLOORCUE_FUZZ_SOURCES})
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  if(FLOORCUE_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(${name} PRIVATE floorcue_fuzz_replay)
  endif()
  target_link_libraries(${name} PRIVATE floorcue_fuzz_support)
  floorcue_set_warnings(${name})
  # A test only for a target with regression inputs (a replay of nothing would test nothing);
  # the others are still built, so they compile with every compiler and sanitizer. Both mains,
  # libFuzzer's and replay_main.cpp, run the target once on each file named.
  file(GLOB inputs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*")
  if(inputs)
    string(REGEX REPLACE "^fuzz_" "" short "${name}")
    add_test(NAME fuzz_replay.${short} COMMAND ${name} ${inputs})
    set_tests_properties(fuzz_replay.${short} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
