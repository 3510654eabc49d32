# An outside project built against an installed floorcue (tests/install/check_install.sh):
# find_package(floorcue CONFIG REQUIRED) and floorcue::core, nothing from the source tree.
cmake_minimum_required(VERSION 3.25)
project(floorcue_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(floorcue 0.1 CONFIG REQUIRED)

# The installed target names the install include folder, and only it: no path of the build or
# source tree leaks out.
get_target_property(includes floorcue::core INTERFACE_INCLUDE_DIRECTORIES)
if(NOT includes STREQUAL FLOORCUE_EXPECTED_INCLUDE_DIR)
  message(FATAL_ERROR "floorcue::core INTERFACE_INCLUDE_DIRECTORIES is '${includes}', "
                      "expected only '${FLOORCUE_EXPECTED_INCLUDE_DIR}'")
endif()
message(STATUS "floorcue ${floorcue_VERSION} from ${floorcue_DIR}, includes ${includes}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE floorcue::core)
