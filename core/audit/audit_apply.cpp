#include "core/audit/audit_apply.hpp"

#include "core/lint/lint.hpp"

namespace floorcue {

namespace {

// (errors, warnings): a map lints no worse when neither grows.
struct LintCounts {
  int errors = 0;
  int warnings = 0;
  [[nodiscard]] bool no_worse_than(const LintCounts& o) const {
    return errors <= o.errors && warnings <= o.warnings;
  }
};

LintCounts audit_lint_counts(const SemanticMap& map, const LintConfig& config) {
  const LintReport r = lint_map(map, config);
  return {r.count(Severity::kError), r.count(Severity::kWarning)};
}

AuditResult with_findings(const AuditResult& result, const std::vector<size_t>& which) {
  AuditResult r = result;
  r.findings.clear();
  for (size_t i : which) r.findings.push_back(result.findings[i]);
  return r;
}

}  // namespace

AppliedFindings apply_findings_lint_safe(const SemanticMap& map, const AuditResult& result,
                                         double min_confidence, const LintConfig& lint) {
  const LintCounts before = audit_lint_counts(map, lint);
  std::vector<size_t> confident;
  for (size_t i = 0; i < result.findings.size(); ++i) {
    if (result.findings[i].confidence >= min_confidence) confident.push_back(i);
  }
  AppliedFindings out{apply_findings(map, with_findings(result, confident), 0.0), confident, {}};
  if (audit_lint_counts(out.map, lint).no_worse_than(before)) return out;
  out.applied.clear();
  out.map = map;
  for (size_t i : confident) {
    std::vector<size_t> trial = out.applied;
    trial.push_back(i);
    SemanticMap candidate = apply_findings(map, with_findings(result, trial), 0.0);
    if (audit_lint_counts(candidate, lint).no_worse_than(before)) {
      out.applied = std::move(trial);
      out.map = std::move(candidate);
    } else {
      out.skipped.push_back(i);
    }
  }
  return out;
}

}  // namespace floorcue
