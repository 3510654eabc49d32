# Benchmark programs: each prints its figures; they are run by hand (README), not by ctest.
# Line tables only, as the tests (tests/CMakeLists.txt). Not built in sanitizer builds.
add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
file(GLOB FLOORCUE_BENCHMARKS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${FLOORCUE_BENCHMARKS})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE floorcue_core OpenCV::imgcodecs)
  # Default place of the real data set: ../shared/data beside the checkout.
  target_compile_definitions(${name} PRIVATE FLOORCUE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                                             FLOORCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             FLOORCUE_CLI_BINARY="$<TARGET_FILE:floorcue>")
  floorcue_set_warnings(${name})
endforeach()

# The editor's Localization preview: how soon a cancelled run's worker stops (Qt, so only
# when the editor is built; in a folder of its own, out of the glob above).
if(TARGET floorcue_editor_lib)
  add_executable(preview_cancel_benchmark editor/preview_cancel_benchmark.cpp)
  target_link_libraries(preview_cancel_benchmark PRIVATE floorcue_editor_lib)
  target_compile_definitions(preview_cancel_benchmark PRIVATE FLOORCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  floorcue_set_warnings(preview_cancel_benchmark)
endif()

# The room segmentation figures that docs/room-segmentation.md reports, run as tests with the
# command lines the README gives: they fail when a mean IoU drops below the documented floor,
# and are skipped (exit 77) when ../shared/data is absent.
if(FLOORCUE_BUILD_TESTS)
  set(FLOORCUE_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")
  add_test(NAME benchmark.room_segmentation_iou.ipa_rooms
           COMMAND room_segmentation_iou "${FLOORCUE_SHARED_DATA}/ipa-rooms" --require-mean 0.95 --skip-absent)
  add_test(NAME benchmark.room_segmentation_iou.jmap
           COMMAND room_segmentation_iou "${FLOORCUE_SHARED_DATA}/hsmcl-jmap" --require-mean 0.985 --skip-absent)
  set_tests_properties(benchmark.room_segmentation_iou.ipa_rooms benchmark.room_segmentation_iou.jmap
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
