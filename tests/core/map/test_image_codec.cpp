// floorcue's own PNG and PNM codecs (core/map/image_codec.hpp) against OpenCV's imgcodecs, which
// they replace in the programs: the same pixels from the same files, the same bytes written.
#include <gtest/gtest.h>
#include <png.h>

#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/map/image_codec.hpp"

namespace floorcue {
namespace {

cv::Mat random_image(int rows, int cols, int type, uint32_t seed) {
  cv::Mat m(rows, cols, type);
  std::mt19937 rng(seed);
  for (size_t i = 0; i < m.total() * m.elemSize(); ++i) m.data[i] = static_cast<uchar>(rng() & 0xff);
  return m;
}

std::string cv_encode(const std::string& ext, const cv::Mat& image, const std::vector<int>& params = {}) {
  std::vector<uchar> bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes, params));
  return {bytes.begin(), bytes.end()};
}

cv::Mat cv_decode(const std::string& bytes) {
  const std::vector<uchar> buffer(bytes.begin(), bytes.end());
  return cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
}

void expect_same_pixels(const cv::Mat& ours, const cv::Mat& opencv, const std::string& what) {
  ASSERT_FALSE(opencv.empty()) << what;
  ASSERT_EQ(ours.type(), opencv.type()) << what;
  ASSERT_EQ(ours.size(), opencv.size()) << what;
  EXPECT_EQ(cv::norm(ours, opencv, cv::NORM_INF), 0.0) << what;
}

// A string literal with its NULs, whatever its length (no byte count to get wrong).
template <size_t N>
std::string bytes_of(const char (&literal)[N]) {
  return std::string(literal, N - 1);
}

const int kTypes[] = {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4};

TEST(ImageCodec, WritesTheBytesOpenCvWritesAndReadsThemBack) {
  uint32_t seed = 1;
  for (const int type : kTypes) {
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(37, 5), cv::Size(64, 48)}) {
      // Smooth and noisy content: the filters and the compressor take different paths.
      cv::Mat image = random_image(size.height, size.width, type, seed++);
      if (seed % 2 == 0) image.colRange(0, size.width / 2).setTo(cv::Scalar::all(7));
      const std::string what =
          cv::typeToString(type) + " " + std::to_string(size.width) + "x" + std::to_string(size.height);
      const std::string fast = encode_png_bytes(image, PngCompression{.fast = true});
      EXPECT_EQ(fast, cv_encode(".png", image)) << what;
      const std::string level6 = encode_png_bytes(image, PngCompression{.level = 6});
      EXPECT_EQ(level6, cv_encode(".png", image, {cv::IMWRITE_PNG_COMPRESSION, 6})) << what;
      expect_same_pixels(decode_png(fast, what), image, what);
      expect_same_pixels(decode_png(level6, what), image, what);
    }
  }
}

// PNG layouts OpenCV does not write (palettes of 1 to 8 bits, transparency, grey with alpha),
// written with libpng's simplified API.
std::string simplified_png(png_uint_32 format, int width, int height, const std::vector<uint8_t>& pixels,
                           const std::vector<uint8_t>& colormap = {}, int colormap_entries = 0) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.format = format;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.colormap_entries = static_cast<png_uint_32>(colormap_entries);
  png_alloc_size_t size = 0;
  EXPECT_NE(png_image_write_to_memory(&image, nullptr, &size, 0, pixels.data(), 0,
                                      colormap.empty() ? nullptr : colormap.data()),
            0);
  std::string bytes(size, '\0');
  EXPECT_NE(png_image_write_to_memory(&image, bytes.data(), &size, 0, pixels.data(), 0,
                                      colormap.empty() ? nullptr : colormap.data()),
            0)
      << image.message;
  bytes.resize(size);
  return bytes;
}

TEST(ImageCodec, ReadsEveryPngLayoutAsOpenCvDoes) {
  const int w = 23;
  const int h = 9;
  std::mt19937 rng(7);
  struct Case {
    std::string name;
    std::string bytes;
  };
  std::vector<Case> cases;
  for (const int entries : {2, 4, 16, 200}) {  // 1-, 2-, 4- and 8-bit palettes
    std::vector<uint8_t> indices(w * h);
    for (auto& i : indices) i = static_cast<uint8_t>(rng() % static_cast<unsigned>(entries));
    std::vector<uint8_t> rgb(3 * entries);
    for (auto& c : rgb) c = static_cast<uint8_t>(rng());
    cases.push_back({"palette of " + std::to_string(entries),
                     simplified_png(PNG_FORMAT_RGB_COLORMAP, w, h, indices, rgb, entries)});
    std::vector<uint8_t> rgba(4 * entries);
    for (auto& c : rgba) c = static_cast<uint8_t>(rng());
    cases.push_back({"palette of " + std::to_string(entries) + " with transparency",
                     simplified_png(PNG_FORMAT_RGBA_COLORMAP, w, h, indices, rgba, entries)});
  }
  std::vector<uint8_t> grey_alpha(2 * w * h);
  for (auto& c : grey_alpha) c = static_cast<uint8_t>(rng());
  cases.push_back({"grey with alpha", simplified_png(PNG_FORMAT_GA, w, h, grey_alpha)});
  std::vector<uint8_t> grey_alpha16(4 * w * h);
  for (auto& c : grey_alpha16) c = static_cast<uint8_t>(rng());
  cases.push_back({"16-bit grey with alpha", simplified_png(PNG_FORMAT_LINEAR_Y_ALPHA, w, h, grey_alpha16)});
  for (const Case& c : cases) expect_same_pixels(decode_png(c.bytes, c.name), cv_decode(c.bytes), c.name);
}

TEST(ImageCodec, ReadsEveryPnmKindAsOpenCvDoes) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plain bitmap", "P1\n# a comment\n3 2\n1 0 1\n0 1 1\n"},
      {"plain bitmap, digits unseparated", "P1\n3 2\n101\n011\n"},
      {"binary bitmap", bytes_of("P4\n10 2\n\xa5\xc0\x0f\x40")},
      {"plain grey", "P2\n3 2\n255\n0 128 255\n7 8 9\n"},
      {"plain grey, maxval 15", "P2 3 1 15 0 7 15\n"},
      {"plain grey, 16-bit", "P2\n2 1\n1000\n0 999\n"},
      {"binary grey", bytes_of("P5\n2 2\n255\n\x00\x10\x80\xff")},
      {"binary grey, maxval 100", bytes_of("P5\n3 1\n100\n\x00\x32\x64")},
      {"binary grey, 16-bit", bytes_of("P5\n2 1\n65535\n\x12\x34\xff\x00")},
      {"plain colour", "P3\n2 1\n255\n255 0 0 0 0 255\n"},
      {"binary colour", bytes_of("P6\n1 2\n255\n\x01\x02\x03\x04\x05\x06")},
      {"binary colour, 16-bit", bytes_of("P6\n1 1\n4095\n\x0f\xff\x00\x01\x08\x00")},
  };
  for (const auto& [name, bytes] : cases) expect_same_pixels(decode_pnm(bytes, name), cv_decode(bytes), name);
}

TEST(ImageCodec, WritesThePgmOpenCvWrites) {
  const cv::Mat image = random_image(7, 11, CV_8UC1, 3);
  const std::string pgm = encode_pgm(image);
  EXPECT_EQ(pgm, cv_encode(".pgm", image));
  expect_same_pixels(decode_pnm(pgm, "pgm"), image, "pgm");
  EXPECT_THROW((void)encode_pgm(random_image(2, 2, CV_8UC3, 1)), Error);
}

TEST(ImageCodec, RefusesEveryTruncationAndCorruptionWithAnError) {
  const std::string png = encode_png_bytes(random_image(12, 10, CV_8UC3, 5));
  const std::string pgm = encode_pgm(random_image(12, 10, CV_8UC1, 6));
  for (size_t n = 0; n < png.size(); ++n) {
    EXPECT_THROW((void)decode_png(std::string_view(png).substr(0, n), "png"), Error) << n << " bytes";
  }
  for (size_t n = 0; n < pgm.size(); ++n) {
    EXPECT_THROW((void)decode_pnm(std::string_view(pgm).substr(0, n), "pgm"), Error) << n << " bytes";
  }
  // Every byte after the signature flipped in turn: an error or an image, never a crash (the
  // PNG's CRCs catch most; a flipped pixel of a PGM is still a PGM).
  std::mt19937 rng(11);
  for (size_t i = 8; i < png.size(); ++i) {
    std::string bad = png;
    bad[i] = static_cast<char>(bad[i] ^ static_cast<char>(1 + rng() % 255));
    try {
      (void)decode_png(bad, "png");
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("png"), std::string::npos) << e.what();
    }
  }
  // A header that claims more pixels than are ever decoded is refused before any allocation.
  EXPECT_THROW((void)decode_pnm("P5\n2000000 2000000\n255\n", "huge"), Error);
  // Within the size limit, but the file holds one byte of 5.4 GB: refused as truncated (the
  // pixels are allocated only when the file can hold them).
  EXPECT_THROW((void)decode_pnm("P6\n30000 30000\n65535\n\x01", "claims much"), Error);
  EXPECT_THROW((void)decode_pnm("P5\n0 3\n255\n", "empty"), Error);
  EXPECT_THROW((void)decode_pnm("P2\n2 1\n0\n0 0\n", "maxval 0"), Error);
}

TEST(ImageCodec, TellsPngAndPnmFromOtherFormats) {
  EXPECT_EQ(sniff_image_format(encode_png_bytes(random_image(2, 2, CV_8UC1, 1))), ImageFormat::kPng);
  EXPECT_EQ(sniff_image_format("P5\n1 1\n255\n\x01"), ImageFormat::kPnm);
  EXPECT_EQ(sniff_image_format(cv_encode(".bmp", random_image(2, 2, CV_8UC3, 1))), ImageFormat::kOther);
  EXPECT_EQ(sniff_image_format(cv_encode(".jpg", random_image(8, 8, CV_8UC3, 1))), ImageFormat::kOther);
  EXPECT_EQ(sniff_image_format("P7\n"), ImageFormat::kOther);  // PAM: not read here
  EXPECT_EQ(sniff_image_format(""), ImageFormat::kOther);
}

}  // namespace
}  // namespace floorcue
