#include "core/eval/compare.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/eval/report.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kNeverConverged = "(never converged)";
constexpr const char* kNoRoom = "no room";

std::optional<double> difference(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b) return std::nullopt;
  return *b - *a;
}

std::string signed_number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", decimals, v);
  return buf;
}

// The room of `map` (level `level`) holding the ground-truth pose at convergence.
std::string room_label(const SemanticMap& map, size_t level, const RunMetrics& m) {
  if (!m.truth_at_convergence) return kNeverConverged;
  const Level& l = map.levels.at(level);
  const std::vector<int> ids = l.rooms_at({m.truth_at_convergence->x_m, m.truth_at_convergence->y_m});
  if (ids.empty()) return kNoRoom;
  const Room* room = l.find_room(ids.front());
  const std::string name = room->name.empty() ? room->category : room->name;
  return (name.empty() ? "room" : name) + " (#" + std::to_string(room->id) + ")";
}

ComparisonRow row(const std::string& label, const std::vector<const EvaluatedRun*>& a,
                  const std::vector<const EvaluatedRun*>& b) {
  return {label, summarize(a), summarize(b)};
}

std::vector<ComparisonRow> room_rows(const Comparison& c, const SemanticMap& map_b) {
  std::map<std::string, std::pair<std::vector<const EvaluatedRun*>, std::vector<const EvaluatedRun*>>> groups;
  for (const EvaluatedRun& r : c.a.results) {
    groups[room_label(map_b, c.b.level, r.metrics)].first.push_back(&r);
  }
  for (const EvaluatedRun& r : c.b.results) {
    groups[room_label(map_b, c.b.level, r.metrics)].second.push_back(&r);
  }
  std::vector<ComparisonRow> out;
  for (const auto& [label, runs] : groups) {
    if (label != kNoRoom && label != kNeverConverged) out.push_back(row(label, runs.first, runs.second));
  }
  for (const char* last : {kNoRoom, kNeverConverged}) {
    if (const auto it = groups.find(last); it != groups.end()) {
      out.push_back(row(last, it->second.first, it->second.second));
    }
  }
  return out;
}

Json row_json(const ComparisonRow& r) {
  return {{"label", r.label},
          {"a", run_summary_json(r.a)},
          {"b", run_summary_json(r.b)},
          {"change",
           {{"success_pp", round_to(r.success_change_pp(), 6)},
            {"ate_m", optional_number(r.ate_change_m())},
            {"convergence_s", optional_number(r.convergence_change_s())}}}};
}

std::string change_cell(const std::optional<double>& v, int decimals, const char* unit) {
  return v ? signed_number(*v, decimals) + unit : "-";
}

void table(std::ostringstream& out, const std::string& first, const std::vector<ComparisonRow>& rows) {
  out << "| " << first
      << " | runs | success A | success B | change | ATE A (m) | ATE B (m) | change | convergence A (s) | "
         "convergence B (s) | change |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ComparisonRow& r : rows) {
    out << "| " << r.label << " | " << r.a.runs << " / " << r.b.runs << " | "
        << format_number(100 * r.a.success_rate(), 0) << "% | " << format_number(100 * r.b.success_rate(), 0)
        << "% | " << signed_number(r.success_change_pp(), 0) << " pp | " << format_number(r.a.mean_ate_m, 3)
        << " | " << format_number(r.b.mean_ate_m, 3) << " | " << change_cell(r.ate_change_m(), 3, " m")
        << " | " << format_number(r.a.mean_convergence_s, 1) << " | "
        << format_number(r.b.mean_convergence_s, 1) << " | " << change_cell(r.convergence_change_s(), 1, " s")
        << " |\n";
  }
}

}  // namespace

std::optional<double> ComparisonRow::ate_change_m() const { return difference(a.mean_ate_m, b.mean_ate_m); }
std::optional<double> ComparisonRow::convergence_change_s() const {
  return difference(a.mean_convergence_s, b.mean_convergence_s);
}

std::string comparison_verdict(const ComparisonRow& overall, const CompareOptions& options) {
  const double ds = overall.success_change_pp();
  const std::optional<double> da = overall.ate_change_m();
  // "At least the threshold", with room for the rounding of differences of rates.
  constexpr double kSlack = 1e-9;
  const bool success_moved = std::abs(ds) >= options.min_success_change_pp - kSlack;
  const bool ate_moved = da && std::abs(*da) >= options.min_ate_change_m - kSlack;
  std::string head = "no significant change";
  if (success_moved) {
    head = ds > 0 ? "MAP_B localizes better" : "MAP_B localizes worse";
  } else if (ate_moved) {
    head = *da < 0 ? "MAP_B localizes better" : "MAP_B localizes worse";
  }
  return head + ": success " + signed_number(ds, 0) + " pp, ATE " + change_cell(da, 3, " m") +
         ", convergence " + change_cell(overall.convergence_change_s(), 1, " s");
}

Comparison compare_maps(const MapUnderTest& map_a, const MapUnderTest& map_b,
                        const std::vector<std::filesystem::path>& logs, const CompareOptions& options) {
  if (map_a.map == nullptr || map_b.map == nullptr) throw Error("compare needs two maps");
  EvaluationOptions o = options.evaluation;
  o.runs_dir = options.output_dir / "a" / "runs";
  EvaluationResult a = run_evaluation(*map_a.map, map_a.path, logs, o);
  write_evaluation_report(a, *map_a.map, options.output_dir / "a");
  o.runs_dir = options.output_dir / "b" / "runs";
  EvaluationResult b = run_evaluation(*map_b.map, map_b.path, logs, o);
  write_evaluation_report(b, *map_b.map, options.output_dir / "b");
  return compare_results(std::move(a), std::move(b), *map_b.map, options);
}

Comparison compare_results(EvaluationResult a, EvaluationResult b, const SemanticMap& map_b,
                           const CompareOptions& options) {
  Comparison c;
  c.a = std::move(a);
  c.b = std::move(b);
  c.overall = row("all runs", select_runs(c.a), select_runs(c.b));
  for (const Method m : c.a.methods) {
    c.methods.push_back(row(to_string(m), select_runs(c.a, m), select_runs(c.b, m)));
  }
  c.rooms = room_rows(c, map_b);
  c.verdict = comparison_verdict(c.overall, options);
  return c;
}

Json comparison_json(const Comparison& c, const CompareOptions& options) {
  Json j;
  j["format"] = "floorcue-compare-report";
  j["version"] = 1;
  j["map_a"] = c.a.map;
  j["map_b"] = c.b.map;
  j["logs"] = Json::array();
  for (const EvaluatedLog& l : c.a.logs) j["logs"].push_back(l.path.generic_string());
  j["parameters"] = parameters_json(c.a);
  j["rule"] = {{"min_success_change_pp", options.min_success_change_pp},
               {"min_ate_change_m", options.min_ate_change_m}};
  j["overall"] = row_json(c.overall);
  j["methods"] = Json::array();
  for (const ComparisonRow& r : c.methods) j["methods"].push_back(row_json(r));
  j["rooms"] = Json::array();
  for (const ComparisonRow& r : c.rooms) j["rooms"].push_back(row_json(r));
  j["verdict"] = c.verdict;
  j["reports"] = {{"a", "a/report.json"}, {"b", "b/report.json"}};
  return j;
}

std::string comparison_markdown(const Comparison& c) {
  std::ostringstream out;
  out << "# Map comparison\n\nMAP_A `" << c.a.map << "`, MAP_B `" << c.b.map << "`: " << c.a.logs.size()
      << " log(s), " << c.a.runs << " run(s) per log and method with the same seeds (" << c.a.localizer.seed
      << ".." << c.a.localizer.seed + c.a.runs - 1 << "), " << c.a.localizer.particles
      << " particles. Means over successful runs; change = B - A.\n\n**" << c.verdict
      << "**\n\n## Overall and per method\n\n";
  std::vector<ComparisonRow> rows{c.overall};
  rows.insert(rows.end(), c.methods.begin(), c.methods.end());
  table(out, "Runs", rows);
  out << "\n## Per room of MAP_B where convergence happened\n\n"
         "Each run is counted in the room of MAP_B that holds the ground-truth pose at its convergence "
         "moment.\n\n";
  table(out, "Room", c.rooms);
  out << "\nFull reports: [MAP_A](a/report.md), [MAP_B](b/report.md).\n";
  return out.str();
}

void write_comparison_report(const Comparison& c, const CompareOptions& options) {
  std::filesystem::create_directories(options.output_dir);
  const Json doc = comparison_json(c, options);
  const std::string text = dump_canonical(doc);
  require_schema(doc, "compare-report.schema.json", (options.output_dir / "compare.json").string(), text);
  write_file_atomic(options.output_dir / "compare.json", text);
  write_file_atomic(options.output_dir / "compare.md", comparison_markdown(c));
}

}  // namespace floorcue
