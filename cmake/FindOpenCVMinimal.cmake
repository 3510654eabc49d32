# Finds only OpenCV's core, imgproc and imgcodecs modules (Debian's libopencv-*-dev split
# packages ship no CMake config; the full libopencv-dev would drag in highgui and Qt5).
# Defines the imported targets OpenCV::minimal (core, imgproc) and OpenCV::imgcodecs.
find_path(OpenCVMinimal_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
find_library(OpenCVMinimal_CORE opencv_core)
find_library(OpenCVMinimal_IMGPROC opencv_imgproc)
find_library(OpenCVMinimal_IMGCODECS opencv_imgcodecs)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVMinimal REQUIRED_VARS OpenCVMinimal_INCLUDE_DIR
                                  OpenCVMinimal_CORE OpenCVMinimal_IMGPROC OpenCVMinimal_IMGCODECS)
if(OpenCVMinimal_FOUND AND NOT TARGET OpenCV::minimal)
  add_library(OpenCV::minimal INTERFACE IMPORTED)
  set_target_properties(OpenCV::minimal PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCVMinimal_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${OpenCVMinimal_IMGPROC};${OpenCVMinimal_CORE}")
endif()
# imgcodecs apart: it loads ~140 libraries (GDAL among them) at start, so only the formats
# plugin (core/formats/formats_plugin.hpp) and the tests link it.
if(OpenCVMinimal_FOUND AND NOT TARGET OpenCV::imgcodecs)
  add_library(OpenCV::imgcodecs INTERFACE IMPORTED)
  set_target_properties(OpenCV::imgcodecs PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCVMinimal_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${OpenCVMinimal_IMGCODECS};${OpenCVMinimal_IMGPROC};${OpenCVMinimal_CORE}")
endif()
