#include "core/audit/audit_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/render/map_render.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

double audit_round(double v, double per_unit = 1000.0) { return std::round(v * per_unit) / per_unit; }

Json rect_json(const Rect& r) {
  return Json::array(
      {audit_round(r.x_min_m), audit_round(r.y_min_m), audit_round(r.x_max_m), audit_round(r.y_max_m)});
}

Json audit_finding_json(const Finding& f, size_t index) {
  Json j;
  j["id"] = "F" + std::to_string(index + 1);
  j["kind"] = to_string(f.kind);
  j["level"] = f.level_id;
  j["object_id"] = f.object_id == 0 ? Json(nullptr) : Json(f.object_id);
  j["class"] = f.class_name;
  j["location_m"] = Json::array({audit_round(f.location_m.x()), audit_round(f.location_m.y())});
  j["mapped_rect"] = f.mapped_rect ? rect_json(*f.mapped_rect) : Json(nullptr);
  j["proposed_rect"] = f.proposed_rect ? rect_json(*f.proposed_rect) : Json(nullptr);
  if (f.covariance_m2) {
    const Eigen::Matrix2d& c = *f.covariance_m2;
    j["covariance_m2"] = Json::array({Json::array({audit_round(c(0, 0), 1e6), audit_round(c(0, 1), 1e6)}),
                                      Json::array({audit_round(c(1, 0), 1e6), audit_round(c(1, 1), 1e6)})});
  } else {
    j["covariance_m2"] = nullptr;
  }
  const Evidence& e = f.evidence;
  j["evidence"] = {{"frames", e.frames},
                   {"views", e.views},
                   {"detections", e.rays},
                   {"logs", e.logs},
                   {"bearing_spread_rad", audit_round(e.bearing_spread_rad)},
                   {"expected_frames", e.expected_frames}};
  j["confidence"] = audit_round(f.confidence);
  return j;
}

const Rgb kAuditOld{214, 39, 40};
const Rgb kAuditNew{0, 150, 60};

LegendEntry audit_entry(const std::string& label, const Rgb& c) {
  return {label, with_alpha(c, 90), c, SwatchKind::kFillOutline};
}

// A rectangle's outline in dashes of about 0.15 m.
void dashed_rect(Canvas& canvas, const Rect& r, const Rgba& color, int thickness) {
  const Point2 corners[4] = {
      {r.x_min_m, r.y_min_m}, {r.x_max_m, r.y_min_m}, {r.x_max_m, r.y_max_m}, {r.x_min_m, r.y_max_m}};
  constexpr double kDash = 0.15;
  for (int k = 0; k < 4; ++k) {
    const Point2 a = corners[k];
    const Point2 b = corners[(k + 1) % 4];
    const double len = (b - a).norm();
    for (double s = 0.0; s < len; s += 2 * kDash) {
      canvas.line(a + (b - a) * (s / len), a + (b - a) * (std::min(s + kDash, len) / len), color, thickness);
    }
  }
}

}  // namespace

Json audit_report_json(const AuditResult& result, const std::string& map_file, const AuditConfig& config) {
  Json j;
  j["format"] = "floorcue-audit-report";
  j["version"] = 1;
  j["map"] = map_file;
  j["level"] = result.level_id;
  j["logs"] = Json::array();
  for (const AuditedLog& l : result.logs) {
    j["logs"].push_back({{"file", l.file},
                         {"poses", l.pose_source},
                         {"frames", l.frames},
                         {"detections", l.detections},
                         {"used_detections", l.rays},
                         {"scans", l.scans}});
  }
  j["parameters"] = {{"min_frames", config.min_frames},
                     {"min_views", config.min_views},
                     {"min_bearing_spread_rad", config.min_bearing_spread_rad},
                     {"bearing_sigma_rad", config.triangulation.bearing_sigma_rad},
                     {"association_gate_m", config.association_gate_m},
                     {"min_shift_m", config.min_shift_m},
                     {"moved_chi2", config.moved_chi2},
                     {"visible_range_m", config.visible_range_m},
                     {"min_expected_frames", config.min_expected_frames},
                     {"apply_confidence", config.apply_confidence},
                     {"seed", config.seed}};
  Json counts = {{"moved", 0}, {"missing", 0}, {"unmapped", 0}};
  j["findings"] = Json::array();
  for (size_t i = 0; i < result.findings.size(); ++i) {
    const Finding& f = result.findings[i];
    counts[to_string(f.kind)] = counts[to_string(f.kind)].get<int>() + 1;
    j["findings"].push_back(audit_finding_json(f, i));
  }
  j["summary"] = counts;
  j["objects"] = Json::array();
  for (const AuditedObject& o : result.objects) {
    j["objects"].push_back({{"id", o.object_id},
                            {"class", o.class_name},
                            {"frames", o.frames},
                            {"expected_frames", o.expected_frames},
                            {"estimate_m", o.estimate_m ? Json::array({audit_round(o.estimate_m->x()),
                                                                       audit_round(o.estimate_m->y())})
                                                        : Json(nullptr)},
                            {"sd_m", o.estimate_m ? Json(audit_round(o.sd_m)) : Json(nullptr)}});
  }
  return j;
}

cv::Mat audit_picture(const SemanticMap& map, const AuditResult& result) {
  const Level& level = map.levels.at(result.level);
  RenderOptions o;
  const std::string title = default_title(map, level) + ": audit";
  Legend legend = map_legend(map, level, o);
  legend.sections.insert(legend.sections.begin(),
                         LegendSection{"Audit",
                                       {audit_entry("as mapped (moved, missing)", kAuditOld),
                                        audit_entry("proposed (moved, unmapped)", kAuditNew)}});
  Canvas canvas = make_map_canvas(level, o, legend, title);
  draw_map_content(canvas, map, level, o);
  TextStyle label;
  label.font_scale = 0.4;
  label.halo = true;
  label.h_align = HAlign::kCenter;
  label.v_align = VAlign::kMiddle;
  for (size_t i = 0; i < result.findings.size(); ++i) {
    const Finding& f = result.findings[i];
    if (f.mapped_rect) dashed_rect(canvas, *f.mapped_rect, with_alpha(kAuditOld), 2);
    if (f.kind == FindingKind::kMissing && f.mapped_rect) {
      const Rect& r = *f.mapped_rect;
      canvas.line({r.x_min_m, r.y_min_m}, {r.x_max_m, r.y_max_m}, with_alpha(kAuditOld), 2);
      canvas.line({r.x_min_m, r.y_max_m}, {r.x_max_m, r.y_min_m}, with_alpha(kAuditOld), 2);
    }
    if (f.proposed_rect) {
      canvas.fill_rect(*f.proposed_rect, with_alpha(kAuditNew, 70));
      canvas.outline_rect(*f.proposed_rect, with_alpha(kAuditNew), 2);
    }
    if (f.kind == FindingKind::kMoved && f.mapped_rect) {
      canvas.arrow(f.mapped_rect->center(), f.location_m, with_alpha(kAuditNew), 2, 8);
    }
    label.color = f.kind == FindingKind::kMissing ? kAuditOld : kAuditNew;
    canvas.text(f.location_m + Point2(0.0, 0.35), "F" + std::to_string(i + 1), label);
  }
  draw_map_annotations(canvas, title, legend, o);
  return canvas.image().clone();
}

std::string audit_report_markdown(const AuditResult& result, const std::string& map_file,
                                  const std::string& picture_file, double apply_confidence) {
  std::ostringstream md;
  int counts[3] = {0, 0, 0};
  for (const Finding& f : result.findings) ++counts[static_cast<int>(f.kind)];
  md << "# Audit of " << map_file << ", level " << result.level_id << "\n\n";
  md << "Logs:\n\n";
  for (const AuditedLog& l : result.logs) {
    md << "- `" << l.file << "`: " << l.frames << " frames, " << l.rays << " detections used of "
       << l.detections << ", poses from "
       << (l.pose_source == "ground_truth" ? "its ground truth" : "`" + l.pose_source + "`") << "\n";
  }
  md << "\n**" << result.findings.size() << " findings**: " << counts[0] << " moved, " << counts[1]
     << " missing, " << counts[2]
     << " unmapped objects. `--write-map` applies those of confidence >= " << apply_confidence << ".\n\n";
  md << "![The map with the mapped (red) and proposed (green) rectangles](" << picture_file << ")\n\n";
  if (result.findings.empty()) return md.str();
  md << "| # | kind | object | class | where (m) | shift (m) | sd (m) | frames | views | confidence |\n";
  md << "|---|---|---|---|---|---:|---:|---:|---:|---:|\n";
  for (size_t i = 0; i < result.findings.size(); ++i) {
    const Finding& f = result.findings[i];
    char where[64];
    std::snprintf(where, sizeof where, "%.2f, %.2f", f.location_m.x(), f.location_m.y());
    char shift[32] = "";
    if (f.kind == FindingKind::kMoved && f.mapped_rect) {
      std::snprintf(shift, sizeof shift, "%.2f", (f.location_m - f.mapped_rect->center()).norm());
    }
    char sd[32] = "";
    if (f.covariance_m2) {
      std::snprintf(sd, sizeof sd, "%.2f", std::sqrt(std::max(f.covariance_m2->trace(), 0.0)));
    }
    char conf[16];
    std::snprintf(conf, sizeof conf, "%.2f", f.confidence);
    const std::string frames =
        f.kind == FindingKind::kMissing
            ? std::to_string(f.evidence.frames) + " of " + std::to_string(f.evidence.expected_frames)
            : std::to_string(f.evidence.frames);
    md << "| F" << (i + 1) << " | " << to_string(f.kind) << " | "
       << (f.object_id == 0 ? std::string("new") : "#" + std::to_string(f.object_id)) << " | " << f.class_name
       << " | " << where << " | " << shift << " | " << sd << " | " << frames << " | " << f.evidence.views
       << " | " << conf << " |\n";
  }
  md << "\nMissing: frames are those with a detection of the object's class near it, of the frames in which "
        "it was in a camera's view and line of sight. sd: sqrt of the trace of the covariance.\n";
  return md.str();
}

}  // namespace floorcue
