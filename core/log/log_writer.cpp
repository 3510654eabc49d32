#include "core/log/log_writer.hpp"

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/log/log_parse.hpp"

namespace floorcue {

namespace {

// Named apart from log_parse.cpp's Json (nlohmann::json): unity builds put the two in one unit.
using WriterJson = nlohmann::ordered_json;

// JSON has no NaN or infinity: such a value would be written as null and not read back.
double finite(double v, const char* what) {
  if (!std::isfinite(v)) throw Error(std::string("cannot write a log record: ") + what + " is not finite");
  return v;
}

WriterJson pose_json(const Pose2& p) {
  return WriterJson::array({finite(p.x_m, "a pose"), finite(p.y_m, "a pose"), finite(p.yaw_rad, "a pose")});
}

WriterJson header_json(const LogHeader& h) {
  WriterJson j;
  j["type"] = "header";
  j["format"] = kLogFormat;
  j["version"] = kLogVersion;
  if (!h.robot.empty()) j["robot"] = h.robot;
  if (!h.notes.empty()) j["notes"] = h.notes;
  j["lidars"] = WriterJson::array();
  for (const LidarInfo& l : h.lidars) j["lidars"].push_back(sensor_json(l));
  j["cameras"] = WriterJson::array();
  for (const CameraInfo& c : h.cameras) j["cameras"].push_back(sensor_json(c));
  return j;
}

struct RecordJson {
  const LogHeader& header;

  WriterJson operator()(const OdomRecord& r) const {
    return {{"type", "odom"}, {"t", r.t_s}, {"pose", pose_json(r.pose)}};
  }
  WriterJson operator()(const GroundTruthRecord& r) const {
    return {{"type", "ground_truth"}, {"t", r.t_s}, {"pose", pose_json(r.pose)}};
  }
  WriterJson operator()(const ScanRecord& r) const {
    if (r.lidar < 0 || static_cast<size_t>(r.lidar) >= header.lidars.size()) {
      throw Error("scan record refers to lidar index " + std::to_string(r.lidar) + ", not in the header");
    }
    const LidarInfo& l = header.lidars[static_cast<size_t>(r.lidar)];
    if (r.ranges_m.size() != static_cast<size_t>(l.count)) {
      throw Error("scan of lidar \"" + l.id + "\" has " + std::to_string(r.ranges_m.size()) +
                  " ranges, the header says " + std::to_string(l.count));
    }
    WriterJson ranges = WriterJson::array();
    for (double v : r.ranges_m) ranges.push_back(std::isfinite(v) ? WriterJson(v) : WriterJson(nullptr));
    return {{"type", "scan"}, {"t", r.t_s}, {"lidar", l.id}, {"ranges", std::move(ranges)}};
  }
  WriterJson operator()(const DetectionsRecord& r) const {
    if (r.camera < 0 || static_cast<size_t>(r.camera) >= header.cameras.size()) {
      throw Error("detections record refers to camera index " + std::to_string(r.camera) +
                  ", not in the header");
    }
    WriterJson objects = WriterJson::array();
    for (const Detection& d : r.objects) {
      objects.push_back(
          {{"class", d.class_name},
           {"confidence", finite(d.confidence, "a confidence")},
           {"bbox", WriterJson::array({finite(d.bbox_px[0], "a bbox"), finite(d.bbox_px[1], "a bbox"),
                                 finite(d.bbox_px[2], "a bbox"), finite(d.bbox_px[3], "a bbox")})}});
    }
    return {{"type", "detections"},
            {"t", r.t_s},
            {"camera", header.cameras[static_cast<size_t>(r.camera)].id},
            {"objects", std::move(objects)}};
  }
  WriterJson operator()(const TextRecord& r) const {
    if (r.camera < 0 || static_cast<size_t>(r.camera) >= header.cameras.size()) {
      throw Error("text record refers to camera index " + std::to_string(r.camera) + ", not in the header");
    }
    WriterJson reads = WriterJson::array();
    for (const TextRead& read : r.reads) {
      WriterJson j = {{"text", read.text}, {"confidence", finite(read.confidence, "a confidence")}};
      if (read.bbox_px) {
        const auto& b = *read.bbox_px;
        j["bbox"] = WriterJson::array({finite(b[0], "a bbox"), finite(b[1], "a bbox"), finite(b[2], "a bbox"),
                                       finite(b[3], "a bbox")});
      }
      if (read.bearing_rad) j["bearing"] = finite(*read.bearing_rad, "a bearing");
      reads.push_back(std::move(j));
    }
    return {{"type", "text"},
            {"t", r.t_s},
            {"camera", header.cameras[static_cast<size_t>(r.camera)].id},
            {"reads", std::move(reads)}};
  }
};

}  // namespace

std::string to_log_line(const LogHeader& header) { return header_json(header).dump(); }

std::string to_log_line(const LogRecord& record, const LogHeader& header) {
  return std::visit(RecordJson{header}, record).dump();
}

LogWriter::LogWriter(const std::filesystem::path& path, LogHeader header)
    : out_(path, path.extension() == ".gz"), header_(std::move(header)) {
  const std::string line = to_log_line(header_);
  (void)parse_log_header(line, path.string(), 1);  // the reader's checks: ids unique, counts, ranges
  out_.write(line + "\n");
}

LogWriter::~LogWriter() = default;

void LogWriter::write(const LogRecord& record) {
  const double t_s = record_time_s(record);
  if (!std::isfinite(t_s)) throw Error("record time is not finite", {out_.path().string()});
  if (t_s < last_t_s_) {
    throw Error("records must not go back in time: t = " + std::to_string(t_s) + " after " +
                    std::to_string(last_t_s_),
                {out_.path().string()});
  }
  out_.write(to_log_line(record, header_) + "\n");
  last_t_s_ = t_s;
}

void LogWriter::close() { out_.commit(); }

nlohmann::ordered_json sensor_json(const LidarInfo& l) {
  return {{"id", l.id},
          {"pose", pose_json(l.pose)},
          {"angle_min", l.angle_min_rad},
          {"angle_max", l.angle_max_rad},
          {"count", l.count},
          {"range_min", l.range_min_m},
          {"range_max", l.range_max_m}};
}

nlohmann::ordered_json sensor_json(const CameraInfo& c) {
  return {{"id", c.id},    {"width", c.width_px}, {"height", c.height_px}, {"fx", c.fx_px},
          {"fy", c.fy_px}, {"cx", c.cx_px},       {"cy", c.cy_px},         {"pose", pose_json(c.pose)}};
}

}  // namespace floorcue
