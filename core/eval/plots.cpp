#include "core/eval/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/eval/summary.hpp"
#include "core/render/annotations.hpp"
#include "core/render/canvas.hpp"
#include "core/render/map_render.hpp"

namespace floorcue {

namespace {

constexpr Rgb kTruthColor{0, 0, 0};
constexpr Rgb kAxisColor{80, 80, 80};
constexpr Rgb kGridColor{225, 225, 225};
constexpr Rgb kThresholdColor{200, 0, 0};

const EvaluatedRun* first_run(const EvaluationResult& r, Method m, size_t log) {
  for (const EvaluatedRun& run : r.results) {
    if (run.method == m && run.log == log && run.run == 0) return &run;
  }
  return nullptr;
}

// 1, 2 or 5 times a power of ten, about range / ticks.
double nice_step(double range, int ticks) {
  const double raw = range / std::max(1, ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double f : {1.0, 2.0, 5.0}) {
    if (f * p >= raw) return f * p;
  }
  return 10.0 * p;
}

std::string tick_label(double v, double step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", step < 1.0 ? (step < 0.1 ? 2 : 1) : 0, v);
  return buf;
}

// A plot area of w x h pixels whose world units are pixels, y up (Canvas's plot frame).
struct Chart {
  double x0, x1, y0, y1;  // data ranges
  int w_px, h_px;
  [[nodiscard]] Point2 at(double x, double y) const {
    const double yc = std::clamp(y, y0, y1);
    return {(x - x0) / (x1 - x0) * w_px, (yc - y0) / (y1 - y0) * h_px};
  }
};

Canvas chart_canvas(const Chart& c, const Margins& m) {
  return Canvas(OccupancyGrid(c.w_px, c.h_px, 1.0, {0, 0}), 1, m);
}

void draw_axes(Canvas& canvas, const Chart& c, const std::string& x_label, const std::string& y_label,
               bool x_ticks) {
  const TextStyle tick{
      .font_scale = 0.4, .color = kAxisColor, .h_align = HAlign::kRight, .v_align = VAlign::kMiddle};
  const double ys = nice_step(c.y1 - c.y0, 5);
  for (double y = c.y0; y <= c.y1 + 1e-9; y += ys) {
    canvas.line(c.at(c.x0, y), c.at(c.x1, y), with_alpha(kGridColor));
    canvas.text(c.at(c.x0, y) - Point2(6, 0), tick_label(y, ys), tick);
  }
  if (x_ticks) {
    const double xs = nice_step(c.x1 - c.x0, 6);
    TextStyle t = tick;
    t.h_align = HAlign::kCenter;
    t.v_align = VAlign::kTop;
    for (double x = std::ceil(c.x0 / xs) * xs; x <= c.x1 + 1e-9; x += xs) {
      canvas.line(c.at(x, c.y0), c.at(x, c.y0) - Point2(0, 4), with_alpha(kAxisColor));
      canvas.text(c.at(x, c.y0) - Point2(0, 8), tick_label(x, xs), t);
    }
  }
  canvas.line(c.at(c.x0, c.y0), c.at(c.x1, c.y0), with_alpha(kAxisColor));
  canvas.line(c.at(c.x0, c.y0), c.at(c.x0, c.y1), with_alpha(kAxisColor));
  const cv::Rect area = canvas.map_area_px();
  const TextStyle label{
      .font_scale = 0.45, .color = kAxisColor, .h_align = HAlign::kCenter, .v_align = VAlign::kTop};
  if (!x_label.empty()) {
    canvas.text_px({area.x + area.width / 2.0, area.y + area.height + 24.0}, x_label, label);
  }
  TextStyle yl = label;
  yl.h_align = HAlign::kLeft;
  yl.v_align = VAlign::kBaseline;
  canvas.text_px({4.0, area.y - 8.0}, y_label, yl);
}

constexpr TextStyle kTitleStyle{.font_scale = 0.55, .thickness_px = 1};

void draw_title(Canvas& canvas, const std::string& title) { canvas.text_px({8.0, 8.0}, title, kTitleStyle); }

LegendEntry line_entry(const std::string& label, const Rgb& color) {
  return {label, with_alpha(color), color, SwatchKind::kLine};
}

}  // namespace

Rgb method_color(Method method) {
  switch (method) {
    case Method::kMcl:
      return {31, 119, 180};  // blue
    case Method::kHmcl:
      return {255, 127, 14};  // orange
    case Method::kSmcl:
      return {44, 160, 44};  // green
    case Method::kHsmcl:
      return {214, 39, 40};  // red
    case Method::kTmcl:
      return {148, 103, 189};  // purple
    case Method::kAmcl:
      return {140, 86, 75};  // brown
  }
  return {127, 127, 127};
}

cv::Mat plot_trajectories(const SemanticMap& map, const EvaluationResult& result, size_t log) {
  const Level& level = map.levels.at(result.level);
  RenderOptions o;
  const std::string title = result.logs[log].name + ": ground truth and the first run of each method";
  Legend legend = map_legend(map, level, o);
  LegendSection lines{"Trajectories", {line_entry("ground truth", kTruthColor)}};
  for (const Method m : result.methods) lines.entries.push_back(line_entry(to_string(m), method_color(m)));
  legend.sections.insert(legend.sections.begin(), lines);
  Canvas canvas = make_map_canvas(level, o, legend, title);
  draw_map_content(canvas, map, level, o);
  for (const Method m : result.methods) {
    const EvaluatedRun* run = first_run(result, m, log);
    if (run == nullptr || run->estimate.empty()) continue;
    std::vector<Point2> pts;
    for (const StampedPose& p : run->estimate) pts.emplace_back(p.pose.x_m, p.pose.y_m);
    canvas.polyline(pts, with_alpha(method_color(m), 220), 2);
  }
  // The truth last and thin, so that estimates along it do not hide it.
  std::vector<Point2> truth;
  for (const GroundTruthRecord& g : result.logs[log].truth.ground_truth) {
    truth.emplace_back(g.pose.x_m, g.pose.y_m);
  }
  canvas.polyline(truth, with_alpha(kTruthColor), 1);
  draw_map_annotations(canvas, title, legend, o);
  return canvas.image().clone();
}

cv::Mat plot_errors(const EvaluationResult& result, size_t log) {
  const EvaluatedLog& l = result.logs[log];
  std::vector<std::pair<Method, std::vector<PoseError>>> series;
  double max_error_m = 0.0;
  for (const Method m : result.methods) {
    const EvaluatedRun* run = first_run(result, m, log);
    if (run == nullptr) continue;
    series.emplace_back(m, pose_errors(run->estimate, l.truth.ground_truth, result.metrics));
    for (const PoseError& e : series.back().second) max_error_m = std::max(max_error_m, e.translation_m);
  }
  // Global localization starts metres off; the interesting part is near the radius.
  const double top_m = std::clamp(max_error_m, 4 * result.metrics.max_translation_error_m, 10.0);
  const double t0 = l.truth.span.start_s;
  const double t1 = std::max(l.truth.span.end_s, t0 + 1e-3);
  const Chart c{t0, t1, 0.0, top_m, 720, 300};
  Legend legend{{LegendSection{"", {}}}};
  for (const auto& [m, errors] : series) {
    legend.sections[0].entries.push_back(line_entry(to_string(m), method_color(m)));
  }
  char radius[64];
  std::snprintf(radius, sizeof radius, "%.2f m radius", result.metrics.max_translation_error_m);
  legend.sections[0].entries.push_back(line_entry(radius, kThresholdColor));
  const cv::Size ls = legend_size(legend);
  Canvas canvas = chart_canvas(c, {64, 48, ls.width + 32, 48});
  draw_axes(canvas, c, "log time (s)", "translation error (m)", true);
  // The convergence radius, dashed.
  const double dash = (t1 - t0) / 90;
  for (double t = t0; t < t1; t += 2 * dash) {
    canvas.line(c.at(t, result.metrics.max_translation_error_m),
                c.at(std::min(t + dash, t1), result.metrics.max_translation_error_m),
                with_alpha(kThresholdColor));
  }
  for (const auto& [m, errors] : series) {
    std::vector<Point2> pts;
    for (const PoseError& e : errors) pts.push_back(c.at(e.t_s, e.translation_m));
    if (pts.size() == 1) pts.push_back(pts[0] + Point2(1, 0));
    if (!pts.empty()) canvas.polyline(pts, with_alpha(method_color(m)), 1);
  }
  const cv::Rect area = canvas.map_area_px();
  draw_legend(canvas, {area.x + area.width + 16, area.y}, legend);
  draw_title(canvas, l.name + ": translation error of the first run of each method");
  return canvas.image().clone();
}

cv::Mat plot_success(const EvaluationResult& result) {
  const std::string title = "Success rate per method (all logs and runs)";
  const Margins margins{56, 48, 24, 40};
  const int bar_px = 60;
  const int n = std::max(1, static_cast<int>(result.methods.size()));
  // Wide enough for the title (it starts 8 px from the image's left edge), bars spread evenly.
  const int width = std::max(n * (bar_px + 30) + 30,
                             8 + Canvas::text_size(title, kTitleStyle).width + 8 - margins.left_px - margins.right_px);
  const double gap_px = static_cast<double>(width - n * bar_px) / (n + 1);
  const Chart c{0.0, static_cast<double>(width), 0.0, 100.0, width, 240};
  Canvas canvas = chart_canvas(c, margins);
  draw_axes(canvas, c, "", "success rate (%)", false);
  const TextStyle value{.font_scale = 0.45, .h_align = HAlign::kCenter, .v_align = VAlign::kBaseline};
  const TextStyle name{.font_scale = 0.45, .h_align = HAlign::kCenter, .v_align = VAlign::kTop};
  for (int i = 0; i < n; ++i) {
    const Method m = result.methods[static_cast<size_t>(i)];
    const RunSummary s = summarize(select_runs(result, m));
    const double x = gap_px + i * (bar_px + gap_px);
    const double pct = 100.0 * s.success_rate();
    if (pct > 0) canvas.fill_rect({x, 0.0, x + bar_px, c.at(0, pct).y()}, with_alpha(method_color(m)));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f%%", pct);
    canvas.text(c.at(x + bar_px / 2.0, pct) + Point2(0, 6), buf, value);
    canvas.text(c.at(x + bar_px / 2.0, 0) - Point2(0, 8), to_string(m), name);
  }
  draw_title(canvas, title);
  return canvas.image().clone();
}

}  // namespace floorcue
