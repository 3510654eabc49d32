# `cpack -G DEB` in the build folder: one Debian package with what `cmake --install` installs
# (the CLI, the editor with its desktop file and icon, floorcue::core with its public headers
# and CMake config, the schemas), stripped. Depends is computed from the binaries by
# dpkg-shlibdeps (Debian dpkg-dev). The core is linked statically into both programs (README
# "Install"), so the package holds no shared library of its own.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME floorcue)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "floorcue developers <floorcue@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "semantic floor-plan maps for robot localization: CLI, editor, library")
set(CPACK_PACKAGE_DESCRIPTION
    "floorcue builds, lints and edits abstract semantic maps (rooms and objects over a floor plan) and \
localizes robots in them from LiDAR and object detections, after Zimmerman et al., Long-Term \
Localization using Semantic Cues in Floor Plan Maps. The package holds the floorcue command line, \
the floorcue-editor Qt 6 editor, and the floorcue_core static library with its headers and CMake config.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # floorcue_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Building against floorcue::core needs the headers and libraries its config finds.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "cmake, g++, libeigen3-dev, libopencv-core-dev, libopencv-imgproc-dev, libopencv-imgcodecs-dev, \
nlohmann-json3-dev, libyaml-cpp-dev, zlib1g-dev, libgdal-dev, libsqlite3-dev, librosbag-storage-dev, \
libroscpp-core-dev, libconsole-bridge-dev, libboost-filesystem-dev")
include(CPack)
