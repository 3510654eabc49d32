#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/common/error.hpp"
#include "core/rosbag/ros_messages.hpp"
#include "core/rosbag/wire_reader.hpp"

namespace floorcue::rosbag {
namespace {

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

TEST(WireReader, CdrAlignsRelativeToTheEncapsulationHeader) {
  // header | u8 7 | 7 pad | f64 2.5 | u32 len 3 | "ab\0"
  std::vector<std::uint8_t> b{0x00, 0x01, 0x00, 0x00, 7, 0, 0, 0, 0, 0, 0, 0};
  put(b, 2.5);
  put(b, std::uint32_t{3});
  b.insert(b.end(), {'a', 'b', 0});
  WireReader in(b, WireFormat::kCdr);
  EXPECT_EQ(in.u8(), 7);
  EXPECT_EQ(in.f64(), 2.5);
  EXPECT_EQ(in.str(), "ab");
}

TEST(WireReader, Ros1IsPackedAndStringsHaveNoTerminator) {
  std::vector<std::uint8_t> b{7};
  put(b, 2.5);
  put(b, std::uint32_t{2});
  b.insert(b.end(), {'a', 'b'});
  WireReader in(b, WireFormat::kRos1);
  EXPECT_EQ(in.u8(), 7);
  EXPECT_EQ(in.f64(), 2.5);
  EXPECT_EQ(in.str(), "ab");
}

TEST(WireReader, TruncatedMessagesAndHugeSequencesAreErrors) {
  std::vector<std::uint8_t> b;
  put(b, std::uint32_t{1000000});  // a sequence of a million elements in 4 bytes
  WireReader in(b, WireFormat::kRos1);
  EXPECT_THROW((void)in.sequence_length(4), Error);
  WireReader short_read(std::vector<std::uint8_t>{1, 2}, WireFormat::kRos1);
  EXPECT_THROW((void)short_read.u32(), Error);
  EXPECT_THROW(WireReader(std::vector<std::uint8_t>{0x00, 0x00, 0, 0}, WireFormat::kCdr),
               Error);  // big-endian
}

TEST(RosMessages, TypeNamesOfRos2AreNormalized) {
  EXPECT_EQ(normalize_type("sensor_msgs/msg/LaserScan"), "sensor_msgs/LaserScan");
  EXPECT_EQ(normalize_type("nav_msgs/Odometry"), "nav_msgs/Odometry");
}

}  // namespace
}  // namespace floorcue::rosbag
