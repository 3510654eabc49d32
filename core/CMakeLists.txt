# floorcue_core: the model and all algorithms. No Qt here (STYLE.md rule 1).
# Sources are globbed per module folder so that adding a file needs no edit here.
file(GLOB_RECURSE FLOORCUE_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

# The formats plugin (core/formats/formats_plugin.hpp) is built from core/formats/module/ and
# core/cad/gdal/ below, not into the core.
list(FILTER FLOORCUE_CORE_SOURCES EXCLUDE REGEX "/core/(cad/gdal|formats/module)/")
# CAD drawings (DXF, DWG, SVG; docs/cad-import.md) are read through GDAL/OGR, an optional
# dependency (Debian libgdal-dev). Without GDAL the plugin has no drawing reader and
# read_cad_drawing() says that this build has no CAD support.
find_package(GDAL CONFIG QUIET)
if(NOT GDAL_FOUND)
  find_package(GDAL QUIET)  # CMake's FindGDAL module
endif()
if(NOT GDAL_FOUND)
  message(STATUS "GDAL not found: building without CAD drawing import")
endif()
# PNG through libpng directly (core/map/image_codec.hpp), not OpenCV's imgcodecs.
find_package(PNG REQUIRED)

# ROS bag import (core/rosbag/, `floorcue import rosbag`), optional: ROS 1 bags through Debian's
# rosbag_storage (librosbag-storage-dev; the message headers libsensor-msgs-dev, libnav-msgs-dev,
# libgeometry-msgs-dev, libtf2-msgs-dev give the MD5s of the types read), ROS 2 bags through
# sqlite3 (libsqlite3-dev). AUTO builds what it finds; ON fails when something is missing.
set(FLOORCUE_ROSBAG AUTO CACHE STRING "ROS bag import: AUTO (when the libraries are found), ON or OFF")
set_property(CACHE FLOORCUE_ROSBAG PROPERTY STRINGS AUTO ON OFF)
set(FLOORCUE_ROS1_BAG OFF)
set(FLOORCUE_ROS2_BAG OFF)
if(NOT FLOORCUE_ROSBAG STREQUAL "OFF")
  find_package(SQLite3 QUIET)
  find_path(FLOORCUE_ROSBAG_INCLUDE rosbag/bag.h)
  find_path(FLOORCUE_ROS_MSGS_INCLUDE sensor_msgs/LaserScan.h)
  # Debian's rosbag_storage headers include ROS 2's pluginlib, which lives in per-package folders.
  find_path(FLOORCUE_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
  set(FLOORCUE_ROS1_LIBS rosbag_storage roscpp_serialization rostime cpp_common console_bridge boost_filesystem)
  set(FLOORCUE_ROS1_LIB_PATHS)
  set(FLOORCUE_ROS1_FOUND ON)
  foreach(lib ${FLOORCUE_ROS1_LIBS})
    find_library(FLOORCUE_LIB_${lib} ${lib})
    if(FLOORCUE_LIB_${lib})
      list(APPEND FLOORCUE_ROS1_LIB_PATHS "${FLOORCUE_LIB_${lib}}")
    else()
      set(FLOORCUE_ROS1_FOUND OFF)
    endif()
  endforeach()
  if(FLOORCUE_ROS1_FOUND AND FLOORCUE_ROSBAG_INCLUDE AND FLOORCUE_ROS_MSGS_INCLUDE AND FLOORCUE_PLUGINLIB_INCLUDE)
    set(FLOORCUE_ROS1_BAG ON)
  endif()
  if(SQLite3_FOUND)
    set(FLOORCUE_ROS2_BAG ON)
  endif()
  if(FLOORCUE_ROSBAG STREQUAL "ON" AND NOT (FLOORCUE_ROS1_BAG AND FLOORCUE_ROS2_BAG))
    message(FATAL_ERROR "FLOORCUE_ROSBAG=ON but the ROS 1 bag libraries or sqlite3 are missing "
                        "(see .ci/debian-packages.txt)")
  endif()
endif()
message(STATUS "ROS bag import: ROS 1 ${FLOORCUE_ROS1_BAG}, ROS 2 ${FLOORCUE_ROS2_BAG}")
if(NOT FLOORCUE_ROS1_BAG)
  list(FILTER FLOORCUE_CORE_SOURCES EXCLUDE REGEX "/core/rosbag/ros1/")
endif()
if(NOT FLOORCUE_ROS2_BAG)
  list(FILTER FLOORCUE_CORE_SOURCES EXCLUDE REGEX "/core/rosbag/ros2/")
endif()

# JSON Schemas are compiled in, so the binaries validate without finding files at run time.
set(FLOORCUE_SCHEMA_CPP "${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp")
file(GLOB FLOORCUE_SCHEMAS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/schemas/*.schema.json")
add_custom_command(
  OUTPUT "${FLOORCUE_SCHEMA_CPP}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${FLOORCUE_SCHEMA_CPP} -DSCHEMA_DIR=${PROJECT_SOURCE_DIR}/schemas
          -P "${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake"
  DEPENDS ${FLOORCUE_SCHEMAS} "${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake"
  COMMENT "Embedding JSON Schemas")

# `floorcue --version`: the project version and the git commit at configure time.
include(FloorcueGitCommit)
floorcue_git_commit(FLOORCUE_GIT_COMMIT "${PROJECT_SOURCE_DIR}")
message(STATUS "floorcue ${PROJECT_VERSION}, commit ${FLOORCUE_GIT_COMMIT}")
set(FLOORCUE_VERSION_CPP "${CMAKE_CURRENT_BINARY_DIR}/build_version.cpp")
configure_file(common/build_version.cpp.in "${FLOORCUE_VERSION_CPP}" @ONLY)

# The particle filter's and the visibility builder's inner loops gain about 2x from -O3 over
# RelWithDebInfo's -O2 (beam-end update 3.1 -> 1.5 ms, tests/benchmarks/localizer_benchmark).
# They are an object library of their own, not per-file options, so that they are compiled in
# unity batches too (CMake leaves files with options of their own out of those). Sanitizer
# builds keep their flags.
set(FLOORCUE_HOT_SOURCES ${FLOORCUE_CORE_SOURCES})
list(FILTER FLOORCUE_HOT_SOURCES INCLUDE REGEX "/core/(localization|visibility)/")
list(FILTER FLOORCUE_CORE_SOURCES EXCLUDE REGEX "/core/(localization|visibility)/")
add_library(floorcue_core_hot OBJECT ${FLOORCUE_HOT_SOURCES})
target_include_directories(floorcue_core_hot PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(floorcue_core_hot PRIVATE Eigen3::Eigen OpenCV::minimal nlohmann_json::nlohmann_json
                                                ZLIB::ZLIB)
if(NOT FLOORCUE_SANITIZE)
  target_compile_options(floorcue_core_hot PRIVATE "$<$<CONFIG:RelWithDebInfo,Release>:-O3>")
endif()
# The beam-end kernels' AVX-512 path is compiled for a target with FMA; without this GCC would fuse
# its multiplies and adds (it does by default in C++), and the path would no longer give the
# scalar path's bits (core/localization/beam_end_kernels.hpp).
target_compile_options(floorcue_core_hot PRIVATE -ffp-contract=off)
floorcue_set_warnings(floorcue_core_hot)

add_library(floorcue_core STATIC ${FLOORCUE_CORE_SOURCES} $<TARGET_OBJECTS:floorcue_core_hot>
                                 "${FLOORCUE_SCHEMA_CPP}" "${FLOORCUE_VERSION_CPP}")
add_library(floorcue::core ALIAS floorcue_core)
# Includes are by path from the source root ("core/map/semantic_map.hpp"); an installed tree
# has the same paths under include/floorcue (cmake/FloorcueInstall.cmake).
target_include_directories(floorcue_core PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>")
target_link_libraries(floorcue_core PUBLIC Eigen3::Eigen OpenCV::minimal nlohmann_json::nlohmann_json
                                          Threads::Threads
                                    PRIVATE yaml-cpp ZLIB::ZLIB PNG::PNG ${CMAKE_DL_LIBS})
# Header-only and used inside core only: not a dependency of the installed library.
target_link_libraries(floorcue_core PRIVATE $<BUILD_INTERFACE:valijson>)

# libfloorcue_formats.so: the readers that need GDAL and OpenCV's imgcodecs, loaded by the core
# on first use (core/formats/formats_plugin.hpp says why). The programs look for it in one place,
# ../lib/floorcue/ from their folder as installed, and the build tree puts it there for the
# programs in build/cli/ and build/editor/ (so build/lib/floorcue/): no absolute path of the build
# is compiled into what gets installed. The few core sources the GDAL reader calls are compiled
# into it as well (position-independent).
set(FLOORCUE_FORMATS_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/floorcue")
file(RELATIVE_PATH FLOORCUE_FORMATS_FROM_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_LIBDIR}/floorcue/libfloorcue_formats.so")
cmake_path(ABSOLUTE_PATH FLOORCUE_FORMATS_FROM_BINDIR BASE_DIRECTORY "${PROJECT_BINARY_DIR}/cli" NORMALIZE
           OUTPUT_VARIABLE FLOORCUE_FORMATS_BUILD_FILE)
cmake_path(GET FLOORCUE_FORMATS_BUILD_FILE PARENT_PATH FLOORCUE_FORMATS_BUILD_DIR)
file(GLOB FLOORCUE_FORMATS_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/formats/module/*.cpp")
if(GDAL_FOUND)
  file(GLOB FLOORCUE_GDAL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cad/gdal/*.cpp")
  list(APPEND FLOORCUE_FORMATS_SOURCES ${FLOORCUE_GDAL_SOURCES} common/error.cpp cad/dxf_header.cpp
       cad/cad_drawing.cpp)
endif()
add_library(floorcue_formats MODULE ${FLOORCUE_FORMATS_SOURCES})
target_include_directories(floorcue_formats PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(floorcue_formats PRIVATE Eigen3::Eigen OpenCV::minimal OpenCV::imgcodecs)
if(GDAL_FOUND)
  target_link_libraries(floorcue_formats PRIVATE GDAL::GDAL)
  target_compile_definitions(floorcue_formats PRIVATE FLOORCUE_HAVE_GDAL=1)
endif()
set_target_properties(floorcue_formats PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${FLOORCUE_FORMATS_BUILD_DIR}"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The core refuses a plugin that group or others can change; under a umask of 002 the linker
# would make it (and its folder) group-writable.
add_custom_command(TARGET floorcue_formats POST_BUILD
                   COMMAND chmod go-w "$<TARGET_FILE:floorcue_formats>" "${FLOORCUE_FORMATS_BUILD_DIR}")
floorcue_set_warnings(floorcue_formats)
add_dependencies(floorcue_core floorcue_formats)  # whatever links the core can load it
# Where the core looks for it, relative to the program (formats_plugin.cpp; only that file is
# compiled with it).
set_source_files_properties(formats/formats_plugin.cpp PROPERTIES COMPILE_DEFINITIONS
  "FLOORCUE_FORMATS_PLUGIN_FROM_BINDIR=\"${FLOORCUE_FORMATS_FROM_BINDIR}\"")
if(FLOORCUE_ROS1_BAG)  # ROS bag import, see above
  get_filename_component(FLOORCUE_ROS_PREFIX_INCLUDE "${FLOORCUE_PLUGINLIB_INCLUDE}" DIRECTORY)
  # Only the ROS 1 reader sees the ROS headers (as system headers: their warnings are not ours).
  set(FLOORCUE_ROS1_INCLUDES "${FLOORCUE_ROSBAG_INCLUDE}" "${FLOORCUE_PLUGINLIB_INCLUDE}"
      "${FLOORCUE_ROS_PREFIX_INCLUDE}/class_loader" "${FLOORCUE_ROS_PREFIX_INCLUDE}/rcpputils"
      "${FLOORCUE_ROS_PREFIX_INCLUDE}/rcutils" "${FLOORCUE_ROS_PREFIX_INCLUDE}/ament_index_cpp")
  list(REMOVE_ITEM FLOORCUE_ROS1_INCLUDES "/usr/include")  # -isystem of it breaks #include_next
  list(TRANSFORM FLOORCUE_ROS1_INCLUDES PREPEND "-isystem")
  set_source_files_properties(rosbag/ros1/ros1_bag.cpp PROPERTIES COMPILE_OPTIONS "${FLOORCUE_ROS1_INCLUDES}")
  target_link_libraries(floorcue_core PRIVATE ${FLOORCUE_ROS1_LIB_PATHS})
endif()
if(FLOORCUE_ROS2_BAG)
  target_link_libraries(floorcue_core PRIVATE SQLite::SQLite3)
endif()
# Only the file that says which readers were built depends on the choice (others stay cached).
set_source_files_properties(rosbag/bag_reader.cpp PROPERTIES COMPILE_DEFINITIONS
  "$<$<BOOL:${FLOORCUE_ROS1_BAG}>:FLOORCUE_HAVE_ROS1_BAG=1>;$<$<BOOL:${FLOORCUE_ROS2_BAG}>:FLOORCUE_HAVE_ROS2_BAG=1>")
floorcue_set_warnings(floorcue_core)

# Installed with its public headers and a CMake package config (cmake/FloorcueInstall.cmake).
include(FloorcueInstall)
floorcue_install_core()
