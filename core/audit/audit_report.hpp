#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/audit/audit.hpp"

namespace floorcue {

// DIR/report.json (schemas/audit-report.schema.json).
[[nodiscard]] nlohmann::ordered_json audit_report_json(const AuditResult& result, const std::string& map_file,
                                                       const AuditConfig& config);

// The level with its mapped rectangles, and over them each finding: a moved object's old
// rectangle dashed in red with an arrow to the proposed one in green, a missing object crossed
// out in red, an unmapped object's proposed rectangle in green. Each finding is numbered as in
// the report.
[[nodiscard]] cv::Mat audit_picture(const SemanticMap& map, const AuditResult& result);

// DIR/report.md: a summary, the findings table and `picture_file` (relative to the report).
[[nodiscard]] std::string audit_report_markdown(const AuditResult& result, const std::string& map_file,
                                                const std::string& picture_file, double apply_confidence);

}  // namespace floorcue
