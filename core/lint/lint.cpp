#include "core/lint/lint.hpp"

#include <algorithm>
#include <tuple>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/lint/rules.hpp"
#include "core/map/native_format.hpp"

namespace floorcue {

namespace {

using namespace lint_rules_detail;  // NOLINT(google-build-using-namespace)

void sort_findings(Diagnostics& findings) {
  std::stable_sort(findings.begin(), findings.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tuple(a.level.value_or(-1), a.where.line, a.rule, a.message) <
           std::tuple(b.level.value_or(-1), b.where.line, b.rule, b.message);
  });
}

// valijson also reports each enclosing value that failed because of a deeper violation
// ("Failed to validate item #0 in array"); those repeat the deeper finding, so they are
// dropped when a violation below them exists.
std::vector<SchemaViolation> useful_violations(std::vector<SchemaViolation> all) {
  std::vector<SchemaViolation> out;
  for (const SchemaViolation& v : all) {
    const bool enclosing = v.message.rfind("Failed to validate", 0) == 0 &&
                           std::any_of(all.begin(), all.end(), [&](const SchemaViolation& w) {
                             return w.pointer.size() > v.pointer.size() && w.pointer.rfind(v.pointer, 0) == 0;
                           });
    if (!enclosing) out.push_back(v);
  }
  return out.empty() ? all : out;
}

LintReport failed_report(const LintInputs& inputs, const LintConfig& config, std::string_view rule_id,
                         std::vector<Diagnostic> found) {
  FindingSink sink(config, inputs);
  for (Diagnostic& d : found) sink.add_diagnostic(rule_id, std::move(d));
  LintReport report{inputs.file, sink.take(), false};
  sort_findings(report.findings);
  return report;
}

Diagnostic from_error(const Error& e) {
  Diagnostic d;
  d.message = e.message();
  d.where = e.where();
  return d;
}

}  // namespace

int LintReport::count(Severity severity) const {
  return static_cast<int>(std::count_if(findings.begin(), findings.end(),
                                        [&](const Diagnostic& d) { return d.severity == severity; }));
}

bool LintReport::fails(Severity fail_on) const {
  return std::any_of(findings.begin(), findings.end(),
                     [&](const Diagnostic& d) { return d.severity >= fail_on; });
}

LintReport lint_map(const SemanticMap& map, const LintConfig& config, const LintInputs& inputs) {
  FindingSink sink(config, inputs);
  report_import_warnings(inputs, sink);
  check_model(map, config, sink);
  for (size_t l = 0; l < map.levels.size(); ++l) {
    LevelContext level(map.levels[l], static_cast<int>(l), config);
    check_room_fields(map, level, sink);
    check_objects(map, level, config, sink);
    check_room_space(level, config, sink);
    check_object_rooms(map, level, config, sink);
    check_obstacles(map, level, config, sink);
    check_signs(level, sink);
    check_ambiguity(map, level, config, sink);
  }
  LintReport report{inputs.file.empty() ? map.path.string() : inputs.file, sink.take(), true};
  sort_findings(report.findings);
  return report;
}

LintReport lint_native_text(std::string_view text, const std::filesystem::path& file,
                            const LintConfig& config) {
  LintInputs inputs;
  inputs.file = file.string();
  inputs.text = text;
  nlohmann::ordered_json doc;
  try {
    doc = parse_json(text, inputs.file);
    migrate_semantic_map_json(doc, inputs.file);
  } catch (const Error& e) {
    return failed_report(inputs, config, e.where().pointer.empty() ? rule::kJsonSyntax : rule::kSchema,
                         {from_error(e)});
  }
  const auto violations = useful_violations(schema_violations(doc, "semantic-map.schema.json"));
  if (!violations.empty()) {
    std::vector<Diagnostic> found;
    for (const SchemaViolation& v : violations) {
      Diagnostic d;
      d.message = v.message;
      d.where = {inputs.file, 0, 0, v.pointer.empty() ? "/" : v.pointer};
      found.push_back(std::move(d));
    }
    return failed_report(inputs, config, rule::kSchema, std::move(found));
  }
  SemanticMap map;
  try {
    map = parse_semantic_map(text, file, {.load_images = false});
  } catch (const Error& e) {
    return failed_report(inputs, config, rule::kSchema, {from_error(e)});
  }
  FindingSink sink(config, inputs);
  for (size_t l = 0; l < map.levels.size(); ++l) {
    FloorPlan& fp = map.levels[l].floor_plan;
    try {
      fp.grid = load_occupancy_grid(map.base_dir() / fp.image, fp.params);
    } catch (const Error& e) {
      const std::string pointer = level_pointer(l) + "/floor_plan/image";
      sink.add(rule::kFloorPlanUnreadable,
               "floor plan " + (map.base_dir() / fp.image).string() + ": " + e.message(),
               {static_cast<int>(l), std::nullopt, std::nullopt, pointer, std::nullopt});
    }
  }
  LintReport report = lint_map(map, config, inputs);
  for (Diagnostic& d : sink.take()) report.findings.push_back(std::move(d));
  sort_findings(report.findings);
  return report;
}

LintReport lint_native_file(const std::filesystem::path& path, const LintConfig& config) {
  const std::string text = read_file(path);
  return lint_native_text(text, path, config);
}

}  // namespace floorcue
