// ROS 2 bags with the sqlite3 storage: a folder with metadata.yaml and .db3 files whose tables
// are `topics` (id, name, type, serialization_format) and `messages` (id, topic_id,
// timestamp, data: CDR bytes).

#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <memory>

#include "core/common/error.hpp"
#include "core/rosbag/bag_reader.hpp"
#include "core/rosbag/ros_messages.hpp"

namespace floorcue::rosbag {

namespace {

namespace fs = std::filesystem;

struct CloseDb {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct Finalize {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, CloseDb>;
using Statement = std::unique_ptr<sqlite3_stmt, Finalize>;

std::string column_text(sqlite3_stmt* s, int i) {
  const unsigned char* text = sqlite3_column_text(s, i);
  return text ? reinterpret_cast<const char*>(text) : "";
}

// The .db3 files of the bag: those metadata.yaml names, or the one given, or all in the folder.
std::vector<fs::path> storage_files(const fs::path& path) {
  if (!fs::is_directory(path) && path.extension() == ".db3") return {path};
  const fs::path dir = fs::is_directory(path) ? path : path.parent_path();
  std::vector<fs::path> files;
  const fs::path metadata = dir / "metadata.yaml";
  if (fs::exists(metadata)) {
    try {
      const YAML::Node info = YAML::LoadFile(metadata.string())["rosbag2_bagfile_information"];
      const std::string storage = info["storage_identifier"].as<std::string>("sqlite3");
      if (storage != "sqlite3")
        throw Error("storage \"" + storage + "\" is not supported (only sqlite3)", {metadata.string()});
      const std::string compression = info["compression_format"].as<std::string>("");
      if (!compression.empty())
        throw Error("compressed bags (" + compression + ") are not supported", {metadata.string()});
      // Only files inside the bag's folder: a bag someone sent names no file elsewhere (issue 23).
      for (const YAML::Node& f : info["relative_file_paths"]) {
        const std::string name = f.as<std::string>();
        const fs::path relative = fs::path(name).lexically_normal();
        if (relative.empty() || relative.has_root_path() || *relative.begin() == "..") {
          throw Error("relative_file_paths names " + name + ", which is not a file inside the bag's folder",
                      {metadata.string()});
        }
        files.push_back(dir / relative);
      }
    } catch (const YAML::Exception& e) {
      throw Error(std::string("cannot read metadata.yaml: ") + e.what(), {metadata.string()});
    }
  }
  if (files.empty()) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".db3") files.push_back(e.path());
    std::sort(files.begin(), files.end());
  }
  if (files.empty()) throw Error("no metadata.yaml and no .db3 file: not a ROS 2 bag", {path.string()});
  return files;
}

class Ros2Bag final : public BagReader {
 public:
  explicit Ros2Bag(const fs::path& path) : files_(storage_files(path)) {
    std::map<std::string, BagTopic> topics;
    each_row(
        "SELECT t.name, t.type, t.serialization_format, "
        "(SELECT COUNT(*) FROM messages m WHERE m.topic_id = t.id) FROM topics t",
        [&](sqlite3_stmt* row) {
          BagTopic& t = topics[column_text(row, 0)];
          t.name = column_text(row, 0);
          t.type = normalize_type(column_text(row, 1));
          t.message_count += static_cast<std::uint64_t>(sqlite3_column_int64(row, 3));
          const std::string serialization = column_text(row, 2);
          if (serialization != "cdr") non_cdr_[t.name] = serialization;
        });
    for (auto& [name, topic] : topics) topics_.push_back(topic);
  }

  [[nodiscard]] const std::vector<BagTopic>& topics() const override { return topics_; }
  [[nodiscard]] WireFormat format() const override { return WireFormat::kCdr; }

  void read(const std::set<std::string>& topics, const std::function<void(const BagMessage&)>& fn) override {
    for (const std::string& t : topics) {
      if (const auto bad = non_cdr_.find(t); bad != non_cdr_.end())
        throw Error("topic " + t + " is serialized as \"" + bad->second + "\", not cdr",
                    {files_.front().string()});
    }
    each_row(
        "SELECT t.name, t.type, m.timestamp, m.data FROM messages m "
        "JOIN topics t ON m.topic_id = t.id ORDER BY m.timestamp, m.id",
        [&](sqlite3_stmt* row) {
          const std::string name = column_text(row, 0);
          if (!topics.contains(name)) return;
          const std::string type = normalize_type(column_text(row, 1));
          const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(row, 3));
          const auto size = static_cast<std::size_t>(sqlite3_column_bytes(row, 3));
          fn(BagMessage{name, type, static_cast<double>(sqlite3_column_int64(row, 2)) * 1e-9, {bytes, size}});
        });
  }

 private:
  // Runs `sql` on every .db3 file of the bag and calls `fn` for each row.
  void each_row(const char* sql, const std::function<void(sqlite3_stmt*)>& fn) const {
    for (const fs::path& f : files_) {
      Db db = open(f);
      Statement s = prepare(db, f, sql);
      int rc = 0;
      while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) fn(s.get());
      check_done(db, f, rc);
    }
  }
  static Db open(const fs::path& f) {
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(f.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
    Db db(raw);
    if (rc != SQLITE_OK)
      throw Error(std::string("cannot open the sqlite3 file: ") + sqlite3_errmsg(db.get()), {f.string()});
    return db;
  }
  static Statement prepare(Db& db, const fs::path& f, const char* sql) {
    sqlite3_stmt* raw = nullptr;
    const int rc = sqlite3_prepare_v2(db.get(), sql, -1, &raw, nullptr);
    Statement s(raw);
    if (rc != SQLITE_OK)
      throw Error(std::string("not a ROS 2 bag database: ") + sqlite3_errmsg(db.get()), {f.string()});
    return s;
  }
  static void check_done(Db& db, const fs::path& f, int rc) {
    if (rc != SQLITE_DONE)
      throw Error(std::string("cannot read the bag: ") + sqlite3_errmsg(db.get()), {f.string()});
  }

  std::vector<fs::path> files_;
  std::vector<BagTopic> topics_;
  std::map<std::string, std::string> non_cdr_;  // topic -> serialization format
};

}  // namespace

std::unique_ptr<BagReader> open_ros2_bag(const fs::path& path) { return std::make_unique<Ros2Bag>(path); }

}  // namespace floorcue::rosbag
