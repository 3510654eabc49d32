// ROS 1 bags (format 2.0) through Debian's rosbag_storage: chunks, compression and the index
// are the library's; floorcue decodes the serialized bytes (core/rosbag/ros_messages.cpp).

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <map>

#include "core/common/error.hpp"
#include "core/rosbag/bag_reader.hpp"

namespace floorcue::rosbag {

namespace {

namespace fs = std::filesystem;

template <class Msg>
std::pair<std::string, std::string> md5_of() {
  return {ros::message_traits::DataType<Msg>::value(), ros::message_traits::MD5Sum<Msg>::value()};
}

// The definitions floorcue decodes, where Debian packages the message headers: a bag whose
// type of the same name has another definition (another MD5) is refused rather than misread.
const std::map<std::string, std::string>& known_md5s() {
  static const std::map<std::string, std::string> md5s = {
      md5_of<sensor_msgs::LaserScan>(),
      md5_of<sensor_msgs::CameraInfo>(),
      md5_of<nav_msgs::Odometry>(),
      md5_of<geometry_msgs::PoseStamped>(),
      md5_of<geometry_msgs::PoseWithCovarianceStamped>(),
      md5_of<tf2_msgs::TFMessage>(),
  };
  return md5s;
}

class Ros1Bag final : public BagReader {
 public:
  explicit Ros1Bag(const fs::path& path) : path_(path.string()) {
    std::error_code ec;
    file_size_ = fs::file_size(path, ec);
    try {
      bag_.open(path_, ::rosbag::bagmode::Read);
      std::map<std::string, BagTopic> topics;
      ::rosbag::View all(bag_);
      for (const ::rosbag::ConnectionInfo* c : all.getConnections()) {
        BagTopic& t = topics[c->topic];
        t.name = c->topic;
        t.type = c->datatype;
        const auto known = known_md5s().find(c->datatype);
        if (known != known_md5s().end() && known->second != c->md5sum) mismatched_[c->topic] = c->md5sum;
      }
      for (auto& [name, topic] : topics) {
        topic.message_count = ::rosbag::View(bag_, ::rosbag::TopicQuery(name)).size();
        topics_.push_back(topic);
      }
    } catch (const std::exception& e) {
      throw Error(std::string("cannot read the ROS 1 bag: ") + e.what(), {path_});
    }
  }

  [[nodiscard]] const std::vector<BagTopic>& topics() const override { return topics_; }
  [[nodiscard]] WireFormat format() const override { return WireFormat::kRos1; }

  void read(const std::set<std::string>& topics, const std::function<void(const BagMessage&)>& fn) override {
    for (const std::string& t : topics) {
      if (const auto bad = mismatched_.find(t); bad != mismatched_.end())
        throw Error("topic " + t + " has a definition of its type other than the one floorcue reads (MD5 " +
                        bad->second + ")",
                    {path_});
    }
    std::vector<std::uint8_t> buffer;
    try {
      ::rosbag::View view(bag_, ::rosbag::TopicQuery(std::vector<std::string>(topics.begin(), topics.end())));
      for (const ::rosbag::MessageInstance& m : view) {
        // rosbag_storage copies a record's stated length without checking it against its chunk:
        // a length beyond the file is a corrupt bag, not a read (smaller lies it cannot see).
        if (m.size() > file_size_)
          throw Error("corrupt bag: a message of " + std::to_string(m.size()) + " bytes on " + m.getTopic() +
                          " in a file of " + std::to_string(file_size_),
                      {path_});
        buffer.resize(m.size());
        ros::serialization::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
        m.write(out);
        fn(BagMessage{m.getTopic(), m.getDataType(), m.getTime().toSec(), buffer});
      }
    } catch (const Error&) {
      throw;                             // the importer's, already located
    } catch (const std::exception& e) {  // rosbag_storage's, roslz4's, bz2's
      throw Error(std::string("cannot read the ROS 1 bag: ") + e.what(), {path_});
    }
  }

 private:
  std::string path_;
  std::uintmax_t file_size_ = 0;
  ::rosbag::Bag bag_;
  std::vector<BagTopic> topics_;
  std::map<std::string, std::string> mismatched_;  // topic -> its MD5
};

}  // namespace

std::unique_ptr<BagReader> open_ros1_bag(const fs::path& path) { return std::make_unique<Ros1Bag>(path); }

}  // namespace floorcue::rosbag
