#include <map>
#include <system_error>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/lint/lint.hpp"
#include "core/lint/lint_context.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/map/maphisto.hpp"

namespace floorcue {

namespace {

// A finding about a room (and no object) points at the room's entry in floor.config and
// names its line.
void point_rooms_into_config(LintReport& report, const std::map<int, std::string>& room_pointers,
                             const std::string& config_file) {
  std::string text;
  try {
    text = read_file(config_file);
  } catch (const Error&) {
    return;  // the import read it a moment ago; without it findings keep their ids only
  }
  const JsonLineIndex lines(text);
  for (Diagnostic& d : report.findings) {
    if (!d.room_id || d.object_id || !d.where.pointer.empty() || d.where.line != 0) continue;
    const auto it = room_pointers.find(*d.room_id);
    if (it == room_pointers.end()) continue;
    d.where.pointer = it->second;
    d.where.line = lines.line_of(d.where.pointer);
  }
}

}  // namespace

LintReport lint_path(const std::filesystem::path& path, const LintConfig& config) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error("no such file or folder", {path.string()});
  if (!is_maphisto_path(path)) {
    if (std::filesystem::is_directory(path, ec)) {
      throw Error(std::string("a folder without ") + kMaphistoConfigName +
                      ": expected a map (NAME.floorcue.json) or a MAPhisto folder",
                  {path.string()});
    }
    return lint_native_file(path, config);
  }
  const bool folder = std::filesystem::is_directory(path, ec);
  LintInputs inputs;
  inputs.file = (folder ? path / kMaphistoConfigName : path).string();
  inputs.native = false;
  MaphistoImport imported;
  try {
    imported = import_maphisto(path);
  } catch (const Error& e) {
    FindingSink sink(config, inputs);
    Diagnostic d;
    d.message = "import: " + e.message();
    d.where = e.where();
    sink.add_diagnostic(rule::kImportFailed, std::move(d));
    return {path.string(), sink.take(), false};
  }
  imported.map.path = inputs.file;
  inputs.import_warnings = std::move(imported.warnings);
  LintReport report = lint_map(imported.map, config, inputs);
  report.file = path.string();
  point_rooms_into_config(report, imported.room_pointers, inputs.file);
  return report;
}

}  // namespace floorcue
