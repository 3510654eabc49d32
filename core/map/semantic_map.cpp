#include "core/map/semantic_map.hpp"

#include <algorithm>
#include <cstdint>
#include <string_view>

namespace floorcue {

const Room* Level::find_room(int room_id) const {
  const auto it =
      std::find_if(rooms.begin(), rooms.end(), [room_id](const Room& r) { return r.id == room_id; });
  return it == rooms.end() ? nullptr : &*it;
}
Room* Level::find_room(int room_id) {
  return const_cast<Room*>(
      std::as_const(*this).find_room(room_id));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}
const Object* Level::find_object(int object_id) const {
  const auto it = std::find_if(objects.begin(), objects.end(),
                               [object_id](const Object& o) { return o.id == object_id; });
  return it == objects.end() ? nullptr : &*it;
}
Object* Level::find_object(int object_id) {
  return const_cast<Object*>(
      std::as_const(*this).find_object(object_id));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

const Sign* Level::find_sign(int sign_id) const {
  const auto it =
      std::find_if(signs.begin(), signs.end(), [sign_id](const Sign& s) { return s.id == sign_id; });
  return it == signs.end() ? nullptr : &*it;
}
Sign* Level::find_sign(int sign_id) {
  return const_cast<Sign*>(std::as_const(*this).find_sign(sign_id));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

std::string Level::sign_text(const Sign& sign) const {
  if (!sign.text.empty()) return sign.text;
  const Room* room = find_room(sign.room_id);
  return room == nullptr ? std::string() : room->name;
}

std::vector<int> Level::rooms_at(const Point2& p) const {
  std::vector<int> ids;
  for (const Room& r : rooms) {
    if (r.region.size() >= 3 && contains(r.region, p)) ids.push_back(r.id);
  }
  return ids;
}

const ObjectClass* SemanticMap::find_class(const std::string& class_name) const {
  const auto it = std::find_if(classes.begin(), classes.end(),
                               [&](const ObjectClass& c) { return c.name == class_name; });
  return it == classes.end() ? nullptr : &*it;
}
ObjectClass* SemanticMap::find_class(const std::string& class_name) {
  return const_cast<ObjectClass*>(std::as_const(*this).find_class(class_name));  // NOLINT
}
int SemanticMap::class_index(const std::string& class_name) const {
  const ObjectClass* c = find_class(class_name);
  return c == nullptr ? -1 : static_cast<int>(c - classes.data());
}
int SemanticMap::category_index(const std::string& category) const {
  const auto it = std::find(categories.begin(), categories.end(), category);
  return it == categories.end() ? -1 : static_cast<int>(it - categories.begin());
}

std::filesystem::path SemanticMap::base_dir() const {
  return path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
}

int SemanticMap::next_room_id() const {
  int next = 1;
  for (const Level& l : levels)
    for (const Room& r : l.rooms) next = std::max(next, r.id + 1);
  return next;
}
int SemanticMap::next_object_id() const {
  int next = 1;
  for (const Level& l : levels)
    for (const Object& o : l.objects) next = std::max(next, o.id + 1);
  return next;
}

int SemanticMap::next_sign_id() const {
  int next = 1;
  for (const Level& l : levels)
    for (const Sign& s : l.signs) next = std::max(next, s.id + 1);
  return next;
}

void SemanticMap::sort_elements() {
  for (Level& l : levels) {
    std::stable_sort(l.rooms.begin(), l.rooms.end(),
                     [](const Room& a, const Room& b) { return a.id < b.id; });
    std::stable_sort(l.objects.begin(), l.objects.end(),
                     [](const Object& a, const Object& b) { return a.id < b.id; });
    std::stable_sort(l.signs.begin(), l.signs.end(), [](const Sign& a, const Sign& b) { return a.id < b.id; });
  }
}

namespace {

struct PaperClass {
  const char* name;
  double stability;  // paper Table I
  Rgb color;
};

// Colours: a qualitative palette that stays readable over a white floor plan.
constexpr PaperClass kPaperClasses[] = {
    {"sink", 0.97, {31, 119, 180}},    {"door", 0.96, {214, 39, 40}},
    {"oven", 0.90, {255, 127, 14}},    {"whiteboard", 0.91, {44, 160, 44}},
    {"table", 0.95, {148, 103, 189}},  {"cardboard", 0.46, {140, 86, 75}},
    {"plant", 0.88, {23, 190, 207}},   {"drawers", 0.86, {188, 189, 34}},
    {"sofa", 0.99, {227, 119, 194}},   {"storage", 0.96, {127, 127, 127}},
    {"chair", 0.58, {255, 187, 120}},  {"extinguisher", 0.84, {255, 0, 127}},
    {"person", 0.11, {152, 223, 138}}, {"desk", 1.00, {0, 90, 160}},
};
constexpr double kStableScore = 0.6;  // Sec. III-E: stable above 0.6
constexpr double kDefaultThreshold = 0.5;
// hsmcl's FloorMap paints the objects of class index 9 (`storage`) into the map before its
// distance transform (augmentedClasses = {9}); no other class.
constexpr std::string_view kPaperLidarObstacle = "storage";

ObjectClass from_paper(const PaperClass& p, const std::string& name) {
  return {name, p.color, kDefaultThreshold, p.stability < kStableScore, p.name == kPaperLidarObstacle};
}

}  // namespace

std::vector<ObjectClass> default_classes() {
  std::vector<ObjectClass> out;
  for (const PaperClass& p : kPaperClasses) out.push_back(from_paper(p, p.name));
  return out;
}

std::vector<std::string> default_categories() { return {"office", "corridor", "kitchen", "reception"}; }

ObjectClass default_class_for(const std::string& name) {
  const std::string key = name == "people" ? "person" : name;
  for (const PaperClass& p : kPaperClasses) {
    if (key == p.name) return from_paper(p, name);
  }
  // FNV-1a, not std::hash: the colour of a class must not depend on the standard library.
  uint64_t h = 14695981039346656037ULL;
  for (const char c : name) h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ULL;
  const Rgb color{static_cast<uint8_t>(40 + h % 180), static_cast<uint8_t>(40 + (h / 180) % 180),
                  static_cast<uint8_t>(40 + (h / 32400) % 180)};
  return {name, color, std::nullopt, false};
}

}  // namespace floorcue
