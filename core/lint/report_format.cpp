#include "core/lint/report_format.hpp"

#include <cstdio>
#include <map>

#include "core/common/text.hpp"
#include "core/lint/lint_rule.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

std::string_view rule_name(const std::string& id) {
  const LintRule* r = find_lint_rule(id);
  return r == nullptr ? std::string_view() : r->name;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// "level 0, room 3, object 7, at (1.20, 3.40)": the model-side location of a finding.
std::string place_text(const Diagnostic& d) {
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (d.level) add("level " + std::to_string(*d.level));
  if (d.room_id) add("room " + std::to_string(*d.room_id));
  if (d.object_id) add("object " + std::to_string(*d.object_id));
  if (d.x_m && d.y_m) add("at (" + number(*d.x_m) + ", " + number(*d.y_m) + ")");
  if (!d.where.pointer.empty()) add(d.where.pointer);
  return out;
}

const char* color_of(Severity s) {
  switch (s) {
    case Severity::kError:
      return "\033[1;31m";
    case Severity::kWarning:
      return "\033[1;33m";
    case Severity::kInfo:
      return "\033[1;36m";
  }
  return "";
}

std::string escape_github(std::string_view s, bool property) {
  std::string out;
  for (char c : s) {
    if (c == '%') {
      out += "%25";
    } else if (c == '\r') {
      out += "%0D";
    } else if (c == '\n') {
      out += "%0A";
    } else if (property && c == ':') {
      out += "%3A";
    } else if (property && c == ',') {
      out += "%2C";
    } else {
      out += c;
    }
  }
  return out;
}

std::string escape_xml(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

Json finding_json(const Diagnostic& d) {
  Json j = Json::object();
  j["rule"] = d.rule;
  j["name"] = std::string(rule_name(d.rule));
  j["severity"] = to_string(d.severity);
  j["message"] = d.message;
  if (!d.where.file.empty()) j["file"] = d.where.file;
  if (d.where.line > 0) j["line"] = d.where.line;
  if (d.where.column > 0) j["column"] = d.where.column;
  if (!d.where.pointer.empty()) j["pointer"] = d.where.pointer;
  if (d.level) j["level"] = *d.level;
  if (d.room_id) j["room_id"] = *d.room_id;
  if (d.object_id) j["object_id"] = *d.object_id;
  if (d.x_m) j["x_m"] = *d.x_m;
  if (d.y_m) j["y_m"] = *d.y_m;
  return j;
}

Json counts_json(int errors, int warnings, int infos) {
  Json j = Json::object();
  j["error"] = errors;
  j["warning"] = warnings;
  j["info"] = infos;
  return j;
}

}  // namespace

std::optional<LintFormat> lint_format_from_string(std::string_view text) {
  if (text == "text") return LintFormat::kText;
  if (text == "json") return LintFormat::kJson;
  if (text == "github") return LintFormat::kGithub;
  if (text == "junit") return LintFormat::kJunit;
  return std::nullopt;
}

std::string format_text(const std::vector<LintReport>& reports, const FormatOptions& options) {
  std::string out;
  int errors = 0;
  int warnings = 0;
  int infos = 0;
  int files_with_findings = 0;
  const std::string reset = options.color ? "\033[0m" : "";
  const std::string bold = options.color ? "\033[1m" : "";
  for (const LintReport& r : reports) {
    errors += r.count(Severity::kError);
    warnings += r.count(Severity::kWarning);
    infos += r.count(Severity::kInfo);
    if (r.findings.empty()) continue;
    ++files_with_findings;
    out += bold + r.file + reset + "\n";
    for (const Diagnostic& d : r.findings) {
      char line[16] = "";
      if (d.where.line > 0) std::snprintf(line, sizeof line, "%d", d.where.line);
      char sev[16];
      std::snprintf(sev, sizeof sev, "%-7s", to_string(d.severity));
      out += "  " + std::string(line) + std::string(line[0] != '\0' ? ": " : "") +
             (options.color ? color_of(d.severity) : "") + sev + reset + " " + d.rule + " " +
             std::string(rule_name(d.rule)) + ": " + d.message;
      const std::string place = place_text(d);
      if (!place.empty()) out += " [" + place + "]";
      out += "\n";
    }
  }
  if (files_with_findings > 0) out += "\n";
  out += plural(errors, "error") + ", " + plural(warnings, "warning") + ", " + std::to_string(infos) +
         " info" + " in " + std::to_string(files_with_findings) + " of " +
         plural(static_cast<int>(reports.size()), "file") + "\n";
  return out;
}

Json report_json(const std::vector<LintReport>& reports, const FormatOptions& options) {
  Json doc = Json::object();
  doc["format"] = "floorcue-lint-report";
  doc["version"] = 1;
  doc["fail_on"] = to_string(options.fail_on);
  Json files = Json::array();
  int e = 0;
  int w = 0;
  int i = 0;
  for (const LintReport& r : reports) {
    Json f = Json::object();
    f["file"] = r.file;
    f["complete"] = r.complete;
    f["counts"] =
        counts_json(r.count(Severity::kError), r.count(Severity::kWarning), r.count(Severity::kInfo));
    Json findings = Json::array();
    for (const Diagnostic& d : r.findings) findings.push_back(finding_json(d));
    f["findings"] = findings;
    files.push_back(f);
    e += r.count(Severity::kError);
    w += r.count(Severity::kWarning);
    i += r.count(Severity::kInfo);
  }
  doc["files"] = files;
  doc["counts"] = counts_json(e, w, i);
  bool failed = false;
  for (const LintReport& r : reports) failed = failed || r.fails(options.fail_on);
  doc["passed"] = !failed;
  return doc;
}

std::string format_github(const std::vector<LintReport>& reports) {
  std::string out;
  for (const LintReport& r : reports) {
    for (const Diagnostic& d : r.findings) {
      const char* command = d.severity == Severity::kError     ? "error"
                            : d.severity == Severity::kWarning ? "warning"
                                                               : "notice";
      const std::string file = d.where.file.empty() ? r.file : d.where.file;
      out += std::string("::") + command + " file=" + escape_github(file, true);
      if (d.where.line > 0) out += ",line=" + std::to_string(d.where.line);
      if (d.where.column > 0) out += ",col=" + std::to_string(d.where.column);
      out += ",title=" + escape_github(d.rule + " " + std::string(rule_name(d.rule)), true) + "::";
      const std::string place = place_text(d);
      out += escape_github(d.message + (place.empty() ? "" : " [" + place + "]"), false) + "\n";
    }
  }
  return out;
}

std::string format_junit(const std::vector<LintReport>& reports, const FormatOptions& options) {
  int tests = 0;
  int failures = 0;
  std::string suites;
  for (const LintReport& r : reports) {
    int suite_failures = 0;
    std::string cases;
    for (const Diagnostic& d : r.findings) {
      const std::string name = d.rule + " " + std::string(rule_name(d.rule)) +
                               (d.where.line > 0 ? " (line " + std::to_string(d.where.line) + ")" : "");
      const std::string place = place_text(d);
      const std::string text = d.message + (place.empty() ? "" : " [" + place + "]");
      cases += "    <testcase classname=\"" + escape_xml(r.file) + "\" name=\"" + escape_xml(name) + "\">\n";
      if (d.severity >= options.fail_on) {
        ++suite_failures;
        cases += "      <failure type=\"" + std::string(to_string(d.severity)) + "\" message=\"" +
                 escape_xml(d.message) + "\">" + escape_xml(text) + "</failure>\n";
      } else {
        cases += "      <system-out>" + std::string(to_string(d.severity)) + ": " + escape_xml(text) +
                 "</system-out>\n";
      }
      cases += "    </testcase>\n";
    }
    const int suite_tests = r.findings.empty() ? 1 : static_cast<int>(r.findings.size());
    if (r.findings.empty())
      cases = "    <testcase classname=\"" + escape_xml(r.file) + "\" name=\"lint\"/>\n";
    suites += "  <testsuite name=\"" + escape_xml(r.file) + "\" tests=\"" + std::to_string(suite_tests) +
              "\" failures=\"" + std::to_string(suite_failures) + "\" errors=\"0\" skipped=\"0\">\n" + cases +
              "  </testsuite>\n";
    tests += suite_tests;
    failures += suite_failures;
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"floorcue lint\" tests=\"" +
         std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\">\n" + suites +
         "</testsuites>\n";
}

std::string format_reports(const std::vector<LintReport>& reports, LintFormat format,
                           const FormatOptions& options) {
  switch (format) {
    case LintFormat::kText:
      return format_text(reports, options);
    case LintFormat::kJson:
      return report_json(reports, options).dump(2) + "\n";
    case LintFormat::kGithub:
      return format_github(reports);
    case LintFormat::kJunit:
      return format_junit(reports, options);
  }
  return {};
}

std::string rules_markdown_table() {
  std::string out = "| id | name | default | what it finds |\n| --- | --- | --- | --- |\n";
  for (const LintRule& r : lint_rules()) {
    out += "| " + std::string(r.id) + " | `" + std::string(r.name) + "` | " + to_string(r.severity) + " | " +
           std::string(r.summary) + " |\n";
  }
  return out;
}

std::string explain_rule(const LintRule& rule) {
  return std::string(rule.id) + " " + std::string(rule.name) + " (default: " + to_string(rule.severity) +
         ")\n" + std::string(rule.summary) + "\n\n" + std::string(rule.explanation) + "\n";
}

}  // namespace floorcue
