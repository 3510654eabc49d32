# floorcue_core: the model and all algorithms. No Qt here (STYLE.md rule 1).
# Sources are globbed per module folder so that adding a file needs no edit here.
file(GLOB_RECURSE FLOORCUE_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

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
floorcue_set_warnings(floorcue_core)
