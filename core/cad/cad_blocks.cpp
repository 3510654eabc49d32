#include "core/cad/cad_blocks.hpp"

#include "core/cad/cad_layers.hpp"
#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"

namespace floorcue {

std::vector<BlockClassRule> parse_block_classes(std::string_view text, const std::string& file) {
  const nlohmann::ordered_json doc = parse_json(text, file);
  const JsonLineIndex lines(text);
  if (!doc.is_object()) {
    throw Error("expected a JSON object of block-name patterns to class names, e.g. {\"SINK*\": \"sink\"}",
                {file, lines.line_of(""), 0, ""});
  }
  std::vector<BlockClassRule> rules;
  for (const auto& [pattern, value] : doc.items()) {
    const std::string pointer = json_pointer_append("", pattern);
    if (pattern.empty()) throw Error("empty block-name pattern", {file, lines.line_of(pointer), 0, pointer});
    if (!value.is_string() || value.get<std::string>().empty()) {
      throw Error("expected a class name (a non-empty string) for block pattern '" + pattern + "', got " +
                      value.dump(),
                  {file, lines.line_of(pointer), 0, pointer});
    }
    rules.push_back({pattern, value.get<std::string>()});
  }
  return rules;
}

std::vector<BlockClassRule> load_block_classes(const std::filesystem::path& path) {
  return parse_block_classes(read_file(path), path.string());
}

std::string class_for_block(const std::vector<BlockClassRule>& rules, const std::string& block) {
  for (const BlockClassRule& r : rules) {
    if (glob_match(r.pattern, block)) return r.class_name;
  }
  return "";
}

}  // namespace floorcue
