#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/lint/lint.hpp"

namespace floorcue {

enum class LintFormat { kText, kJson, kGithub, kJunit };

// "text", "json", "github", "junit"; nullopt otherwise.
[[nodiscard]] std::optional<LintFormat> lint_format_from_string(std::string_view text);

struct FormatOptions {
  Severity fail_on = Severity::kError;  // JUnit: findings at or above it are failures
  bool color = false;                   // text: ANSI colours (only when printing to a TTY)
};

// Human text, grouped by file, with a summary line.
[[nodiscard]] std::string format_text(const std::vector<LintReport>& reports, const FormatOptions& options);
// The report as JSON (schemas/lint-report.schema.json).
[[nodiscard]] nlohmann::ordered_json report_json(const std::vector<LintReport>& reports,
                                                 const FormatOptions& options);
// GitHub Actions workflow commands: "::error file=F,line=L,title=ID name::message".
[[nodiscard]] std::string format_github(const std::vector<LintReport>& reports);
// JUnit XML: a testsuite per file, a testcase per finding (failures: findings at or above
// fail_on), one passing testcase for a file without findings.
[[nodiscard]] std::string format_junit(const std::vector<LintReport>& reports, const FormatOptions& options);

[[nodiscard]] std::string format_reports(const std::vector<LintReport>& reports, LintFormat format,
                                         const FormatOptions& options);

// The rule table of docs/lint-rules.md and the text of `floorcue lint --explain ID`.
[[nodiscard]] std::string rules_markdown_table();
[[nodiscard]] std::string explain_rule(const LintRule& rule);

}  // namespace floorcue
