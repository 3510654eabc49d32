#include "core/map/image_codec.hpp"

#include <png.h>
#include <zlib.h>

#include <cctype>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "core/map/image_file.hpp"

namespace floorcue {

namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// Refuses images beyond the limit floorcue has always decoded (image_file.hpp) before a buffer
// of that size is allocated: a header is a few bytes, the pixels it claims can be gigabytes.
void check_size(uint64_t width, uint64_t height, const std::string& what) {
  const ImageSizeLimit limit = opencv_image_size_limit();
  if (width == 0 || height == 0) throw Error("the image has no pixels", {what});
  if (width > limit.width_px || height > limit.height_px || width * height > limit.pixels) {
    throw Error("the image is " + std::to_string(width) + " x " + std::to_string(height) +
                    " px, beyond the largest image decoded (" + std::to_string(limit.pixels) + " pixels)",
                {what});
  }
}

// libpng reports errors through a callback that must not return: it longjmps back to the
// setjmp in the function that called libpng. Only plain data lives between the two (no C++
// object is constructed there), so no destructor is skipped.
struct PngIo {
  const unsigned char* data = nullptr;
  size_t size = 0;
  size_t at = 0;
  std::string* out = nullptr;  // writing
  char message[256] = {};
};

extern "C" void png_error_handler(png_structp png, png_const_charp message) {
  auto* io = static_cast<PngIo*>(png_get_error_ptr(png));
  std::snprintf(io->message, sizeof io->message, "%s", message);
  png_longjmp(png, 1);
}

extern "C" void png_warning_handler(png_structp, png_const_charp) {}  // as OpenCV: silent

extern "C" void png_read_bytes(png_structp png, png_bytep into, size_t n) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  if (io->size - io->at < n) png_error(png, "the file ends early (truncated)");
  std::memcpy(into, io->data + io->at, n);
  io->at += n;
}

extern "C" void png_write_bytes(png_structp png, png_bytep from, size_t n) {
  static_cast<PngIo*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(from), n);
}

extern "C" void png_flush_nothing(png_structp) {}

struct PngHeader {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
  int transparent_entries = 0;
};

class PngReader {
 public:
  explicit PngReader(std::string_view bytes) {
    io_.data = reinterpret_cast<const unsigned char*>(bytes.data());
    io_.size = bytes.size();
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &io_, png_error_handler, png_warning_handler);
    if (png_ != nullptr) info_ = png_create_info_struct(png_);
    if (info_ != nullptr) png_set_read_fn(png_, &io_, png_read_bytes);
  }
  ~PngReader() { png_destroy_read_struct(&png_, &info_, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  [[nodiscard]] bool ready() const { return info_ != nullptr; }
  [[nodiscard]] const char* message() const { return io_.message; }

  bool read_header(PngHeader& h) {
    if (setjmp(png_jmpbuf(png_)) != 0) return false;
    png_read_info(png_, info_);
    png_get_IHDR(png_, info_, &h.width, &h.height, &h.bit_depth, &h.color_type, nullptr, nullptr, nullptr);
    png_bytep alpha = nullptr;
    png_color_16p colour = nullptr;
    if (png_get_tRNS(png_, info_, &alpha, &h.transparent_entries, &colour) == 0) h.transparent_entries = 0;
    return true;
  }

  // cv::imread(IMREAD_UNCHANGED)'s transformations (OpenCV's PngDecoder::readData), then the
  // rows. `channels` and `sixteen_bit` are those of the image the rows belong to.
  bool read_pixels(const PngHeader& h, int channels, bool sixteen_bit, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png_)) != 0) return false;
    if (sixteen_bit) png_set_swap(png_);  // PNG is big-endian, cv::Mat native (little) endian
    if (channels < 4) {
      png_set_strip_alpha(png_);
    } else {
      png_set_tRNS_to_alpha(png_);
    }
    if (h.color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
    if ((h.color_type & PNG_COLOR_MASK_COLOR) == 0 && h.bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png_);
    if ((h.color_type & PNG_COLOR_MASK_COLOR) != 0 && channels > 1) {
      png_set_bgr(png_);
    } else if (channels > 1) {
      png_set_gray_to_rgb(png_);
    }
    png_set_interlace_handling(png_);
    png_read_update_info(png_, info_);
    png_read_image(png_, rows);
    png_read_end(png_, nullptr);
    return true;
  }

 private:
  PngIo io_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

class PngWriter {
 public:
  explicit PngWriter(std::string& out) {
    io_.out = &out;
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, &io_, png_error_handler, png_warning_handler);
    if (png_ != nullptr) info_ = png_create_info_struct(png_);
    if (info_ != nullptr) png_set_write_fn(png_, &io_, png_write_bytes, png_flush_nothing);
  }
  ~PngWriter() { png_destroy_write_struct(&png_, &info_); }
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  [[nodiscard]] bool ready() const { return info_ != nullptr; }
  [[nodiscard]] const char* message() const { return io_.message; }

  // OpenCV's PngEncoder::write, step for step, so that the bytes are the same.
  bool write(png_uint_32 width, png_uint_32 height, int channels, bool sixteen_bit, PngCompression c,
             png_bytepp rows) {
    if (setjmp(png_jmpbuf(png_)) != 0) return false;
    if (c.fast) {
      png_set_filter(png_, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
      png_set_compression_level(png_, Z_BEST_SPEED);
      png_set_compression_strategy(png_, Z_RLE);
    } else {
      png_set_compression_level(png_, c.level);
      png_set_compression_strategy(png_, Z_DEFAULT_STRATEGY);
    }
    const int colour = channels == 1   ? PNG_COLOR_TYPE_GRAY
                       : channels == 3 ? PNG_COLOR_TYPE_RGB
                                       : PNG_COLOR_TYPE_RGBA;
    png_set_IHDR(png_, info_, width, height, sixteen_bit ? 16 : 8, colour, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png_, info_);
    png_set_bgr(png_);
    if (sixteen_bit) png_set_swap(png_);
    png_write_image(png_, rows);
    png_write_end(png_, info_);
    return true;
  }

 private:
  PngIo io_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

std::vector<png_bytep> row_pointers(const cv::Mat& image) {
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y)
    rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.ptr<uchar>(y));
  return rows;
}

// ---- PNM ----

// Reads the PNM header's numbers: whitespace and # comments between them.
class PnmScanner {
 public:
  PnmScanner(std::string_view bytes, const std::string& what) : b_(bytes), what_(what) {}

  uint64_t number(const char* name) {
    skip_space_and_comments();
    if (at_ >= b_.size() || std::isdigit(static_cast<unsigned char>(b_[at_])) == 0) {
      throw Error(std::string("not a readable PNM image: expected its ") + name + " (a number)", {what_});
    }
    uint64_t v = 0;
    while (at_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[at_])) != 0) {
      v = v * 10 + static_cast<uint64_t>(b_[at_++] - '0');
      if (v > (uint64_t{1} << 32))
        throw Error(std::string("not a readable PNM image: its ") + name + " is too large", {what_});
    }
    return v;
  }
  // A plain PBM's pixel is one digit, with or without whitespace between.
  int bit() {
    skip_space_and_comments();
    if (at_ >= b_.size() || (b_[at_] != '0' && b_[at_] != '1')) return -1;
    return b_[at_++] - '0';
  }
  // The single whitespace character that ends the header of the binary forms.
  void end_of_header() {
    if (at_ >= b_.size() || std::isspace(static_cast<unsigned char>(b_[at_])) == 0) {
      throw Error("not a readable PNM image: no whitespace after its header", {what_});
    }
    ++at_;
  }
  [[nodiscard]] std::string_view rest() const { return b_.substr(at_); }
  void skip(size_t n) { at_ += n; }

 private:
  void skip_space_and_comments() {
    while (at_ < b_.size()) {
      const auto c = static_cast<unsigned char>(b_[at_]);
      if (c == '#') {
        while (at_ < b_.size() && b_[at_] != '\n' && b_[at_] != '\r') ++at_;
      } else if (std::isspace(c) != 0) {
        ++at_;
      } else {
        break;
      }
    }
  }

  std::string_view b_;
  const std::string& what_;
  size_t at_ = 2;  // after the magic
};

}  // namespace

ImageFormat sniff_image_format(std::string_view head) {
  if (head.size() >= 8 && std::memcmp(head.data(), kPngSignature, 8) == 0) return ImageFormat::kPng;
  if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' &&
      std::isspace(static_cast<unsigned char>(head[2])) != 0) {
    return ImageFormat::kPnm;
  }
  return ImageFormat::kOther;
}

cv::Mat decode_png(std::string_view bytes, const std::string& what) {
  if (sniff_image_format(bytes) != ImageFormat::kPng)
    throw Error("not a PNG image (no PNG signature)", {what});
  PngReader reader(bytes);
  if (!reader.ready()) throw Error("cannot decode the PNG image: libpng could not start", {what});
  PngHeader h;
  if (!reader.read_header(h))
    throw Error(std::string("not a readable PNG image: ") + reader.message(), {what});
  check_size(h.width, h.height, what);
  int channels = 1;
  if (h.color_type == PNG_COLOR_TYPE_RGB || h.color_type == PNG_COLOR_TYPE_PALETTE) {
    channels = h.transparent_entries > 0 ? 4 : 3;
  } else if (h.color_type == PNG_COLOR_TYPE_GRAY_ALPHA || h.color_type == PNG_COLOR_TYPE_RGB_ALPHA) {
    channels = 4;
  }
  const bool sixteen_bit = h.bit_depth == 16;
  cv::Mat image(static_cast<int>(h.height), static_cast<int>(h.width),
                CV_MAKETYPE(sixteen_bit ? CV_16U : CV_8U, channels));
  std::vector<png_bytep> rows = row_pointers(image);
  if (!reader.read_pixels(h, channels, sixteen_bit, rows.data())) {
    throw Error(std::string("not a readable PNG image: ") + reader.message(), {what});
  }
  return image;
}

cv::Mat decode_pnm(std::string_view bytes, const std::string& what) {
  if (sniff_image_format(bytes) != ImageFormat::kPnm)
    throw Error("not a PNM image (no P1..P6 magic)", {what});
  const char kind = bytes[1];
  const bool bitmap = kind == '1' || kind == '4';
  const bool binary = kind >= '4';
  const int channels = (kind == '3' || kind == '6') ? 3 : 1;
  PnmScanner in(bytes, what);
  const uint64_t width = in.number("width");
  const uint64_t height = in.number("height");
  const uint64_t maxval = bitmap ? 1 : in.number("maximum value");
  if (maxval == 0 || maxval > 65535)
    throw Error("not a readable PNM image: its maximum value must be 1..65535", {what});
  check_size(width, height, what);
  if (binary) in.end_of_header();
  const bool sixteen_bit = maxval > 255;
  // The file must hold the pixels its header claims before they are allocated: a header of a
  // few bytes can claim gigabytes. Binary samples take 1 or 2 bytes (PBM: 1 bit), plain ones at
  // least a digit (PBM) or a digit and a separator.
  const uint64_t all_samples = width * height * static_cast<uint64_t>(channels);
  const uint64_t least_bytes = bitmap && binary ? (width + 7) / 8 * height
                               : binary         ? all_samples * (sixteen_bit ? 2 : 1)
                               : bitmap         ? all_samples
                                                : 2 * all_samples - 1;
  if (in.rest().size() < least_bytes) {
    throw Error("not a readable PNM image: the file ends early (truncated)", {what});
  }
  cv::Mat image(static_cast<int>(height), static_cast<int>(width),
                CV_MAKETYPE(sixteen_bit ? CV_16U : CV_8U, channels));
  const auto truncated = [&] {
    return Error("not a readable PNM image: the file ends early (truncated)", {what});
  };
  // As OpenCV's PxM decoder: plain (text) 8-bit samples are scaled to 0..255, binary ones are
  // kept as they are, like all 16-bit samples; PBM's 1 is black.
  const auto scaled = [&](uint64_t v) {
    if (v > maxval) v = maxval;
    if (bitmap) return static_cast<uint16_t>(v != 0 ? 0 : 255);
    return static_cast<uint16_t>(sixteen_bit || binary ? v : v * 255 / maxval);
  };
  const auto store = [&](int y, int x, int c, uint64_t v) {
    const int channel = channels == 3 ? 2 - c : c;  // RGB in the file, BGR in the image
    if (sixteen_bit) {
      image.ptr<uint16_t>(y)[x * channels + channel] = scaled(v);
    } else {
      image.ptr<uint8_t>(y)[x * channels + channel] = static_cast<uint8_t>(scaled(v));
    }
  };
  const int w = image.cols;
  if (bitmap && binary) {
    const size_t row_bytes = (static_cast<size_t>(w) + 7) / 8;
    const std::string_view data = in.rest();
    if (data.size() < row_bytes * static_cast<size_t>(image.rows)) throw truncated();
    for (int y = 0; y < image.rows; ++y) {
      const auto* row =
          reinterpret_cast<const unsigned char*>(data.data()) + row_bytes * static_cast<size_t>(y);
      for (int x = 0; x < w; ++x) store(y, x, 0, (row[x / 8] >> (7 - x % 8)) & 1u);
    }
  } else if (binary) {
    const size_t sample_bytes = sixteen_bit ? 2 : 1;
    const size_t samples = static_cast<size_t>(w) * static_cast<size_t>(channels);
    const std::string_view data = in.rest();
    if (data.size() < samples * sample_bytes * static_cast<size_t>(image.rows)) throw truncated();
    const auto* p = reinterpret_cast<const unsigned char*>(data.data());
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < channels; ++c, p += sample_bytes) {
          store(y, x, c, sixteen_bit ? (uint64_t{p[0]} << 8) | p[1] : p[0]);  // big-endian
        }
      }
    }
  } else {
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < channels; ++c) {
          if (bitmap) {
            const int b = in.bit();
            if (b < 0) throw truncated();
            store(y, x, c, static_cast<uint64_t>(b));
          } else {
            uint64_t v = 0;
            try {
              v = in.number("pixel values");
            } catch (const Error&) {
              throw truncated();
            }
            store(y, x, c, v);
          }
        }
      }
    }
  }
  return image;
}

cv::Mat with_imread_flags(const cv::Mat& image, int flags) {
  if (flags == cv::IMREAD_UNCHANGED) return image;
  cv::Mat eight_bit = image;
  if ((flags & cv::IMREAD_ANYDEPTH) == 0 && image.depth() == CV_16U)
    image.convertTo(eight_bit, CV_8U, 1.0 / 256.0);
  const int channels = eight_bit.channels();
  cv::Mat out = eight_bit;
  if ((flags & cv::IMREAD_COLOR) != 0) {
    if (channels == 1) cv::cvtColor(eight_bit, out, cv::COLOR_GRAY2BGR);
    if (channels == 4) cv::cvtColor(eight_bit, out, cv::COLOR_BGRA2BGR);
  } else if (channels == 3) {
    cv::cvtColor(eight_bit, out, cv::COLOR_BGR2GRAY);
  } else if (channels == 4) {
    cv::cvtColor(eight_bit, out, cv::COLOR_BGRA2GRAY);
  }
  return out;
}

std::string encode_png_bytes(const cv::Mat& image, PngCompression compression) {
  const int channels = image.channels();
  if (image.empty() || image.dims != 2 || (image.depth() != CV_8U && image.depth() != CV_16U) ||
      (channels != 1 && channels != 3 && channels != 4)) {
    throw Error("cannot write PNG: expected a non-empty 8- or 16-bit image with 1, 3 or 4 channels");
  }
  std::string bytes;
  PngWriter writer(bytes);
  if (!writer.ready()) throw Error("cannot write PNG: libpng could not start");
  std::vector<png_bytep> rows = row_pointers(image);
  if (!writer.write(static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), channels,
                    image.depth() == CV_16U, compression, rows.data())) {
    throw Error(std::string("cannot write PNG: ") + writer.message());
  }
  return bytes;
}

std::string encode_pgm(const cv::Mat& image) {
  if (image.empty() || image.dims != 2 || image.type() != CV_8UC1) {
    throw Error("cannot write PGM: expected a non-empty 8-bit grey image");
  }
  std::string out = "P5\n" + std::to_string(image.cols) + " " + std::to_string(image.rows) + "\n255\n";
  out.reserve(out.size() + image.total());
  for (int y = 0; y < image.rows; ++y)
    out.append(reinterpret_cast<const char*>(image.ptr<uint8_t>(y)), static_cast<size_t>(image.cols));
  return out;
}

}  // namespace floorcue
