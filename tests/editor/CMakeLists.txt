# A process that test_autosave_kill starts and kills: the editor's window, edits and autosave.
add_executable(autosave_kill_helper autosave_kill_helper.cpp)
target_link_libraries(autosave_kill_helper PRIVATE floorcue_editor_lib floorcue_test_support Qt6::Test)
floorcue_set_warnings(autosave_kill_helper)

# QtTest binaries for the editor, one per test_*.cpp, run offscreen (no display needed).
file(GLOB FLOORCUE_EDITOR_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(src ${FLOORCUE_EDITOR_TESTS})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE floorcue_editor_lib floorcue_test_support Qt6::Test)
  target_compile_definitions(${name} PRIVATE FLOORCUE_EDITOR_BINARY="$<TARGET_FILE:floorcue-editor>"
                                             FLOORCUE_AUTOSAVE_KILL_HELPER="$<TARGET_FILE:autosave_kill_helper>")
  add_dependencies(${name} floorcue-editor autosave_kill_helper)
  floorcue_set_warnings(${name})
  add_test(NAME editor.${name} COMMAND ${name})
  set_tests_properties(editor.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endforeach()
