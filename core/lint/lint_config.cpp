#include "core/lint/lint_config.hpp"

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

template <typename T>
void read_if(const Json& j, const char* key, T& out) {
  if (j.contains(key)) out = j.at(key).get<T>();
}

}  // namespace

const char* to_string(RuleLevel level) {
  switch (level) {
    case RuleLevel::kOff:
      return "off";
    case RuleLevel::kInfo:
      return "info";
    case RuleLevel::kWarning:
      return "warning";
    case RuleLevel::kError:
      return "error";
  }
  return "off";
}

std::optional<RuleLevel> rule_level_from_string(std::string_view text) {
  if (text == "off") return RuleLevel::kOff;
  if (text == "info") return RuleLevel::kInfo;
  if (text == "warning") return RuleLevel::kWarning;
  if (text == "error") return RuleLevel::kError;
  return std::nullopt;
}

std::optional<Severity> LintConfig::severity_of(const LintRule& rule) const {
  const auto it = rule_levels.find(rule.id);
  if (it == rule_levels.end()) return rule.severity;
  switch (it->second) {
    case RuleLevel::kOff:
      return std::nullopt;
    case RuleLevel::kInfo:
      return Severity::kInfo;
    case RuleLevel::kWarning:
      return Severity::kWarning;
    case RuleLevel::kError:
      return Severity::kError;
  }
  return rule.severity;
}

std::optional<Severity> LintConfig::severity_of(std::string_view rule_id) const {
  const LintRule* rule = find_lint_rule(rule_id);
  if (rule == nullptr) throw Error("internal: unknown lint rule " + std::string(rule_id));
  return severity_of(*rule);
}

LintConfig parse_lint_config(std::string_view text, const std::string& file) {
  const Json doc = parse_json(text, file);
  require_schema(doc, "lint-config.schema.json", file, text);
  const JsonLineIndex lines(text);
  LintConfig config;
  if (doc.contains("rules")) {
    for (const auto& [key, value] : doc.at("rules").items()) {
      const LintRule* rule = find_lint_rule(key);
      if (rule == nullptr) {
        const std::string pointer = json_pointer_append("/rules", key);
        throw Error("unknown lint rule \"" + key + "\" (floorcue lint --list-rules shows them)",
                    {file, lines.line_of(pointer), 0, pointer});
      }
      config.rule_levels[std::string(rule->id)] = *rule_level_from_string(value.get<std::string>());
    }
  }
  read_if(doc, "robot_width_m", config.robot_width_m);
  read_if(doc, "room_margin_m", config.room_margin_m);
  read_if(doc, "multi_room_min_share", config.multi_room_min_share);
  read_if(doc, "straddling_classes", config.straddling_classes);
  read_if(doc, "dynamic_classes", config.dynamic_classes);
  read_if(doc, "lidar_obstacle_margin_m", config.lidar_obstacle_margin_m);
  read_if(doc, "door_classes", config.door_classes);
  read_if(doc, "room_overlap_tolerance_m2", config.room_overlap_tolerance_m2);
  read_if(doc, "uncovered_free_min_area_m2", config.uncovered_free_min_area_m2);
  read_if(doc, "visibility_max_range_m", config.visibility_max_range_m);
  if (doc.contains("ambiguity")) {
    const Json& a = doc.at("ambiguity");
    read_if(a, "geometry_tolerance_m", config.ambiguity.geometry_tolerance_m);
    read_if(a, "semantic_tolerance_m", config.ambiguity.semantic_tolerance_m);
    read_if(a, "allow_mirror", config.ambiguity.allow_mirror);
    read_if(a, "min_room_area_m2", config.ambiguity.min_room_area_m2);
  }
  return config;
}

LintConfig load_lint_config(const std::string& path) { return parse_lint_config(read_file(path), path); }

void set_rule_level(LintConfig& config, std::string_view assignment) {
  const size_t eq = assignment.find('=');
  const std::string text(assignment);
  if (eq == std::string_view::npos) {
    throw Error("--rule expects ID=off|info|warning|error, got \"" + text + "\"");
  }
  const LintRule* rule = find_lint_rule(assignment.substr(0, eq));
  if (rule == nullptr) {
    throw Error("unknown lint rule \"" + std::string(assignment.substr(0, eq)) +
                "\" (floorcue lint --list-rules shows them)");
  }
  const auto level = rule_level_from_string(assignment.substr(eq + 1));
  if (!level) throw Error("--rule " + text + ": the level must be off, info, warning or error");
  config.rule_levels[std::string(rule->id)] = *level;
}

}  // namespace floorcue
