#include "core/log/log_records.hpp"

#include <algorithm>

namespace floorcue {

namespace {
template <typename T>
int index_of(const std::vector<T>& items, const std::string& id) {
  const auto it = std::find_if(items.begin(), items.end(), [&](const T& s) { return s.id == id; });
  return it == items.end() ? -1 : static_cast<int>(it - items.begin());
}
}  // namespace

int LogHeader::lidar_index(const std::string& id) const { return index_of(lidars, id); }
int LogHeader::camera_index(const std::string& id) const { return index_of(cameras, id); }

bool operator==(const ScanRecord& a, const ScanRecord& b) {
  // NaN (null, no return) equals NaN here: two scans are equal when they say the same thing.
  return a.t_s == b.t_s && a.lidar == b.lidar &&
         std::equal(a.ranges_m.begin(), a.ranges_m.end(), b.ranges_m.begin(), b.ranges_m.end(),
                    [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); });
}

std::optional<double> TextRead::bearing(const CameraInfo& camera) const {
  if (bbox_px) return camera.column_bearing_rad(0.5 * ((*bbox_px)[0] + (*bbox_px)[2]));
  return bearing_rad;
}

double record_time_s(const LogRecord& record) {
  return std::visit([](const auto& r) { return r.t_s; }, record);
}

}  // namespace floorcue
