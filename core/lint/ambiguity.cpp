#include "core/lint/ambiguity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

namespace floorcue {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Orthogonal2 rotation(double angle_rad) {
  Orthogonal2 r;
  r << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  return r;
}

bool is_wall(const cv::Mat& free, int col, int row) {
  constexpr int kDc[] = {1, -1, 0, 0};
  constexpr int kDr[] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int c = col + kDc[k];
    const int r = row + kDr[k];
    if (c < 0 || r < 0 || c >= free.cols || r >= free.rows || free.at<uint8_t>(r, c) == 0) return true;
  }
  return false;
}

// Second moments of the free cells: principal axis angle (mod pi) and anisotropy.
void set_principal_axis(RoomShape& s, const Eigen::Matrix2d& cov) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double lo = eig.eigenvalues()(0);
  const double hi = eig.eigenvalues()(1);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  s.principal_angle_rad = std::atan2(axis.y(), axis.x());
  constexpr double kMinAnisotropy = 1.05;  // below: the axis is noise (squares, discs)
  s.has_principal_axis = hi > kMinAnisotropy * lo;
}

void build_distance_patch(RoomShape& s, double res, double tolerance_m) {
  if (s.walls_m.empty()) return;
  double x0 = kInf;
  double x1 = -kInf;
  double y0 = kInf;
  double y1 = -kInf;
  for (const Point2& p : s.walls_m) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  const int margin = static_cast<int>(std::ceil(tolerance_m / res)) + 2;
  const int w = static_cast<int>(std::lround((x1 - x0) / res)) + 2 * margin + 1;
  const int h = static_cast<int>(std::lround((y1 - y0) / res)) + 2 * margin + 1;
  s.patch_origin_m = {x0 - margin * res, y1 + margin * res};
  s.resolution_m_per_px = res;
  cv::Mat mask(h, w, CV_8U, cv::Scalar(255));
  for (const Point2& p : s.walls_m) {
    const auto c = static_cast<int>(std::lround((p.x() - s.patch_origin_m.x()) / res));
    const auto r = static_cast<int>(std::lround((s.patch_origin_m.y() - p.y()) / res));
    mask.at<uint8_t>(r, c) = 0;
  }
  cv::distanceTransform(mask, s.distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE);
}

// max over `points` (frame of `from`) of the distance to `to`'s walls after `t`; stops
// early once above `limit`.
double directed_distance(const std::vector<Point2>& points, const Orthogonal2& t, const RoomShape& to,
                         double limit) {
  double worst = 0.0;
  for (const Point2& p : points) {
    worst = std::max(worst, to.wall_distance_m(t * p));
    if (worst > limit) return worst;
  }
  return worst;
}

std::vector<double> candidate_angles(const RoomShape& a, const RoomShape& b, bool mirrored) {
  std::vector<double> angles;
  for (int k = 0; k < 4; ++k) angles.push_back(k * std::numbers::pi / 2);
  if (a.has_principal_axis && b.has_principal_axis) {
    const double pa = mirrored ? -a.principal_angle_rad : a.principal_angle_rad;
    for (int k = 0; k < 4; ++k) angles.push_back(b.principal_angle_rad - pa + k * std::numbers::pi / 2);
  }
  return angles;
}

double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double point_quad_distance(const Point2& p, const std::array<Point2, 4>& q) {
  bool pos = false;
  bool neg = false;
  double best = kInf;
  for (size_t i = 0; i < 4; ++i) {
    const Point2& a = q[i];
    const Point2& b = q[(i + 1) % 4];
    const double cr = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
    pos = pos || cr > 0;
    neg = neg || cr < 0;
    best = std::min(best, point_segment_distance(p, a, b));
  }
  return (pos && neg) ? best : 0.0;  // inside (either orientation): distance 0
}

// Kuhn's augmenting path for one left vertex.
bool augment(size_t u, const std::vector<std::vector<size_t>>& adj, std::vector<int>& match_right,
             std::vector<char>& seen) {
  for (size_t v : adj[u]) {
    if (seen[v] != 0) continue;
    seen[v] = 1;
    if (match_right[v] < 0 || augment(static_cast<size_t>(match_right[v]), adj, match_right, seen)) {
      match_right[v] = static_cast<int>(u);
      return true;
    }
  }
  return false;
}

bool perfect_matching(const std::vector<std::vector<size_t>>& adj, size_t right_count) {
  std::vector<int> match_right(right_count, -1);
  for (size_t u = 0; u < adj.size(); ++u) {
    std::vector<char> seen(right_count, 0);
    if (!augment(u, adj, match_right, seen)) return false;
  }
  return true;
}

size_t find_root(std::vector<size_t>& parent, size_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];  // path halving
    x = parent[x];
  }
  return x;
}

}  // namespace

double RoomShape::wall_distance_m(const Point2& p) const {
  if (distance_px.empty()) return kInf;
  const double c = std::round((p.x() - patch_origin_m.x()) / resolution_m_per_px);
  const double r = std::round((patch_origin_m.y() - p.y()) / resolution_m_per_px);
  if (c < 0 || r < 0 || c >= distance_px.cols || r >= distance_px.rows) return kInf;
  return static_cast<double>(distance_px.at<float>(static_cast<int>(r), static_cast<int>(c))) *
         resolution_m_per_px;
}

RoomShape make_room_shape(int room_index, const std::vector<CellSpan>& spans, const cv::Mat& free,
                          const OccupancyGrid& grid, double tolerance_m) {
  RoomShape s;
  s.room_index = room_index;
  const double res = grid.resolution_m_per_px();
  std::vector<Point2> cells_walls;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
  double n = 0;
  for (const CellSpan& span : spans) {
    const auto* row = free.ptr<uint8_t>(span.row);
    for (int c = span.col_begin; c < span.col_end; ++c) {
      if (row[c] == 0) continue;
      const Point2 p = grid.cell_center(c, span.row);
      sum += p;
      sum2 += p * p.transpose();
      n += 1;
      if (is_wall(free, c, span.row)) cells_walls.push_back(p);
    }
  }
  if (n == 0) return s;
  s.area_m2 = n * res * res;
  s.centroid_m = sum / n;
  set_principal_axis(s, sum2 / n - s.centroid_m * s.centroid_m.transpose());
  s.walls_m.reserve(cells_walls.size());
  for (const Point2& p : cells_walls) s.walls_m.push_back(p - s.centroid_m);
  build_distance_patch(s, res, tolerance_m);
  return s;
}

std::vector<Orthogonal2> congruences(const RoomShape& a, const RoomShape& b, const AmbiguityConfig& config) {
  std::vector<Orthogonal2> out;
  if (a.walls_m.empty() || b.walls_m.empty()) return out;
  const double tol = config.geometry_tolerance_m;
  // A shape within Hausdorff distance tol of another differs in area by at most about
  // tol x perimeter (plus a cell of rasterisation): a cheap filter before the wall test.
  const double perimeter_m =
      std::max({a.walls_m.size() * a.resolution_m_per_px, b.walls_m.size() * b.resolution_m_per_px,
                4.0 * std::sqrt(std::max(a.area_m2, b.area_m2))});
  if (std::abs(a.area_m2 - b.area_m2) > (tol + a.resolution_m_per_px) * perimeter_m) return out;
  Orthogonal2 mirror;
  mirror << 1, 0, 0, -1;
  for (const bool mirrored : {false, true}) {
    if (mirrored && !config.allow_mirror) continue;
    for (const double angle : candidate_angles(a, b, mirrored)) {
      const Orthogonal2 t = mirrored ? Orthogonal2(rotation(angle) * mirror) : rotation(angle);
      const bool seen =
          std::any_of(out.begin(), out.end(), [&](const Orthogonal2& u) { return (u - t).norm() < 1e-2; });
      if (seen) continue;
      if (directed_distance(a.walls_m, t, b, tol) > tol) continue;
      if (directed_distance(b.walls_m, t.transpose(), a, tol) > tol) continue;
      out.push_back(t);
    }
  }
  return out;
}

double hausdorff_distance(const std::array<Point2, 4>& p, const std::array<Point2, 4>& q) {
  // The distance to a convex set is a convex function, so its maximum over a convex
  // polygon is attained at a vertex.
  double worst = 0.0;
  for (const Point2& v : p) worst = std::max(worst, point_quad_distance(v, q));
  for (const Point2& v : q) worst = std::max(worst, point_quad_distance(v, p));
  return worst;
}

bool layouts_match(const std::vector<PlacedObject>& a, const std::vector<PlacedObject>& b,
                   const Orthogonal2& t, double tolerance_m) {
  if (a.size() != b.size()) return false;
  std::map<std::string, std::pair<std::vector<size_t>, std::vector<size_t>>> by_class;
  for (size_t i = 0; i < a.size(); ++i) by_class[a[i].class_name].first.push_back(i);
  for (size_t j = 0; j < b.size(); ++j) by_class[b[j].class_name].second.push_back(j);
  for (const auto& [name, lists] : by_class) {
    const auto& [left, right] = lists;
    if (left.size() != right.size()) return false;
    std::vector<std::vector<size_t>> adj(left.size());
    for (size_t i = 0; i < left.size(); ++i) {
      std::array<Point2, 4> moved;
      for (size_t k = 0; k < 4; ++k) moved[k] = t * a[left[i]].corners[k];
      for (size_t j = 0; j < right.size(); ++j) {
        if (hausdorff_distance(moved, b[right[j]].corners) <= tolerance_m) adj[i].push_back(j);
      }
      if (adj[i].empty()) return false;
    }
    if (!perfect_matching(adj, right.size())) return false;
  }
  return true;
}

std::vector<std::vector<int>> ambiguous_groups(const std::vector<RoomContent>& rooms,
                                               const AmbiguityConfig& config) {
  struct Member {
    size_t room;
    Orthogonal2 from_rep;  // member ~ from_rep * representative
  };
  struct Cluster {
    std::vector<Member> members;
    std::vector<Orthogonal2> symmetries;  // of the representative (members[0])
  };
  std::vector<Cluster> clusters;
  for (size_t r = 0; r < rooms.size(); ++r) {
    const RoomShape& shape = rooms[r].shape;
    if (shape.walls_m.empty() || shape.area_m2 < config.min_room_area_m2) continue;
    bool placed = false;
    for (Cluster& c : clusters) {
      const auto ts = congruences(rooms[c.members[0].room].shape, shape, config);
      if (ts.empty()) continue;
      c.members.push_back({r, ts.front()});
      placed = true;
      break;
    }
    if (!placed) clusters.push_back({{{r, Orthogonal2::Identity()}}, congruences(shape, shape, config)});
  }
  std::vector<size_t> parent(rooms.size());
  std::iota(parent.begin(), parent.end(), size_t{0});
  for (const Cluster& c : clusters) {
    for (size_t i = 0; i < c.members.size(); ++i) {
      for (size_t j = i + 1; j < c.members.size(); ++j) {
        const RoomContent& ri = rooms[c.members[i].room];
        const RoomContent& rj = rooms[c.members[j].room];
        for (const Orthogonal2& s : c.symmetries) {
          // member i -> representative -> (its symmetry) -> member j
          const Orthogonal2 u = c.members[j].from_rep * s * c.members[i].from_rep.transpose();
          if (!layouts_match(ri.objects, rj.objects, u, config.semantic_tolerance_m)) continue;
          // Congruence within tolerance is not transitive: confirm the pair directly.
          const double tol = config.geometry_tolerance_m;
          if (directed_distance(ri.shape.walls_m, u, rj.shape, tol) > tol ||
              directed_distance(rj.shape.walls_m, u.transpose(), ri.shape, tol) > tol) {
            continue;
          }
          parent[find_root(parent, c.members[i].room)] = find_root(parent, c.members[j].room);
          break;
        }
      }
    }
  }
  std::map<size_t, std::vector<int>> groups;
  for (size_t r = 0; r < rooms.size(); ++r) groups[find_root(parent, r)].push_back(static_cast<int>(r));
  std::vector<std::vector<int>> out;
  for (auto& [root, members] : groups) {
    if (members.size() >= 2) out.push_back(std::move(members));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace floorcue
