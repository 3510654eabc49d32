#pragma once

#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace floorcue {

// The two image formats floorcue reads and writes itself: PNG (through libpng) and PNM (P1-P6,
// the PGM of ROS map_server among them). Other formats (JPEG, BMP, TIFF, ...) are read through
// OpenCV's imgcodecs in the formats plugin (core/formats/formats_plugin.hpp), which costs every
// process that loads it 40 MiB and 0.06 s; floor plans, room images and pictures are PNG or
// PGM almost always, so commands that touch only those never load it.
//
// Decoding follows cv::imread(..., cv::IMREAD_UNCHANGED) exactly, so that the switch changes
// no pixel (tests/core/map/test_image_codec.cpp compares them): 8- or 16-bit samples; 1, 3 or 4
// channels in BGR(A) order; PNG grey with alpha and colour PNG with a tRNS chunk become BGRA;
// PNG palettes are expanded; plain (text) PNM values are scaled to 0..255 when maxval < 256,
// binary ones and 16-bit ones are kept as they are.

enum class ImageFormat { kPng, kPnm, kOther };

// What the first bytes of a file say it is.
[[nodiscard]] ImageFormat sniff_image_format(std::string_view head);

// Decodes PNG or PNM bytes; throws floorcue::Error naming `what` (a file name) and saying what
// is wrong when the bytes are not a complete image of that format.
[[nodiscard]] cv::Mat decode_png(std::string_view bytes, const std::string& what);
[[nodiscard]] cv::Mat decode_pnm(std::string_view bytes, const std::string& what);

// An image decoded as it is (IMREAD_UNCHANGED) in the form cv::imread(file, flags) gives: 8-bit
// BGR for IMREAD_COLOR, 8-bit grey for IMREAD_GRAYSCALE (16-bit samples scaled to 8 bits unless
// IMREAD_ANYDEPTH is set). Close to cv::imread's pixels, not always equal: its grey comes from
// libpng's weights and its 8 bits are the high byte, these are cv::cvtColor's and rounded.
[[nodiscard]] cv::Mat with_imread_flags(const cv::Mat& image, int flags);

// How a PNG is compressed. The defaults are zlib's; `fast` is what cv::imencode(".png") does
// without parameters (level 1, the Sub filter, the RLE strategy).
struct PngCompression {
  int level = 6;
  bool fast = false;
};

// PNG bytes of an 8- or 16-bit image with 1, 3 (BGR) or 4 (BGRA) channels, the same bytes
// cv::imencode gives with these settings. Throws floorcue::Error for other images.
[[nodiscard]] std::string encode_png_bytes(const cv::Mat& image, PngCompression compression = {});

// Binary PGM (P5) of an 8-bit single-channel image, the header as OpenCV writes it.
[[nodiscard]] std::string encode_pgm(const cv::Mat& image);

}  // namespace floorcue
