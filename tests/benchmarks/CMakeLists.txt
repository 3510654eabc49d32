# Benchmark programs: each prints its figures; they are run by hand (README), not by ctest.
file(GLOB FLOORCUE_BENCHMARKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${FLOORCUE_BENCHMARKS})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE floorcue_core)
  # Default place of the real data set: ../shared/data beside the checkout.
  target_compile_definitions(${name} PRIVATE FLOORCUE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                                             FLOORCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             FLOORCUE_CLI_BINARY="$<TARGET_FILE:floorcue>")
  floorcue_set_warnings(${name})
endforeach()
