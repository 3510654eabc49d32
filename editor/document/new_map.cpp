#include "editor/document/new_map.hpp"

#include "core/map/map_server.hpp"
#include "core/map/room_segmentation.hpp"

namespace floorcue::editor {

SemanticMap new_map_from_floor_plan(const NewMapRequest& request) {
  namespace fs = std::filesystem;
  MapServerParams params;
  fs::path image;
  if (request.yaml) {
    params = load_map_server_yaml(*request.yaml);
    const fs::path listed(params.image);
    image = listed.is_absolute() ? listed : request.yaml->parent_path() / listed;
  } else {
    image = request.image;
    params.resolution_m_per_px = request.resolution_m_per_px;
    params.origin_x_m = request.origin_x_m;
    params.origin_y_m = request.origin_y_m;
  }
  image = fs::absolute(image).lexically_normal();
  params.image = image.string();
  validate_map_server_params(params, request.yaml ? request.yaml->string() : image.string());

  SemanticMap map;
  map.name = image.stem().string();
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.floor_plan.image = image.string();
  level.floor_plan.params = params;
  level.floor_plan.grid = load_occupancy_grid(image, params);
  map.levels.push_back(std::move(level));
  (void)resegment_rooms(map);  // core/map/room_segmentation.hpp, default config
  return map;
}

}  // namespace floorcue::editor
