#include "core/rosbag/wire_reader.hpp"

#include <bit>
#include <cstring>

#include "core/common/error.hpp"

namespace floorcue::rosbag {

static_assert(std::endian::native == std::endian::little, "the bag readers assume a little-endian host");

WireReader::WireReader(std::span<const std::uint8_t> data, WireFormat format) : data_(data), format_(format) {
  if (format_ == WireFormat::kCdr) {
    // Encapsulation header: 0x00 0x01 is CDR little-endian (0x00 0x00 big-endian), then 2 option bytes.
    need(4);
    if (data_[0] != 0x00 || data_[1] != 0x01)
      throw Error("not a little-endian CDR message (encapsulation " + std::to_string(data_[0]) + " " +
                  std::to_string(data_[1]) + ")");
    pos_ = origin_ = 4;
  }
}

void WireReader::need(std::size_t bytes) const {
  if (bytes > data_.size() - pos_) throw Error("message is truncated");
}

template <class T>
T WireReader::read() {
  if (format_ == WireFormat::kCdr) {
    const std::size_t misalign = (pos_ - origin_) % sizeof(T);
    if (misalign != 0) {
      need(sizeof(T) - misalign);
      pos_ += sizeof(T) - misalign;
    }
  }
  need(sizeof(T));
  T value;
  std::memcpy(&value, data_.data() + pos_, sizeof(T));
  pos_ += sizeof(T);
  return value;
}

std::uint8_t WireReader::u8() { return read<std::uint8_t>(); }
std::int16_t WireReader::i16() { return read<std::int16_t>(); }
std::uint32_t WireReader::u32() { return read<std::uint32_t>(); }
std::int32_t WireReader::i32() { return read<std::int32_t>(); }
std::int64_t WireReader::i64() { return read<std::int64_t>(); }
float WireReader::f32() { return read<float>(); }
double WireReader::f64() { return read<double>(); }

std::string WireReader::str() {
  std::size_t n = u32();
  need(n);
  const char* begin = reinterpret_cast<const char*>(data_.data() + pos_);
  pos_ += n;
  // A CDR string's length counts its terminating NUL.
  if (format_ == WireFormat::kCdr && n > 0 && begin[n - 1] == '\0') --n;
  return std::string(begin, n);
}

std::uint32_t WireReader::sequence_length(std::size_t min_element_bytes) {
  const std::uint32_t n = u32();
  if (min_element_bytes > 0 && n > (data_.size() - pos_) / min_element_bytes)
    throw Error("message is truncated (a sequence of " + std::to_string(n) + " elements)");
  return n;
}

void WireReader::skip_f64(int n) {
  for (int i = 0; i < n; ++i) (void)f64();
}

void WireReader::skip_bytes(std::size_t n) {
  need(n);
  pos_ += n;
}

double WireReader::header(std::string& frame_id) {
  double t_s = 0.0;
  if (format_ == WireFormat::kRos1) {
    (void)u32();  // seq
    const std::uint32_t sec = u32();
    const std::uint32_t nsec = u32();
    t_s = sec + nsec * 1e-9;
  } else {
    const std::int32_t sec = i32();
    const std::uint32_t nsec = u32();
    t_s = sec + nsec * 1e-9;
  }
  frame_id = str();
  return t_s;
}

}  // namespace floorcue::rosbag
