# `cmake --install`: floorcue_core as floorcue::core with its public headers, a CMake package
# config (find_package(floorcue CONFIG)), and the schemas. The binaries are installed by
# cli/ and editor/. README "Install" and docs/install.md say what is public and why.
include(CMakePackageConfigHelpers)

# The public headers: every header of core/ but those that are not an interface, which no
# public header includes (tests/install/check_install.sh checks that the set is closed):
# - core/cad/gdal/: they include GDAL's headers, a private dependency;
# - core/common/write_faults*.hpp: the test-only seam that makes writes fail;
# - core/common/json_duplicates.hpp: a detail of the JSON readers.
function(floorcue_install_public_headers destination)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/core/" DESTINATION "${destination}/core"
          FILES_MATCHING PATTERN "*.hpp"
          PATTERN "gdal" EXCLUDE PATTERN "ros1" EXCLUDE PATTERN "ros2" EXCLUDE
          PATTERN "write_faults*.hpp" EXCLUDE
          PATTERN "json_duplicates.hpp" EXCLUDE)
endfunction()

# Called from core/CMakeLists.txt, which knows the optional parts that were found.
function(floorcue_install_core)
  set(cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/floorcue")
  set(include_dir "${CMAKE_INSTALL_INCLUDEDIR}/floorcue")
  floorcue_install_public_headers("${include_dir}")
  # The installed target's only include directory (the build tree's is a BUILD_INTERFACE).
  target_include_directories(floorcue_core INTERFACE "$<INSTALL_INTERFACE:${include_dir}>")
  set_target_properties(floorcue_core PROPERTIES EXPORT_NAME core)
  install(TARGETS floorcue_core EXPORT floorcueTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  # The formats plugin, where the programs look for it (core/formats/formats_plugin.hpp). They
  # refuse it when group or others can write it or its folder: modes set here, not by the umask
  # of whoever installs or packages.
  set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
      GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  install(TARGETS floorcue_formats LIBRARY DESTINATION "${FLOORCUE_FORMATS_INSTALL_DIR}"
          PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  # `cmake --install --strip` and the Debian package (CPACK_STRIP_FILES) strip the binaries;
  # CMake leaves static libraries alone, and the core's debug information is most of its size.
  install(CODE "if(CMAKE_INSTALL_DO_STRIP)
    execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-debug
                    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/$<TARGET_FILE_NAME:floorcue_core>\")
  endif()")
  install(EXPORT floorcueTargets NAMESPACE floorcue:: DESTINATION "${cmake_dir}")

  # floorcue::core is a static library: what it links privately, the program links too, so the
  # config finds those packages as well (the ROS 1 libraries are linked by path). GDAL is the
  # formats plugin's, which the program loads at run time.
  set(FLOORCUE_CONFIG_SQLITE ${FLOORCUE_ROS2_BAG})
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/floorcueConfig.cmake.in"
                                "${PROJECT_BINARY_DIR}/floorcueConfig.cmake" INSTALL_DESTINATION "${cmake_dir}")
  # 0.x: a new minor version may change the API.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/floorcueConfigVersion.cmake"
                                   VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/floorcueConfig.cmake" "${PROJECT_BINARY_DIR}/floorcueConfigVersion.cmake"
                "${PROJECT_SOURCE_DIR}/cmake/FindOpenCVMinimal.cmake"
          DESTINATION "${cmake_dir}")
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/schemas/" DESTINATION "${CMAKE_INSTALL_DATADIR}/floorcue/schemas"
          FILES_MATCHING PATTERN "*.schema.json")
endfunction()
