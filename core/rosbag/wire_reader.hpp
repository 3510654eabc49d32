#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace floorcue::rosbag {

// How a bag serializes its messages.
enum class WireFormat {
  kRos1,  // ROS 1: little-endian, packed; strings and sequences carry a uint32 length
  kCdr,   // ROS 2: OMG CDR with a 4-byte encapsulation header; primitives aligned to their size
};

// Reads the primitives of one serialized message in order. Alignment (CDR) is relative to the
// byte after the encapsulation header. Reading past the end throws floorcue::Error
// ("message is truncated"); callers add the topic and message number.
class WireReader {
 public:
  WireReader(std::span<const std::uint8_t> data, WireFormat format);

  std::uint8_t u8();
  std::int16_t i16();
  std::uint32_t u32();
  std::int32_t i32();
  std::int64_t i64();
  float f32();
  double f64();
  std::string str();
  // A sequence's element count, checked against the bytes left (each element is at least
  // `min_element_bytes` long), so a corrupt count cannot make a caller allocate gigabytes.
  std::uint32_t sequence_length(std::size_t min_element_bytes);
  void skip_f64(int n);
  void skip_bytes(std::size_t n);
  // std_msgs/Header: the stamp in seconds and the frame id (ROS 1 also has a seq, skipped).
  double header(std::string& frame_id);

  [[nodiscard]] WireFormat format() const { return format_; }

 private:
  template <class T>
  T read();
  void need(std::size_t bytes) const;

  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  std::size_t origin_ = 0;  // CDR alignment is relative to this offset
  WireFormat format_;
};

}  // namespace floorcue::rosbag
