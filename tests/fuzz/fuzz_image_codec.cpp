// Fuzz target: floorcue's own image decoders (core/map/image_codec.hpp), decode_png (libpng
// underneath) and decode_pnm, on the raw file bytes. A decoded image must be non-empty, within
// the size limit, and survive encode -> decode unchanged (PNG) when it is one floorcue writes.
#include <cstdint>

#include <opencv2/core.hpp>

#include "core/map/image_codec.hpp"
#include "tests/fuzz/support.hpp"

namespace {

using floorcue::fuzz::property_failed;

void check_round_trip(const cv::Mat& image) {
  if (image.empty() || image.rows <= 0 || image.cols <= 0) property_failed("decoded an empty image");
  const cv::Mat back = floorcue::decode_png(floorcue::encode_png_bytes(image), "round trip");
  if (back.type() != image.type() || back.size() != image.size() ||
      cv::norm(back, image, cv::NORM_INF) != 0.0) {
    property_failed("encode_png_bytes -> decode_png changed the image");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace floorcue;
  cv::Mat grey(5, 7, CV_8UC1);
  cv::Mat bgra(3, 4, CV_16UC4);
  cv::randu(grey, 0, 256);
  cv::randu(bgra, 0, 65536);
  fuzz::write_seeds_if_asked({encode_png_bytes(grey), encode_png_bytes(bgra, PngCompression{.fast = true}),
                              encode_pgm(grey), "P2\n2 2\n15\n0 5 10 15\n", "P1\n3 1\n1 0 1\n",
                              "P6\n1 1\n65535\n\x01\x02\x03\x04\x05\x06"});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::string_view bytes = fuzz::as_text(data, size);
  fuzz::expect_clean([&] { check_round_trip(decode_png(bytes, "fuzz.png")); });
  fuzz::expect_clean([&] { check_round_trip(decode_pnm(bytes, "fuzz.pnm")); });
  return 0;
}
