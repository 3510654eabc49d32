#include "core/render/png.hpp"

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/map/image_codec.hpp"

namespace floorcue {

std::string encode_png(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw Error("cannot write PNG: expected a non-empty 8-bit grey or BGR image");
  }
  return encode_png_bytes(image, PngCompression{});  // zlib's default level: a fair size at a fair speed
}

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  const std::string bytes = encode_png(image);
  write_file_atomic(path, bytes);
}

cv::Mat decode_image(const std::string& bytes, const std::string& what) {
  cv::Mat image;
  try {
    image = decode_png(bytes, what);
  } catch (const Error&) {
    throw Error("not a readable image", {what});
  }
  return with_imread_flags(image, cv::IMREAD_COLOR);
}

}  // namespace floorcue
