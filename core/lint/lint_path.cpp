#include <algorithm>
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

// The importer keeps floor.config's room order, so a finding about a room (and no object)
// can point at /rooms/<index> of floor.config and name its line.
void point_rooms_into_config(LintReport& report, const SemanticMap& map, const std::string& config_file) {
  if (map.levels.size() != 1) return;
  std::string text;
  try {
    text = read_file(config_file);
  } catch (const Error&) {
    return;  // the import read it a moment ago; without it findings keep their ids only
  }
  const JsonLineIndex lines(text);
  const std::vector<Room>& rooms = map.levels[0].rooms;
  for (Diagnostic& d : report.findings) {
    if (!d.room_id || d.object_id || !d.where.pointer.empty() || d.where.line != 0) continue;
    const auto it =
        std::find_if(rooms.begin(), rooms.end(), [&](const Room& r) { return r.id == *d.room_id; });
    if (it == rooms.end()) continue;
    d.where.pointer = "/rooms/" + std::to_string(it - rooms.begin());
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
  point_rooms_into_config(report, imported.map, inputs.file);
  return report;
}

}  // namespace floorcue
