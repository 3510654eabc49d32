#include "core/render/png.hpp"

#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"

namespace floorcue {

namespace {
constexpr int kCompressionLevel = 6;  // zlib's default: a fair size at a fair speed
}  // namespace

std::string encode_png(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw Error("cannot write PNG: expected a non-empty 8-bit grey or BGR image");
  }
  std::vector<uchar> bytes;
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, kCompressionLevel};
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, bytes, params);
  } catch (const cv::Exception& e) {
    throw Error(std::string("OpenCV could not encode the PNG image: ") + e.what());
  }
  if (!ok) throw Error("OpenCV could not encode the PNG image");
  return {bytes.begin(), bytes.end()};
}

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  const std::string bytes = encode_png(image);
  write_file_atomic(path, bytes);
}

cv::Mat decode_image(const std::string& bytes, const std::string& what) {
  const std::vector<uchar> buffer(bytes.begin(), bytes.end());
  cv::Mat image;
  try {
    if (!buffer.empty()) image = cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image = cv::Mat();
  }
  if (image.empty()) throw Error("not a readable image", {what});
  return image;
}

}  // namespace floorcue
