#include "core/map/image_file.hpp"

#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/formats/formats_plugin.hpp"
#include "core/map/image_codec.hpp"

namespace floorcue {

namespace {

using Bytes = std::vector<unsigned char>;

// The first `max_bytes` of the file (fewer when it is shorter).
Bytes read_head(const std::filesystem::path& file, size_t max_bytes) {
  std::ifstream in(file, std::ios::binary);
  Bytes head(max_bytes);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(max_bytes));
  head.resize(static_cast<size_t>(in.gcount()));
  return head;
}

uint32_t big_endian(const Bytes& b, size_t at, int n) {
  uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | b[at + static_cast<size_t>(i)];
  return v;
}

uint32_t little_endian_32(const Bytes& b, size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (static_cast<uint32_t>(b[at + 3]) << 24);
}

std::optional<cv::Size> size_of(uint64_t w, uint64_t h) {
  constexpr uint64_t kMax = 0x7fffffff;
  if (w == 0 || h == 0 || w > kMax || h > kMax) return std::nullopt;
  return cv::Size(static_cast<int>(w), static_cast<int>(h));
}

// PNG: the IHDR chunk follows the 8-byte signature; width and height are its first fields.
std::optional<cv::Size> png_size(const Bytes& b) {
  static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || !std::equal(kSignature.begin(), kSignature.end(), b.begin())) return std::nullopt;
  if (std::string(b.begin() + 12, b.begin() + 16) != "IHDR") return std::nullopt;
  return size_of(big_endian(b, 16, 4), big_endian(b, 20, 4));
}

// PNM (P1..P6): magic, then width and height as decimal text, with # comments between.
std::optional<cv::Size> pnm_size(const Bytes& b) {
  if (b.size() < 3 || b[0] != 'P' || b[1] < '1' || b[1] > '6') return std::nullopt;
  size_t i = 2;
  uint64_t numbers[2] = {0, 0};
  for (uint64_t& number : numbers) {
    while (i < b.size() && (std::isspace(b[i]) != 0 || b[i] == '#')) {
      if (b[i] == '#') {
        while (i < b.size() && b[i] != '\n') ++i;
      } else {
        ++i;
      }
    }
    if (i >= b.size() || std::isdigit(b[i]) == 0) return std::nullopt;
    for (; i < b.size() && std::isdigit(b[i]) != 0 && number < (uint64_t{1} << 40); ++i)
      number = number * 10 + (b[i] - '0');
  }
  return size_of(numbers[0], numbers[1]);
}

// BMP: BITMAPINFOHEADER width and height (negative height = top-down rows).
std::optional<cv::Size> bmp_size(const Bytes& b) {
  if (b.size() < 26 || b[0] != 'B' || b[1] != 'M') return std::nullopt;
  const auto w = static_cast<int32_t>(little_endian_32(b, 18));
  const auto h = static_cast<int32_t>(little_endian_32(b, 22));
  return size_of(static_cast<uint64_t>(std::abs(static_cast<int64_t>(w))),
                 static_cast<uint64_t>(std::abs(static_cast<int64_t>(h))));
}

// JPEG: the first start-of-frame marker (SOF0..SOF15 except DHT, JPG and DAC) has the size.
std::optional<cv::Size> jpeg_size(const Bytes& b) {
  if (b.size() < 4 || b[0] != 0xff || b[1] != 0xd8) return std::nullopt;
  size_t i = 2;
  while (i + 9 < b.size()) {
    if (b[i] != 0xff) return std::nullopt;
    const unsigned marker = b[i + 1];
    if (marker == 0xff) {  // fill byte
      ++i;
      continue;
    }
    if (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc) {
      return size_of(big_endian(b, i + 7, 2), big_endian(b, i + 5, 2));
    }
    i += 2 + big_endian(b, i + 2, 2);
  }
  return std::nullopt;
}

// OpenCV's parser of these variables takes a number with an optional K, M or G suffix.
uint64_t limit_from_environment(const char* name, uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  uint64_t v = std::strtoull(text, &end, 10);
  const std::string suffix(end);
  if (suffix == "K" || suffix == "KB") v <<= 10;
  if (suffix == "M" || suffix == "MB") v <<= 20;
  if (suffix == "G" || suffix == "GB") v <<= 30;
  return v;
}

std::string refusal(const std::string& what_is_too_large, const ImageSizeLimit& limit) {
  return what_is_too_large + ", more than OpenCV decodes (at most " + std::to_string(limit.pixels) +
         " pixels, " + std::to_string(limit.width_px) + " px wide and " + std::to_string(limit.height_px) +
         " px high; the environment variables OPENCV_IO_MAX_IMAGE_PIXELS, _WIDTH and _HEIGHT raise "
         "the limits), so the file is refused: scale the image down and its resolution up";
}

constexpr size_t kHeadBytes = size_t{1} << 20;  // JPEG metadata can precede its frame

std::optional<cv::Size> size_from_head(const Bytes& head) {
  for (const auto parse : {png_size, pnm_size, bmp_size, jpeg_size}) {
    if (const auto size = parse(head)) return size;
  }
  return std::nullopt;
}

}  // namespace

std::optional<cv::Size> image_file_size(const std::filesystem::path& file) {
  return size_from_head(read_head(file, kHeadBytes));
}

ImageSizeLimit opencv_image_size_limit() {
  // OpenCV 4's defaults (modules/imgcodecs/src/loadsave.cpp).
  return {limit_from_environment("OPENCV_IO_MAX_IMAGE_WIDTH", uint64_t{1} << 20),
          limit_from_environment("OPENCV_IO_MAX_IMAGE_HEIGHT", uint64_t{1} << 20),
          limit_from_environment("OPENCV_IO_MAX_IMAGE_PIXELS", uint64_t{1} << 30)};
}

cv::Mat read_image_file(const std::filesystem::path& file, int flags) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw Error("image not found", {name});
  const ImageSizeLimit limit = opencv_image_size_limit();
  // One read of the head for both the size check and the format.
  const Bytes head = read_head(file, kHeadBytes);
  if (const auto size = size_from_head(head)) {
    const auto w = static_cast<uint64_t>(size->width);
    const auto h = static_cast<uint64_t>(size->height);
    if (w > limit.width_px || h > limit.height_px || w * h > limit.pixels) {
      throw Error(refusal("the image is " + std::to_string(w) + " x " + std::to_string(h) + " px (" +
                              std::to_string(w * h) + " pixels)",
                          limit),
                  {name});
    }
  }
  const ImageFormat format =
      sniff_image_format(std::string_view(reinterpret_cast<const char*>(head.data()), head.size()));
  if (format != ImageFormat::kOther) {
    const std::string bytes = read_file(file);
    cv::Mat image;
    try {
      image = format == ImageFormat::kPng ? decode_png(bytes, name) : decode_pnm(bytes, name);
    } catch (const Error&) {
      throw Error("cannot decode image (not a PNG, PGM or other supported format)", {name});
    }
    return with_imread_flags(image, flags);
  }
  // Other formats through OpenCV's imgcodecs, in the formats plugin.
  const FormatsPlugin& plugin = require_formats_plugin("decoding an image other than PNG or PNM", {name});
  cv::Mat image;
  const FormatsPluginResult result = plugin.read_image(file, flags, image);
  if (!result.ok) {
    // A format whose header image_file_size does not read still meets OpenCV's size check.
    if (result.message.find("CV_IO_MAX_IMAGE") != std::string::npos) {
      throw Error(refusal("the image's size (in its header)", limit), {name});
    }
    throw Error("cannot decode image: " + result.message, {name});
  }
  if (image.empty()) throw Error("cannot decode image (not a PNG, PGM or other supported format)", {name});
  return image;
}

}  // namespace floorcue
