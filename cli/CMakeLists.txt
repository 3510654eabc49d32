# floorcue: the command line. main.cpp dispatches; one file per subcommand.
file(GLOB FLOORCUE_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(REMOVE_ITEM FLOORCUE_CLI_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
add_library(floorcue_cli_lib OBJECT ${FLOORCUE_CLI_SOURCES})
target_link_libraries(floorcue_cli_lib PUBLIC floorcue_core CLI11::CLI11)
floorcue_set_warnings(floorcue_cli_lib)

add_executable(floorcue main.cpp)
target_link_libraries(floorcue PRIVATE floorcue_cli_lib)
floorcue_set_warnings(floorcue)
install(TARGETS floorcue RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
