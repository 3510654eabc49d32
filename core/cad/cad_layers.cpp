#include "core/cad/cad_layers.hpp"

#include <cctype>

namespace floorcue {

const char* to_string(CadLayerRole role) {
  switch (role) {
    case CadLayerRole::kWall: return "walls";
    case CadLayerRole::kDoor: return "doors";
    case CadLayerRole::kLabel: return "labels";
    case CadLayerRole::kIgnored: return "ignored";
    case CadLayerRole::kUnused: return "-";
  }
  return "-";
}

bool glob_match(std::string_view pattern, std::string_view name) {
  // Iterative matcher with one backtrack point for the last '*' (linear for usual patterns).
  size_t p = 0;
  size_t n = 0;
  size_t star = std::string_view::npos;
  size_t resume = 0;
  const auto same = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  };
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || (pattern[p] != '*' && same(pattern[p], name[n])))) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool matches_any(const std::vector<std::string>& patterns, std::string_view name) {
  for (const std::string& p : patterns) {
    if (glob_match(p, name)) return true;
  }
  return false;
}

CadLayerRole layer_role(const CadLayerPatterns& patterns, const std::string& layer) {
  if (matches_any(patterns.ignored, layer)) return CadLayerRole::kIgnored;
  if (matches_any(patterns.walls, layer)) return CadLayerRole::kWall;
  if (matches_any(patterns.doors, layer)) return CadLayerRole::kDoor;
  if (matches_any(patterns.labels, layer)) return CadLayerRole::kLabel;
  return CadLayerRole::kUnused;
}

nlohmann::ordered_json layers_json(const CadDrawing& drawing, const CadLayerPatterns& patterns) {
  nlohmann::ordered_json j;
  j["file"] = drawing.path.string();
  j["format"] = drawing.format;
  j["insunits"] = drawing.insunits ? nlohmann::ordered_json(*drawing.insunits) : nlohmann::ordered_json();
  j["layers"] = nlohmann::ordered_json::array();
  for (const CadLayerInfo& l : drawing.layers) {
    nlohmann::ordered_json e;
    e["name"] = l.name;
    e["role"] = to_string(layer_role(patterns, l.name));
    e["count"] = l.total();
    e["entities"] = l.counts;
    j["layers"].push_back(e);
  }
  j["notes"] = drawing.notes;
  return j;
}

std::vector<std::string> split_patterns(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  const auto flush = [&] {
    const size_t b = item.find_first_not_of(" \t");
    const size_t e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
    item.clear();
  };
  for (const char c : text) {
    if (c == ',') {
      flush();
    } else {
      item += c;
    }
  }
  flush();
  return out;
}

}  // namespace floorcue
