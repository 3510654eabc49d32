#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/log/log_records.hpp"

namespace floorcue {

// What the audit needs of one log: its rig, its detection records and where the robot was.
// Scans are only counted so far (the geometry audit of issue 22 is not built yet).
struct AuditLog {
  std::string file;  // as given, for messages and the report
  LogHeader header;
  std::vector<DetectionsRecord> detections;
  size_t detection_count = 0;  // objects in all records
  size_t scans = 0;
  // The poses of `base` in the map, sorted by time: the log's ground truth, or a trajectory.
  std::vector<GroundTruthRecord> poses;
  std::string pose_source;  // "ground_truth" or the TUM file
};

// Reads a log for the audit. Poses come from `poses_tum` when given, else from the log's
// ground truth. floorcue::Error naming the file for a log without detection records, without
// scans, or without poses (no ground truth and no trajectory: localizing first is not built
// yet, and the message says how to do it by hand).
[[nodiscard]] AuditLog read_audit_log(const std::filesystem::path& log,
                                      const std::optional<std::filesystem::path>& poses_tum = std::nullopt);

// Parses the values of `--poses LOG=EST.tum` against the logs given on the command line: the
// part before an '=' must be one of `logs` exactly (a path may itself hold '=': the split that
// names a given log is taken). floorcue::Error for a value that names no given log, an empty
// trajectory path, or a log given two trajectories. Returns log -> trajectory.
[[nodiscard]] std::map<std::string, std::string> parse_pose_assignments(
    const std::vector<std::string>& values, const std::vector<std::string>& logs);

}  // namespace floorcue
