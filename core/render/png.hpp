#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace floorcue {

// PNG bytes of an 8-bit BGR or grey image (image_codec.hpp, zlib's default compression level, so
// the same pixels give the same bytes). Throws floorcue::Error for another kind of image.
[[nodiscard]] std::string encode_png(const cv::Mat& image);

// Writes the image as PNG atomically (write_file_atomic): a crash never leaves half a picture.
void write_png(const std::filesystem::path& path, const cv::Mat& image);

// Decodes PNG bytes as 8-bit BGR; floorcue::Error when unreadable.
[[nodiscard]] cv::Mat decode_image(const std::string& bytes, const std::string& what);

}  // namespace floorcue
