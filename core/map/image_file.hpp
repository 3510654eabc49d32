#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include <opencv2/core.hpp>

namespace floorcue {

// Width and height of an image as its file's header states them, for PNG, PNM (PGM, PPM,
// PBM), BMP and JPEG; nullopt for other formats or a header that cannot be read. Nothing is
// decoded, so it works for images too large to decode.
[[nodiscard]] std::optional<cv::Size> image_file_size(const std::filesystem::path& file);

// The largest image OpenCV's imgcodecs decodes: its compile-time limits, or the environment
// variables OPENCV_IO_MAX_IMAGE_WIDTH, _HEIGHT and _PIXELS that override them.
struct ImageSizeLimit {
  uint64_t width_px = 0;
  uint64_t height_px = 0;
  uint64_t pixels = 0;
};
[[nodiscard]] ImageSizeLimit opencv_image_size_limit();

// Decodes `file` with cv::imread(file, flags). The one place floor plans and room images are
// read: errors name the file and say what the user can act on. An image beyond OpenCV's size
// limit is refused with its size (from the header where image_file_size reads it) and the
// limit, instead of OpenCV's assertion text. Throws floorcue::Error when the file is missing,
// too large or not decodable.
[[nodiscard]] cv::Mat read_image_file(const std::filesystem::path& file, int flags);

}  // namespace floorcue
