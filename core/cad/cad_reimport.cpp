#include "core/cad/cad_reimport.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/cad/cad_import_steps.hpp"
#include "core/cad/cad_options.hpp"
#include "core/common/error.hpp"
#include "core/map/region_raster.hpp"

namespace floorcue {

namespace {

using cad_steps::kRule;
constexpr double kRectTolerance_m = 1e-6;

bool same_rect(const Rect& a, const Rect& b) {
  return std::abs(a.x_min_m - b.x_min_m) < kRectTolerance_m &&
         std::abs(a.y_min_m - b.y_min_m) < kRectTolerance_m &&
         std::abs(a.x_max_m - b.x_max_m) < kRectTolerance_m &&
         std::abs(a.y_max_m - b.y_max_m) < kRectTolerance_m;
}

Diagnostic note(std::string message) {
  Diagnostic d;
  d.rule = kRule;
  d.severity = Severity::kInfo;
  d.message = std::move(message);
  return d;
}

size_t level_index(const SemanticMap& map, const std::string& id) {
  for (size_t i = 0; i < map.levels.size(); ++i) {
    if (map.levels[i].id == id) return i;
  }
  throw Error("the map has no level '" + id + "', which its drawing record names", {map.path.string()});
}

// Objects: the user's stay, imported ones follow the drawing (see the header).
void merge_objects(const Level& old_level, const CadSourceRecord& old_record, int next_id,
                   CadImportResult& fresh, CadReimportReport& report) {
  std::map<int, const CadImportedObject*> imported;
  for (const CadImportedObject& o : old_record.objects) imported[o.id] = &o;
  std::vector<Object> objects;
  std::vector<CadImportedObject> record;  // the new record's objects
  std::set<std::string> claimed;          // sources whose object the user edited or deleted
  std::map<std::string, int> reuse;       // source -> id of its unchanged imported object
  for (const Object& o : old_level.objects) {
    const auto it = imported.find(o.id);
    if (it == imported.end()) {
      objects.push_back(o);
      ++report.objects_kept;
    } else if (o.class_name != it->second->class_name || !same_rect(o.rect, it->second->rect)) {
      objects.push_back(o);
      record.push_back(*it->second);
      claimed.insert(it->second->source);
      ++report.objects_kept;
    } else {
      reuse[it->second->source] = o.id;
    }
  }
  std::set<int> present;
  for (const Object& o : old_level.objects) present.insert(o.id);
  for (const CadImportedObject& o : old_record.objects) {
    if (!present.count(o.id)) {
      record.push_back(o);  // deleted by the user: stays deleted
      claimed.insert(o.source);
    }
  }
  for (const CadImportedObject& f : fresh.source.objects) {
    if (claimed.count(f.source)) continue;
    const auto r = reuse.find(f.source);
    const int id = r != reuse.end() ? r->second : next_id++;
    (r != reuse.end() ? report.objects_updated : report.objects_added)++;
    if (r != reuse.end()) reuse.erase(r);
    objects.push_back({id, f.class_name, f.rect});
    record.push_back({id, f.source, f.class_name, f.rect});
  }
  report.objects_removed = static_cast<int>(reuse.size());
  for (const auto& [source, id] : reuse)
    fresh.warnings.push_back(note("object #" + std::to_string(id) + " is gone from the drawing; removed"));
  fresh.map.levels.front().objects = std::move(objects);
  fresh.source.objects = std::move(record);
}

// Pixel overlaps between new rooms (value = index + 1) and old rooms (value = index + 1).
std::map<std::pair<int, int>, int> overlaps(const cv::Mat& fresh, const cv::Mat& old) {
  std::map<std::pair<int, int>, int> n;
  for (int r = 0; r < fresh.rows; ++r)
    for (int c = 0; c < fresh.cols; ++c) ++n[{fresh.at<int>(r, c), old.at<int>(r, c)}];
  return n;
}

// Greedy matching by intersection over union, best pairs first; a match needs IoU >= 1/2.
std::map<int, int> match_rooms(const Level& fresh, const Level& old) {
  const cv::Mat f = rasterize_rooms(fresh);
  Level old_on_fresh = old;
  old_on_fresh.floor_plan.grid = fresh.floor_plan.grid;
  const cv::Mat o = rasterize_rooms(old_on_fresh);
  const auto n = overlaps(f, o);
  std::map<int, int> area_f;
  std::map<int, int> area_o;
  for (const auto& [k, count] : n) {
    area_f[k.first] += count;
    area_o[k.second] += count;
  }
  std::vector<std::tuple<double, int, int>> pairs;
  for (const auto& [k, count] : n) {
    if (k.first == 0 || k.second == 0) continue;
    const double iou = count / static_cast<double>(area_f[k.first] + area_o[k.second] - count);
    if (iou >= 0.5) pairs.emplace_back(-iou, k.first - 1, k.second - 1);
  }
  std::sort(pairs.begin(), pairs.end());
  std::map<int, int> match;  // fresh index -> old index
  std::set<int> used;
  for (const auto& [neg, fi, oi] : pairs) {
    if (match.count(fi) || used.count(oi)) continue;
    match[fi] = oi;
    used.insert(oi);
  }
  return match;
}

// Rooms: new regions, old ids, categories and user-given names (see the header).
void merge_rooms(const Level& old_level, const CadSourceRecord& old_record, int next_id,
                 CadImportResult& fresh, CadReimportReport& report) {
  Level& level = fresh.map.levels.front();
  std::map<int, std::string> imported_name;
  for (const CadImportedRoom& r : old_record.rooms) imported_name[r.id] = r.name;
  const std::map<int, int> match = match_rooms(level, old_level);
  std::set<int> matched_old;
  std::vector<CadImportedRoom> record;  // the drawing's names, not the user's (see cad_source.hpp)
  for (size_t i = 0; i < level.rooms.size(); ++i) {
    Room& room = level.rooms[i];
    const std::string drawn_name = room.name;
    // The import's record of this room (same order as the rooms): the area its label states.
    const CadImportedRoom drawn = i < fresh.source.rooms.size() ? fresh.source.rooms[i] : CadImportedRoom{};
    const auto m = match.find(static_cast<int>(i));
    if (m == match.end()) {
      room.id = next_id++;
      ++report.rooms_added;
      record.push_back({room.id, drawn_name, drawn.area_m2, drawn.area_text});
      continue;
    }
    const Room& old = old_level.rooms[static_cast<size_t>(m->second)];
    matched_old.insert(m->second);
    ++report.rooms_matched;
    room.id = old.id;
    if (!old.category.empty()) room.category = old.category;
    const auto n = imported_name.find(old.id);
    const bool renamed_by_user = n == imported_name.end() || n->second != old.name;
    if (renamed_by_user) room.name = old.name;
    record.push_back({room.id, drawn_name, drawn.area_m2, drawn.area_text});
  }
  fresh.source.rooms = std::move(record);
  for (size_t k = 0; k < old_level.rooms.size(); ++k) {
    if (matched_old.count(static_cast<int>(k))) continue;
    const Room& old = old_level.rooms[k];
    if (imported_name.count(old.id)) {
      ++report.rooms_dropped;
      fresh.warnings.push_back(note("room #" + std::to_string(old.id) + " '" + old.name +
                                    "' is no longer in the drawing; removed"));
    } else {
      level.rooms.push_back(old);
      ++report.rooms_kept;
      fresh.warnings.push_back(note("room #" + std::to_string(old.id) + " '" + old.name +
                                    "' (drawn by hand) matches no room of the drawing; kept"));
    }
  }
}

}  // namespace

CadImportOptions recorded_import_options(const SemanticMap& map) {
  CadImportOptions o;
  const std::optional<CadSourceRecord> record = read_cad_source(map);
  if (record) {
    o = cad_options_from_json(record->options, o, map.path.string());
    if (!record->level.empty()) o.level_id = record->level;
  }
  o.map_path = map.path;
  for (const Level& l : map.levels) {
    if (l.id == o.level_id) o.image = l.floor_plan.image;
  }
  return o;
}

CadReimportResult reimport_cad(const SemanticMap& map, const std::filesystem::path& drawing,
                               const CadImportOptions& options) {
  const std::optional<CadSourceRecord> record = read_cad_source(map);
  if (!record && drawing.empty()) {
    throw Error("the map records no source drawing; name the drawing to import", {map.path.string()});
  }
  const CadSourceRecord old_record = record ? *record : CadSourceRecord{};
  const std::string level_id = record && !record->level.empty() ? record->level : options.level_id;
  const std::filesystem::path file = drawing.empty() ? cad_source_file(map, *record) : drawing;
  CadImportOptions o = options;
  o.level_id = level_id;
  if (o.map_path.empty()) o.map_path = map.path;

  CadReimportResult out;
  out.import = new_map_from_cad(file, o);
  CadImportResult& fresh = out.import;
  const Level& old_level = map.levels.at(level_index(map, level_id));
  merge_objects(old_level, old_record, map.next_object_id(), fresh, out.report);
  merge_rooms(old_level, old_record, map.next_room_id(), fresh, out.report);

  SemanticMap merged = map;
  Level& target = merged.levels[level_index(merged, level_id)];
  Level& level = fresh.map.levels.front();
  level.id = target.id;
  level.name = target.name;
  target = std::move(level);
  for (const ObjectClass& c : fresh.map.classes) {
    if (merged.find_class(c.name) == nullptr) merged.classes.push_back(c);
  }
  write_cad_source(merged, fresh.source);
  merged.sort_elements();
  fresh.map = std::move(merged);
  return out;
}

}  // namespace floorcue
