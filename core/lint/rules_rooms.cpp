#include <algorithm>
#include <cctype>
#include <cstdio>

#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"

namespace floorcue::lint_rules_detail {

namespace {

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Segments ab and cd cross at a single point interior to both (touching does not count).
bool properly_cross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(a, b, c);
  const double d2 = cross(a, b, d);
  const double d3 = cross(c, d, a);
  const double d4 = cross(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// First pair of non-adjacent edges that cross, as a point; sweep over edges sorted by x.
std::optional<Point2> self_crossing(const Polygon& p) {
  const size_t n = p.size();
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  auto x_lo = [&](size_t e) { return std::min(p[e].x(), p[(e + 1) % n].x()); };
  auto x_hi = [&](size_t e) { return std::max(p[e].x(), p[(e + 1) % n].x()); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x_lo(a) < x_lo(b); });
  for (size_t i = 0; i < n; ++i) {
    const size_t e = order[i];
    for (size_t j = i + 1; j < n && x_lo(order[j]) <= x_hi(e); ++j) {
      const size_t f = order[j];
      if ((e + 1) % n == f || (f + 1) % n == e) continue;  // neighbours share a vertex
      if (properly_cross(p[e], p[(e + 1) % n], p[f], p[(f + 1) % n])) return p[e];
    }
  }
  return std::nullopt;
}

bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

}  // namespace

FindingPlace room_place(const LevelContext& level, size_t r) {
  const Room& room = level.level().rooms[r];
  std::optional<Point2> at;
  if (!room.region.empty()) at = bounding_box(room.region).center();
  return {level.index(), room.id, std::nullopt, room_pointer(static_cast<size_t>(level.index()), r), at};
}

std::string room_label(const Room& room) {
  return "room " + std::to_string(room.id) + (blank(room.name) ? "" : " (" + room.name + ")");
}

void check_room_fields(const SemanticMap& /*map*/, LevelContext& level, FindingSink& sink) {
  const std::vector<Room>& rooms = level.level().rooms;
  for (size_t r = 0; r < rooms.size(); ++r) {
    const Room& room = rooms[r];
    const FindingPlace place = room_place(level, r);
    if (blank(room.name))
      sink.add(rule::kRoomUnnamed, "room " + std::to_string(room.id) + " has no name", place);
    if (room.category.empty()) sink.add(rule::kRoomNoCategory, room_label(room) + " has no category", place);
    if (room.region.size() < 3) {
      sink.add(
          rule::kRoomInvalidRegion,
          room_label(room) + (room.region.empty() ? " has no region"
                                                  : " has a region of " + std::to_string(room.region.size()) +
                                                        " vertices; a polygon needs at least 3"),
          place);
    } else if (std::abs(signed_area(room.region)) < 1e-9) {
      sink.add(rule::kRoomInvalidRegion, room_label(room) + " has a region with no area", place);
    } else if (sink.enabled(rule::kRoomInvalidRegion)) {
      if (const auto at = self_crossing(room.region)) {
        FindingPlace p = place;
        p.at_m = *at;
        char where[64];
        std::snprintf(where, sizeof where, " near (%.2f, %.2f)", at->x(), at->y());
        sink.add(rule::kRoomInvalidRegion, room_label(room) + "'s region crosses itself" + where, p);
      }
    }
  }
}

}  // namespace floorcue::lint_rules_detail
