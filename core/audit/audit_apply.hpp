#pragma once

#include <vector>

#include "core/audit/audit.hpp"
#include "core/lint/lint_config.hpp"

namespace floorcue {

// The audited map for --write-map: apply_findings() of the findings of at least
// `min_confidence`, but never a map that lints worse than `map` (more errors, or more
// warnings). When all of them together would, they are tried one at a time in the report's
// order and a finding that would make the map lint worse is left out.
struct AppliedFindings {
  SemanticMap map;
  std::vector<size_t> applied;  // indices into result.findings
  std::vector<size_t> skipped;  // confident, but left out for lint
};
[[nodiscard]] AppliedFindings apply_findings_lint_safe(const SemanticMap& map, const AuditResult& result,
                                                       double min_confidence, const LintConfig& lint = {});

}  // namespace floorcue
