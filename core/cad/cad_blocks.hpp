#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace floorcue {

// Which block references become objects of which class (docs/cad-import.md, "Fixtures"): a JSON
// object of block-name globs to class names, tried in file order, e.g.
//   {"SINK*": "sink", "WB*": "whiteboard", "FE-*": "extinguisher"}
struct BlockClassRule {
  std::string pattern;  // glob over the block name, ignoring case (cad_layers.hpp glob_match)
  std::string class_name;
  friend bool operator==(const BlockClassRule&, const BlockClassRule&) = default;
};

// floorcue::Error naming the file, line and JSON pointer for malformed JSON, a value that is not a
// non-empty string, or an empty pattern.
[[nodiscard]] std::vector<BlockClassRule> parse_block_classes(std::string_view text, const std::string& file);
[[nodiscard]] std::vector<BlockClassRule> load_block_classes(const std::filesystem::path& path);

// The class of the first rule whose pattern matches `block`, or "" when none does.
[[nodiscard]] std::string class_for_block(const std::vector<BlockClassRule>& rules, const std::string& block);

}  // namespace floorcue
