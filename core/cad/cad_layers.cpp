#include "core/cad/cad_layers.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/cad/cad_import_steps.hpp"
#include "core/cad/cad_units.hpp"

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

namespace {

// Why `layer` has its role under `patterns`: the pattern that gave it.
std::string pattern_reason(const CadLayerPatterns& patterns, const std::string& layer) {
  const std::pair<const std::vector<std::string>*, const char*> lists[] = {
      {&patterns.ignored, "--ignore-layers"}, {&patterns.walls, "--wall-layers"},
      {&patterns.doors, "--door-layers"},     {&patterns.labels, "--label-layers"}};
  for (const auto& [list, flag] : lists) {
    for (const std::string& p : *list) {
      if (glob_match(p, layer)) return std::string("matches ") + p + " (" + flag + ")";
    }
  }
  return "matches no layer pattern";
}

}  // namespace

nlohmann::ordered_json layers_json(const CadDrawing& drawing, const CadLayerPatterns& patterns, bool guess,
                                   std::optional<double> metres_per_unit_known) {
  nlohmann::ordered_json j;
  j["file"] = drawing.path.string();
  j["format"] = drawing.format;
  j["insunits"] = drawing.insunits ? nlohmann::ordered_json(*drawing.insunits) : nlohmann::ordered_json();
  double s = metres_per_unit_known.value_or(0.0);
  if (!metres_per_unit_known && drawing.insunits) {
    if (const auto u = units_from_insunits(*drawing.insunits)) s = metres_per_unit(*u);
  }
  std::vector<CadLayerGuess> guesses;
  if (guess) guesses = guess_layer_roles(drawing, s, patterns);
  const bool from_guess = guess && !patterns_find_walls(drawing, patterns) &&
                          patterns_find_walls(drawing, patterns_from_guesses(guesses, patterns));
  j["roles_from"] = from_guess ? "guess" : "patterns";
  j["layers"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < drawing.layers.size(); ++i) {
    const CadLayerInfo& l = drawing.layers[i];
    nlohmann::ordered_json e;
    e["name"] = l.name;
    const CadLayerGuess* g = i < guesses.size() ? &guesses[i] : nullptr;
    e["role"] = to_string(from_guess ? g->role : layer_role(patterns, l.name));
    e["doors_too"] = from_guess ? g->doors_too : layer_role(patterns, l.name) == CadLayerRole::kWall &&
                                                     matches_any(patterns.doors, l.name);
    e["why"] = from_guess ? "guessed: " + g->reason : pattern_reason(patterns, l.name);
    e["count"] = l.total();
    e["entities"] = l.counts;
    if (g != nullptr) {
      e["guess"] = {{"role", to_string(g->role)}, {"doors_too", g->doors_too}, {"reason", g->reason}};
    }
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

namespace {

struct GuessWord {
  const char* word;
  const char* kind;
};

// Words (lower case, UTF-8) of layer names in English, German, French, Spanish, Italian,
// Portuguese, Dutch, Danish, Norwegian, Swedish and Polish. Words of 4 bytes or more match
// anywhere in a token ("Innenwand", "ytervægge"), shorter ones only at its start.
constexpr GuessWord kGuessWords[] = {
    {"wall", "wall"},      {"wand", "wall"},       {"wände", "wall"},      {"waende", "wall"},
    {"mauer", "wall"},     {"mur", "wall"},        {"muro", "wall"},       {"muur", "wall"},
    {"pared", "wall"},     {"parete", "wall"},     {"parede", "wall"},     {"væg", "wall"},
    {"vaeg", "wall"},      {"vägg", "wall"},       {"vagg", "wall"},       {"vegg", "wall"},
    {"ściana", "wall"},    {"sciana", "wall"},     {"column", "wall"},     {"stütze", "wall"},
    {"stuetze", "wall"},   {"säule", "wall"},      {"saeule", "wall"},     {"poteau", "wall"},
    {"pilar", "wall"},     {"søjle", "wall"},      {"window", "window"},   {"fenster", "window"},
    {"fenêtre", "window"}, {"fenetre", "window"},  {"ventana", "window"},  {"finestra", "window"},
    {"janela", "window"},  {"raam", "window"},     {"vindue", "window"},   {"vindu", "window"},
    {"fönster", "window"}, {"fonster", "window"},  {"okno", "window"},     {"glaz", "window"},
    {"door", "door"},      {"tür", "door"},        {"tuer", "door"},       {"türe", "door"},
    {"porte", "door"},     {"porta", "door"},      {"puerta", "door"},     {"deur", "door"},
    {"dør", "door"},       {"doer", "door"},       {"dörr", "door"},       {"dorr", "door"},
    {"drzwi", "door"},     {"room", "label"},      {"raum", "label"},      {"räume", "label"},
    {"text", "label"},     {"tekst", "label"},     {"texte", "label"},     {"texto", "label"},
    {"testo", "label"},    {"name", "label"},      {"label", "label"},     {"beschrift", "label"},
    {"schrift", "label"},  {"navn", "label"},      {"namn", "label"},      {"nom", "label"},
    {"pièce", "label"},    {"salle", "label"},     {"rum", "label"},       {"lokal", "label"},
    {"zimmer", "label"},   {"iden", "label"},      {"furn", "other"},      {"möbel", "other"},
    {"moebel", "other"},   {"mobilier", "other"},  {"mueble", "other"},    {"møbel", "other"},
    {"møbler", "other"},   {"inventar", "other"},  {"einricht", "other"},  {"equip", "other"},
    {"sanit", "other"},    {"hatch", "other"},     {"schraff", "other"},   {"patt", "other"},
    {"grid", "other"},     {"raster", "other"},    {"achse", "other"},     {"axis", "other"},
    {"axes", "other"},     {"hidden", "other"},    {"verdeckt", "other"},  {"ceiling", "other"},
    {"decke", "other"},    {"clng", "other"},      {"frame", "other"},     {"rahmen", "other"},
    {"plankopf", "other"}, {"border", "other"},    {"bemaß", "ignored"},   {"bemass", "ignored"},
    {"cotation", "ignored"}, {"cota", "ignored"},  {"maatvoering", "ignored"}, {"mål", "ignored"},
};

// Lower case for ASCII and the Latin-1 letters of UTF-8 (À..Þ -> à..þ).
std::string guess_lower(const std::string& s) {
  std::string out = s;
  for (size_t i = 0; i < out.size(); ++i) {
    const auto c = static_cast<unsigned char>(out[i]);
    if (c < 0x80) {
      out[i] = static_cast<char>(std::tolower(c));
    } else if (c == 0xC3 && i + 1 < out.size()) {
      const auto d = static_cast<unsigned char>(out[i + 1]);
      if (d >= 0x80 && d <= 0x9E && d != 0x97) out[i + 1] = static_cast<char>(d + 0x20);
      ++i;
    }
  }
  return out;
}

// Runs of letters (ASCII letters and any UTF-8 byte).
std::vector<std::string> guess_tokens(const std::string& name) {
  std::vector<std::string> tokens(1);
  for (const char ch : guess_lower(name)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x80 || std::isalpha(c)) {
      tokens.back() += ch;
    } else if (!tokens.back().empty()) {
      tokens.emplace_back();
    }
  }
  if (tokens.back().empty()) tokens.pop_back();
  return tokens;
}

struct GuessContent {
  int straight = 0;
  double straight_len = 0.0;  // metres (drawing units when the unit is not known)
  double axis_len = 0.0;      // of that, along the plan's axes
  int texts = 0;
  int swings = 0;
  int inserts = 0;
};

double guess_angle_mod90(const Point2& a, const Point2& b) {
  double deg = std::atan2(b.y() - a.y(), b.x() - a.x()) * 180.0 / 3.14159265358979323846;
  deg = std::fmod(deg, 90.0);
  return deg < 0.0 ? deg + 90.0 : deg;
}

// The plan's axes: the most common segment direction (modulo 90 degrees), by length, in 1 degree bins.
double guess_axes(const CadDrawing& drawing) {
  std::vector<double> bins(90, 0.0);
  for (const CadEntity& e : drawing.entities) {
    if (e.annotation || e.in_block || (e.type != CadEntityType::kLine && e.type != CadEntityType::kPolyline)) continue;
    for (const CadPath& p : e.paths)
      for (size_t i = 1; i < p.size(); ++i) {
        const double angle = guess_angle_mod90(p[i - 1], p[i]);
        const double len = (p[i] - p[i - 1]).norm();
        if (!std::isfinite(angle) || !std::isfinite(len)) continue;  // stray NaN or huge coordinates
        bins[static_cast<size_t>(std::lround(angle)) % 90] += len;
      }
  }
  return static_cast<double>(std::max_element(bins.begin(), bins.end()) - bins.begin());
}

std::map<std::string, GuessContent> guess_contents(const CadDrawing& drawing, double s, const DoorSwingOptions& o) {
  const double axes = guess_axes(drawing);
  const double unit = s > 0.0 ? s : 1.0;
  std::map<std::string, GuessContent> out;
  std::map<std::string, std::vector<const CadEntity*>> linework;
  for (const CadEntity& e : drawing.entities) {
    if (e.annotation || e.in_block) continue;
    GuessContent& c = out[e.layer];
    if (e.type == CadEntityType::kText || e.type == CadEntityType::kMText) ++c.texts;
    if (cad_steps::is_linework(e.type)) linework[e.layer].push_back(&e);
    if (e.type != CadEntityType::kLine && e.type != CadEntityType::kPolyline) continue;
    ++c.straight;
    for (const CadPath& p : e.paths) {
      for (size_t i = 1; i < p.size(); ++i) {
        const double len = (p[i] - p[i - 1]).norm() * unit;
        const double off = std::abs(guess_angle_mod90(p[i - 1], p[i]) - axes);
        c.straight_len += len;
        if (std::min(off, 90.0 - off) <= 2.0) c.axis_len += len;
      }
    }
  }
  for (const CadInsert& i : drawing.inserts) ++out[i.layer].inserts;
  if (s > 0.0) {
    for (const auto& [layer, lines] : linework) out[layer].swings = static_cast<int>(find_door_swings(lines, s, o).size());
  }
  return out;
}

std::string guess_figure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The role a layer's name gives, or false.
bool guess_from_name(const std::string& name, CadLayerGuess& g) {
  bool wall = false, window = false, door = false, label = false, other = false, ignored = false;
  std::string said;
  for (const CadLayerWord& w : layer_name_words(name)) {
    wall = wall || w.kind == "wall";
    window = window || w.kind == "window";
    door = door || w.kind == "door";
    label = label || w.kind == "label";
    other = other || w.kind == "other";
    ignored = ignored || w.kind == "ignored";
    said += (said.empty() ? "'" : ", '") + w.word + "' (" + w.kind + ")";
  }
  if (said.empty()) return false;
  g.reason = "name: " + said;
  if (ignored) {
    g.role = CadLayerRole::kIgnored;
  } else if (wall || window) {
    g.role = CadLayerRole::kWall;
    g.doors_too = door;
    if (door) g.reason += ": windows are walls, door swings and blocks doors";
  } else if (door) {
    g.role = CadLayerRole::kDoor;
  } else if (label) {
    g.role = CadLayerRole::kLabel;
  } else {
    g.role = CadLayerRole::kUnused;
    g.reason += ": not walls";
  }
  return true;
}

void guess_from_content(const GuessContent& c, double longest, bool metres, CadLayerGuess& g) {
  const double share = c.straight_len > 0.0 ? c.axis_len / c.straight_len : 0.0;
  const std::string lines = std::to_string(c.straight) + " straight lines (" + guess_figure(c.straight_len) +
                            (metres ? " m" : " drawing units") + "), " + std::to_string(std::lround(100.0 * share)) +
                            "% along the plan's axes";
  const std::string swings = c.swings > 0 ? ", " + std::to_string(c.swings) + " door swings" : "";
  const std::string texts = c.texts > 0 ? ", " + std::to_string(c.texts) + " TEXT/MTEXT" : "";
  // Walls: a good part of the drawing's straight linework, mostly along the plan's axes.
  if (c.straight >= 4 && share >= 0.6 && c.straight_len >= 0.02 * longest) {
    g.role = CadLayerRole::kWall;
    g.reason = "contents: " + lines + swings + texts;
  } else if (c.swings > 0) {
    g.role = CadLayerRole::kDoor;
    g.reason = "contents: " + std::to_string(c.swings) + " door swings";
  } else if (c.texts > 0) {
    g.role = CadLayerRole::kLabel;
    g.reason = "contents: " + std::to_string(c.texts) + " TEXT/MTEXT";
  } else {
    g.reason = c.straight > 0 ? "contents: " + lines + ": not enough for walls" : "nothing walls, doors or labels are";
  }
}

}  // namespace

std::vector<CadLayerWord> layer_name_words(const std::string& layer) {
  std::vector<CadLayerWord> out;
  for (const std::string& token : guess_tokens(layer)) {
    for (const GuessWord& w : kGuessWords) {
      const std::string word = w.word;
      const bool match = word.size() >= 4 ? token.find(word) != std::string::npos : token.rfind(word, 0) == 0;
      if (match) {
        out.push_back({word, w.kind});
        break;
      }
    }
  }
  return out;
}

std::vector<CadLayerGuess> guess_layer_roles(const CadDrawing& drawing, double s, const CadLayerPatterns& base,
                                             const DoorSwingOptions& swings) {
  const std::map<std::string, GuessContent> contents = guess_contents(drawing, s, swings);
  double longest = 0.0;
  for (const auto& [layer, c] : contents) longest = std::max(longest, c.straight_len);
  std::vector<CadLayerGuess> out;
  for (const CadLayerInfo& info : drawing.layers) {
    CadLayerGuess g;
    g.layer = info.name;
    const auto c = contents.find(info.name);
    if (matches_any(base.ignored, info.name)) {
      g.role = CadLayerRole::kIgnored;
      g.reason = "an ignored layer (--ignore-layers)";
    } else if (!guess_from_name(info.name, g)) {
      guess_from_content(c == contents.end() ? GuessContent{} : c->second, longest, s > 0.0, g);
    }
    out.push_back(std::move(g));
  }
  return out;
}

CadLayerPatterns patterns_from_guesses(const std::vector<CadLayerGuess>& guesses, const CadLayerPatterns& base) {
  CadLayerPatterns p;
  p.walls.clear();
  p.doors.clear();
  p.labels.clear();
  p.ignored = base.ignored;
  for (const CadLayerGuess& g : guesses) {
    if (g.role == CadLayerRole::kWall) p.walls.push_back(g.layer);
    if (g.role == CadLayerRole::kDoor || g.doors_too) p.doors.push_back(g.layer);
    if (g.role == CadLayerRole::kLabel) p.labels.push_back(g.layer);
    if (g.role == CadLayerRole::kIgnored && !matches_any(base.ignored, g.layer)) p.ignored.push_back(g.layer);
  }
  return p;
}

bool patterns_find_walls(const CadDrawing& drawing, const CadLayerPatterns& patterns) {
  return std::any_of(drawing.entities.begin(), drawing.entities.end(), [&](const CadEntity& e) {
    return !e.annotation && cad_steps::is_linework(e.type) && layer_role(patterns, e.layer) == CadLayerRole::kWall;
  });
}

}  // namespace floorcue
