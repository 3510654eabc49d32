#include "core/audit/audit_log.hpp"

#include <algorithm>
#include <set>
#include <variant>

#include "core/common/error.hpp"
#include "core/common/overloaded.hpp"
#include "core/log/log_reader.hpp"
#include "core/log/tum_trajectory.hpp"

namespace floorcue {

AuditLog read_audit_log(const std::filesystem::path& log,
                        const std::optional<std::filesystem::path>& poses_tum) {
  LogReader reader(log);
  AuditLog out;
  out.file = log.string();
  out.header = reader.header();
  std::vector<GroundTruthRecord> truth;
  while (std::optional<LogRecord> record = reader.next()) {
    std::visit(Overloaded{[&](DetectionsRecord& d) {
                            out.detection_count += d.objects.size();
                            out.detections.push_back(std::move(d));
                          },
                          [&](const ScanRecord&) { ++out.scans; },
                          [&](const GroundTruthRecord& g) { truth.push_back(g); }, [](const OdomRecord&) {},
                          [](const TextRecord&) {}},
               *record);
  }
  if (out.detections.empty() || out.detection_count == 0) {
    throw Error(
        "the log has no object detections: the audit re-estimates objects from them "
        "(record type \"detections\", ../shared/spec/log-format-v1.md)",
        {out.file});
  }
  if (out.scans == 0) throw Error("the log has no LiDAR scans (record type \"scan\")", {out.file});
  if (poses_tum) {
    for (const StampedPose& p : read_tum(*poses_tum)) out.poses.push_back({p.t_s, p.pose});
    if (out.poses.empty()) throw Error("the trajectory has no poses", {poses_tum->string()});
    out.pose_source = poses_tum->string();
  } else if (!truth.empty()) {
    out.poses = std::move(truth);
    out.pose_source = "ground_truth";
  } else {
    throw Error(
        "the log has no ground truth and no trajectory was given; localizing a log first is not "
        "implemented yet: run `floorcue localize MAP " +
            out.file + " -o EST.tum` and audit with `--poses " + out.file + "=EST.tum`",
        {out.file});
  }
  return out;
}

std::map<std::string, std::string> parse_pose_assignments(const std::vector<std::string>& values,
                                                          const std::vector<std::string>& logs) {
  const std::set<std::string> known(logs.begin(), logs.end());
  std::map<std::string, std::string> out;
  for (const std::string& v : values) {
    std::optional<size_t> split;
    for (size_t at = v.find('='); at != std::string::npos; at = v.find('=', at + 1)) {
      if (known.count(v.substr(0, at)) > 0) {
        split = at;
        break;
      }
    }
    if (!split) {
      throw Error("--poses \"" + v + "\": expected LOG=EST.tum where LOG is one of the logs given");
    }
    const std::string log = v.substr(0, *split);
    const std::string tum = v.substr(*split + 1);
    if (tum.empty()) throw Error("--poses \"" + v + "\": no trajectory file after '='");
    if (!out.emplace(log, tum).second) throw Error("--poses: log \"" + log + "\" is given two trajectories");
  }
  return out;
}

}  // namespace floorcue
