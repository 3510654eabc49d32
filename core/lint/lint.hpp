#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/common/diagnostic.hpp"
#include "core/lint/lint_config.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// What the linter knows about where a map came from, besides the map itself.
struct LintInputs {
  std::string file;       // named in every finding ("" = unknown)
  std::string_view text;  // the native file's text: JSON pointer -> line; may be empty
  // Native maps: findings carry JSON pointers into `file`. Imported maps (MAPhisto) have no
  // native file, so findings name the element by level/room/object id instead.
  bool native = true;
  Diagnostics import_warnings;  // reported as FC5xx findings
};

// The findings about one map file. Findings are data (STYLE.md rule 5): the CLI prints
// them and the editor lists them; lint never throws for a defect of the map.
struct LintReport {
  std::string file;
  Diagnostics findings;  // sorted by level, line, rule, message
  // false when the file could not be loaded (JSON syntax, schema): only FC100/FC101 ran.
  bool complete = true;

  [[nodiscard]] int count(Severity severity) const;
  // True when a finding has at least `fail_on` severity.
  [[nodiscard]] bool fails(Severity fail_on) const;
};

// Runs every enabled rule on a loaded map. Pure function of its arguments (no I/O, no
// globals), so the editor can run it on a copy of the map off the GUI thread. Levels whose
// floor plan grid is empty skip the rules that need the floor plan.
[[nodiscard]] LintReport lint_map(const SemanticMap& map, const LintConfig& config,
                                  const LintInputs& inputs = {});

// Lints native map text claiming to come from `file`: JSON syntax and schema violations are
// findings (with lines) and stop there; otherwise the map is loaded (floor plans resolved
// against file's folder; an unreadable image is FC106) and lint_map runs.
[[nodiscard]] LintReport lint_native_text(std::string_view text, const std::filesystem::path& file,
                                          const LintConfig& config);
// Reads `path` (floorcue::Error when it cannot be read) and calls lint_native_text.
[[nodiscard]] LintReport lint_native_file(const std::filesystem::path& path, const LintConfig& config);

// Lints what a command line names: a native map file, or a MAPhisto folder (or its
// floor.config), which is imported first; the import's warnings become FC501-FC503 findings
// and an import that fails is an FC500 finding. floorcue::Error only when `path` does not
// exist or cannot be read.
[[nodiscard]] LintReport lint_path(const std::filesystem::path& path, const LintConfig& config);

}  // namespace floorcue
