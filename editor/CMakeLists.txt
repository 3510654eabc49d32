# floorcue_editor_lib (document, commands, tools, view, widgets) + the thin floorcue-editor.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE FLOORCUE_EDITOR_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp")
list(FILTER FLOORCUE_EDITOR_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(floorcue_editor_lib STATIC ${FLOORCUE_EDITOR_SOURCES})
target_link_libraries(floorcue_editor_lib PUBLIC floorcue_core Qt6::Widgets)
# Qt's `slots` / `signals` macros would rewrite core names such as ClassSlots::slots(): the
# editor writes Q_SLOTS / Q_SIGNALS instead.
target_compile_definitions(floorcue_editor_lib PUBLIC QT_NO_SIGNALS_SLOTS_KEYWORDS)
floorcue_set_warnings(floorcue_editor_lib)

add_executable(floorcue-editor main.cpp)
target_link_libraries(floorcue-editor PRIVATE floorcue_editor_lib)
floorcue_set_warnings(floorcue-editor)

install(TARGETS floorcue-editor RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES floorcue-editor.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES icons/floorcue-editor.svg DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
