#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/map/geometry.hpp"
#include "core/map/map_server.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

struct Rgb {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// An object class (paper Sec. III-B): display colour, detection confidence threshold tau
// (Sec. III-D; detections below it are ignored), whether the class moves (Sec. III-E) and
// whether a 2D LiDAR sees its objects (the beam-end model of Sec. III-C then measures
// distances to their outlines too, as the paper's code does for `storage`).
struct ObjectClass {
  std::string name;
  Rgb color;
  std::optional<double> confidence_threshold;  // tau in [0, 1]; none = lint finding
  bool dynamic = false;                        // dynamic classes mask LiDAR beams and are not semantic cues
  bool lidar_obstacle = false;                 // outlines go into the beam-end distance transform
  friend bool operator==(const ObjectClass&, const ObjectClass&) = default;
};

// A room: stable id, name (e.g. the door sign), category (Sec. III-F) and region in metres.
struct Room {
  int id = 0;
  std::string name;      // "" = unnamed
  std::string category;  // one of SemanticMap::categories, "" = none
  Polygon region;        // simple polygon in map metres; may be empty (no region yet)
  friend bool operator==(const Room&, const Room&) = default;
};

// An object rectangle of the abstract semantic map (Sec. III-B). A door between two rooms is
// one object; room membership is geometric, not stored.
struct Object {
  int id = 0;
  std::string class_name;
  Rect rect;  // metres; stored as given (lint reports inverted or degenerate rectangles)
  friend bool operator==(const Object&, const Object&) = default;
};

// A text sign (issue 28). The paper gives each room "a name, corresponding to a text sign"
// (Sec. III-B); TMCL (Zimmerman et al., IROS 2022) localizes by reading them. A sign is a text
// at a place on a wall, facing the side it is read from.
struct Sign {
  int id = 0;
  int room_id = -1;         // the room it names; -1 = none (a sign of its own text)
  std::string text;         // "" = the named room's name
  Point2 position{0, 0};    // on a wall, map metres
  double facing_rad = 0.0;  // map-frame direction its face points to, towards its readers
  friend bool operator==(const Sign&, const Sign&) = default;
};

// The floor plan of one level: an image with map_server parameters, loaded into a grid.
struct FloorPlan {
  std::string image;       // path relative to the map file's folder (or absolute)
  MapServerParams params;  // params.image is unused here; `image` is the reference
  OccupancyGrid grid;      // loaded from `image`; not serialized
};

struct Level {
  std::string id;    // stable, e.g. "0" or "ground"
  std::string name;  // display name
  FloorPlan floor_plan;
  std::vector<Room> rooms;
  std::vector<Object> objects;
  std::vector<Sign> signs;

  [[nodiscard]] const Room* find_room(int room_id) const;
  [[nodiscard]] Room* find_room(int room_id);
  [[nodiscard]] const Object* find_object(int object_id) const;
  [[nodiscard]] Object* find_object(int object_id);
  [[nodiscard]] const Sign* find_sign(int sign_id) const;
  [[nodiscard]] Sign* find_sign(int sign_id);
  // What the sign says: its own text, else its room's name ("" if neither).
  [[nodiscard]] std::string sign_text(const Sign& sign) const;
  // Rooms whose region contains the point (normally zero or one).
  [[nodiscard]] std::vector<int> rooms_at(const Point2& p) const;
};

struct SemanticMap {
  static constexpr const char* kFormat = "floorcue-semantic-map";
  // 2: levels have signs (issue 28); version 1 files load with none.
  static constexpr int kVersion = 2;

  std::string name;
  std::vector<ObjectClass> classes;
  std::vector<std::string> categories;
  std::vector<Level> levels;
  nlohmann::ordered_json metadata = nlohmann::ordered_json::object();  // free-form, kept as is
  std::filesystem::path path;  // the file it was loaded from / saved to ("" = never saved)

  [[nodiscard]] const ObjectClass* find_class(const std::string& name) const;
  [[nodiscard]] ObjectClass* find_class(const std::string& name);
  [[nodiscard]] int class_index(const std::string& name) const;     // -1 if absent
  [[nodiscard]] int category_index(const std::string& name) const;  // -1 if absent
  // Folder that relative paths in the map (floor plan images) are resolved against.
  [[nodiscard]] std::filesystem::path base_dir() const;
  // Smallest id not used by any room (objects: by any object) on any level.
  [[nodiscard]] int next_room_id() const;
  [[nodiscard]] int next_object_id() const;
  [[nodiscard]] int next_sign_id() const;
  // Sorts rooms, objects and signs by id on every level, classes keep their order.
  void sort_elements();
};

// The paper's classes (Table I, stability scores): dynamic when the score is below 0.6
// (cardboard, chair, person). Every class gets confidence threshold 0.5 and a fixed colour;
// `storage` is a LiDAR obstacle (the only class the paper's code paints into its map).
[[nodiscard]] std::vector<ObjectClass> default_classes();
// The paper's room categories (Sec. III-F): office, corridor, kitchen, reception.
[[nodiscard]] std::vector<std::string> default_categories();
// The default class entry for `name` if it is one of the paper's (aliases: people -> person),
// otherwise a class with a colour derived from the name, no threshold, dynamic and
// lidar_obstacle false.
[[nodiscard]] ObjectClass default_class_for(const std::string& name);

}  // namespace floorcue
