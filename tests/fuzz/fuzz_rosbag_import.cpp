// Fuzz target: ROS bag import (core/rosbag/bag_import.hpp) over a bag held in the input: the
// message decoders (ROS 1 and CDR wire formats), the frame tree, the camera intrinsics and the
// detection mapping. The bag container itself (rosbag_storage for ROS 1, sqlite3 for ROS 2) is
// those libraries' code and is not fuzzed here.
//
// Input: byte 0 chooses the wire format (even ROS 1, odd CDR); then messages, each
// [topic index (u8)] [length (u16, little-endian)] [bytes], on the fixed topics below, which are
// the ones tests/data/rosbag/log_to_ros{1,2}_bag.py write for tests/data/log/spec-example.
// Seeds: bags written by those scripts (tests/fuzz/run passes them in
// FLOORCUE_FUZZ_SEED_BAGS), converted to this layout.
#include <cstdint>
#include <cstdlib>
#include <sstream>

#include "core/rosbag/bag_import.hpp"
#include "tests/fuzz/support.hpp"

namespace {

using namespace floorcue;
using namespace floorcue::rosbag;

struct Topic {
  const char* name;
  const char* type;
};
constexpr Topic kTopics[] = {
    {"/tf_static", "tf2_msgs/TFMessage"},           {"/tf", "tf2_msgs/TFMessage"},
    {"/scan_front", "sensor_msgs/LaserScan"},       {"/odom", "nav_msgs/Odometry"},
    {"/ground_truth", "geometry_msgs/PoseStamped"}, {"/cam0/camera_info", "sensor_msgs/CameraInfo"},
    {"/yolo", "nmcl_msgs/YoloCombinedArray"},       {"/cam0/detections", "vision_msgs/Detection2DArray"},
};
constexpr size_t kTopicCount = sizeof kTopics / sizeof kTopics[0];

struct Message {
  size_t topic;
  std::span<const uint8_t> data;
};

class FuzzBag final : public BagReader {
 public:
  FuzzBag(WireFormat format, std::vector<Message> messages)
      : format_(format), messages_(std::move(messages)) {
    for (const Topic& t : kTopics) topics_.push_back({t.name, t.type, 0});
    for (const Message& m : messages_) ++topics_[m.topic].message_count;
  }
  [[nodiscard]] const std::vector<BagTopic>& topics() const override { return topics_; }
  [[nodiscard]] WireFormat format() const override { return format_; }
  void read(const std::set<std::string>& wanted, const std::function<void(const BagMessage&)>& fn) override {
    double t = 0.0;
    for (const Message& m : messages_) {
      t += 0.01;
      const BagTopic& topic = topics_[m.topic];
      if (wanted.count(topic.name) != 0) fn(BagMessage{topic.name, topic.type, t, m.data});
    }
  }

 private:
  WireFormat format_;
  std::vector<Message> messages_;
  std::vector<BagTopic> topics_;
};

BagImportOptions options_for(WireFormat format) {
  BagImportOptions o;
  o.scans = {{"/scan_front", "front"}};
  o.odom_topic = "/odom";
  o.detections = {{format == WireFormat::kRos1 ? "/yolo" : "/cam0/detections", ""}};
  o.ground_truth_topic = "/ground_truth";
  o.class_names = {"door", "sink", "whiteboard"};
  return o;
}

void append_message(std::string& out, size_t topic, std::span<const uint8_t> data) {
  const size_t n = std::min<size_t>(data.size(), 0xffff);
  out.push_back(static_cast<char>(topic));
  out.push_back(static_cast<char>(n & 0xff));
  out.push_back(static_cast<char>(n >> 8));
  out.append(reinterpret_cast<const char*>(data.data()), n);
}

// One seed per bag in FLOORCUE_FUZZ_SEED_BAGS (paths separated by ':').
std::vector<std::string> seeds_from_bags() {
  std::vector<std::string> seeds;
  const char* list = std::getenv("FLOORCUE_FUZZ_SEED_BAGS");
  if (list == nullptr) return seeds;
  std::stringstream paths(list);
  for (std::string path; std::getline(paths, path, ':');) {
    if (path.empty()) continue;
    try {
      const std::unique_ptr<BagReader> bag = open_bag(path);
      std::string seed(1, bag->format() == WireFormat::kRos1 ? '\0' : '\1');
      std::set<std::string> names;
      for (const Topic& t : kTopics) names.insert(t.name);
      bag->read(names, [&](const BagMessage& m) {
        for (size_t i = 0; i < kTopicCount; ++i)
          if (m.topic == kTopics[i].name) append_message(seed, i, m.data);
      });
      seeds.push_back(std::move(seed));
    } catch (const Error& e) {
      std::fprintf(stderr, "fuzz_rosbag_import: seed bag skipped: %s\n", e.what());
    }
  }
  return seeds;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::write_seeds_if_asked(seeds_from_bags());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const WireFormat format = data[0] % 2 == 0 ? WireFormat::kRos1 : WireFormat::kCdr;
  std::vector<Message> messages;
  size_t at = 1;
  while (at + 3 <= size) {
    const size_t topic = data[at] % kTopicCount;
    const size_t n = std::min<size_t>(data[at + 1] | (size_t{data[at + 2]} << 8), size - at - 3);
    messages.push_back({topic, {data + at + 3, n}});
    at += 3 + n;
  }
  FuzzBag bag(format, std::move(messages));
  fuzz::expect_clean([&] { (void)import_bag(bag, "fuzz.bag", options_for(format)); });
  return 0;
}
