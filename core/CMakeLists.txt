# floorcue_core: the model and all algorithms. No Qt here (STYLE.md rule 1).
# Sources are globbed per module folder so that adding a file needs no edit here.
file(GLOB_RECURSE FLOORCUE_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

# CAD drawings (DXF, DWG, SVG; docs/cad-import.md) are read through GDAL/OGR, an optional
# dependency (Debian libgdal-dev). Only core/cad/gdal/ needs it: without GDAL those sources are
# left out and read_cad_drawing() says that this build has no CAD support.
find_package(GDAL CONFIG QUIET)
if(NOT GDAL_FOUND)
  find_package(GDAL QUIET)  # CMake's FindGDAL module
endif()
if(NOT GDAL_FOUND)
  message(STATUS "GDAL not found: building without CAD drawing import")
  list(FILTER FLOORCUE_CORE_SOURCES EXCLUDE REGEX "/core/cad/gdal/")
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

add_library(floorcue_core STATIC ${FLOORCUE_CORE_SOURCES} "${FLOORCUE_SCHEMA_CPP}")
target_include_directories(floorcue_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(floorcue_core PUBLIC Eigen3::Eigen OpenCV::minimal nlohmann_json::nlohmann_json
                                          Threads::Threads
                                    PRIVATE yaml-cpp ZLIB::ZLIB)
target_link_libraries(floorcue_core PRIVATE valijson)
if(GDAL_FOUND)  # CAD drawing import, see above
  target_link_libraries(floorcue_core PRIVATE GDAL::GDAL)
  target_compile_definitions(floorcue_core PRIVATE FLOORCUE_HAVE_GDAL=1)
endif()
floorcue_set_warnings(floorcue_core)

# The particle filter's and the visibility builder's inner loops gain about 2x from -O3 over
# RelWithDebInfo's -O2 (beam-end update 3.1 -> 1.5 ms, tests/benchmarks/localizer_benchmark).
# Sanitizer builds keep their flags.
if(NOT FLOORCUE_SANITIZE)
  set(FLOORCUE_HOT_SOURCES ${FLOORCUE_CORE_SOURCES})
  list(FILTER FLOORCUE_HOT_SOURCES INCLUDE REGEX "/core/(localization|visibility)/")
  set_source_files_properties(${FLOORCUE_HOT_SOURCES} PROPERTIES
                              COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release>:-O3>")
endif()
