// the floor geometry: exact footprint tests, walls, distances, rays and the hash grid
#include "picket/scenario/footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace picket::scenario {
namespace {

using Corners = std::array<Vec2, 4>;

Vec2 minus(Vec2 a, Vec2 b) { return {a.x_m - b.x_m, a.y_m - b.y_m}; }
double dot(Vec2 a, Vec2 b) { return a.x_m * b.x_m + a.y_m * b.y_m; }
double length(Vec2 a) { return std::hypot(a.x_m, a.y_m); }

// the box's own x and y axes in the world frame
std::array<Vec2, 2> axes_of(const Footprint& box) {
  const double c = std::cos(box.yaw_rad);
  const double s = std::sin(box.yaw_rad);
  return {Vec2{c, s}, Vec2{-s, c}};
}

Corners corners_of(const Footprint& box) {
  const auto [ax, ay] = axes_of(box);
  Corners out;
  const std::array<double, 4> sx{1.0, -1.0, -1.0, 1.0};
  const std::array<double, 4> sy{1.0, 1.0, -1.0, -1.0};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = Vec2{box.centre.x_m + sx[i] * box.half_x_m * ax.x_m + sy[i] * box.half_y_m * ay.x_m,
                  box.centre.y_m + sx[i] * box.half_x_m * ax.y_m + sy[i] * box.half_y_m * ay.y_m};
  }
  return out;
}

// the point in the box's own frame
Vec2 to_box_frame(const Footprint& box, Vec2 point) {
  const auto [ax, ay] = axes_of(box);
  const Vec2 offset = minus(point, box.centre);
  return {dot(offset, ax), dot(offset, ay)};
}

// signed distance from a point to a box: positive outside, minus the depth inside
double point_box_signed_distance(const Footprint& box, Vec2 point) {
  const Vec2 local = to_box_frame(box, point);
  const double dx = std::abs(local.x_m) - box.half_x_m;
  const double dy = std::abs(local.y_m) - box.half_y_m;
  if (dx <= 0.0 && dy <= 0.0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

double point_segment_distance(Vec2 point, Vec2 a, Vec2 b) {
  const Vec2 ab = minus(b, a);
  const double denominator = dot(ab, ab);
  const double t = denominator > 0.0 ? std::clamp(dot(minus(point, a), ab) / denominator, 0.0, 1.0) : 0.0;
  return length(Vec2{point.x_m - (a.x_m + t * ab.x_m), point.y_m - (a.y_m + t * ab.y_m)});
}

double box_box_separation(const Footprint& a, const Footprint& b) {
  const Corners ca = corners_of(a);
  const Corners cb = corners_of(b);
  const auto axes_a = axes_of(a);
  const auto axes_b = axes_of(b);
  // separating axis theorem: two convex rectangles are apart iff some face normal separates them
  double smallest_overlap = std::numeric_limits<double>::infinity();
  bool separated = false;
  for (const Vec2 axis : {axes_a[0], axes_a[1], axes_b[0], axes_b[1]}) {
    double min_a = std::numeric_limits<double>::infinity();
    double max_a = -min_a;
    double min_b = min_a;
    double max_b = -min_a;
    for (const Vec2 corner : ca) {
      min_a = std::min(min_a, dot(corner, axis));
      max_a = std::max(max_a, dot(corner, axis));
    }
    for (const Vec2 corner : cb) {
      min_b = std::min(min_b, dot(corner, axis));
      max_b = std::max(max_b, dot(corner, axis));
    }
    const double overlap = std::min(max_a, max_b) - std::max(min_a, min_b);
    if (overlap <= 0.0) separated = true;
    smallest_overlap = std::min(smallest_overlap, overlap);
  }
  if (!separated) return -smallest_overlap;
  // apart: the closest pair is a corner of one against an edge of the other
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    for (const Vec2 corner : cb) distance = std::min(distance, point_segment_distance(corner, ca[i], ca[j]));
    for (const Vec2 corner : ca) distance = std::min(distance, point_segment_distance(corner, cb[i], cb[j]));
  }
  return distance;
}

}  // namespace

Footprint Footprint::circle(Vec2 centre, double radius_m) {
  Footprint out;
  out.kind = Kind::kCircle;
  out.centre = centre;
  out.radius_m = radius_m;
  return out;
}

Footprint Footprint::box(const Pose2& pose, double size_x_m, double size_y_m) {
  Footprint out;
  out.kind = Kind::kBox;
  out.centre = Vec2{pose.x_m, pose.y_m};
  out.yaw_rad = pose.yaw_rad;
  out.half_x_m = size_x_m / 2.0;
  out.half_y_m = size_y_m / 2.0;
  return out;
}

double Footprint::bounding_radius_m() const {
  return kind == Kind::kCircle ? radius_m : std::hypot(half_x_m, half_y_m);
}

Footprint footprint_of(const Obstacle& obstacle) {
  if (obstacle.shape == Shape::kCylinder) {
    return Footprint::circle(Vec2{obstacle.pose.x_m, obstacle.pose.y_m}, obstacle.radius_m);
  }
  return Footprint::box(obstacle.pose, obstacle.size_x_m, obstacle.size_y_m);
}

double separation_m(const Footprint& a, const Footprint& b) {
  using Kind = Footprint::Kind;
  if (a.kind == Kind::kCircle && b.kind == Kind::kCircle) {
    return length(minus(a.centre, b.centre)) - a.radius_m - b.radius_m;
  }
  if (a.kind == Kind::kBox && b.kind == Kind::kCircle) {
    return point_box_signed_distance(a, b.centre) - b.radius_m;
  }
  if (a.kind == Kind::kCircle && b.kind == Kind::kBox) {
    return point_box_signed_distance(b, a.centre) - a.radius_m;
  }
  return box_box_separation(a, b);
}

bool overlaps(const Footprint& a, const Footprint& b) { return separation_m(a, b) < -kTouchTolerance_m; }

bool inside_rectangle(const Footprint& footprint, Vec2 lower, Vec2 upper) {
  const auto inside = [&](Vec2 point, double margin) {
    return point.x_m - margin >= lower.x_m - kTouchTolerance_m && point.x_m + margin <= upper.x_m + kTouchTolerance_m &&
           point.y_m - margin >= lower.y_m - kTouchTolerance_m && point.y_m + margin <= upper.y_m + kTouchTolerance_m;
  };
  if (footprint.kind == Footprint::Kind::kCircle) return inside(footprint.centre, footprint.radius_m);
  const Corners corners = corners_of(footprint);
  return std::all_of(corners.begin(), corners.end(), [&](Vec2 corner) { return inside(corner, 0.0); });
}

std::array<Wall, 4> arena_walls(const Arena& arena) {
  const double t = arena.wall_thickness_m;
  const double sx = arena.size_x_m;
  const double sy = arena.size_y_m;
  return {{
      {"wall_south", Footprint::box(Pose2{0.5 * sx, 0.5 * t, 0.0}, sx, t)},
      {"wall_north", Footprint::box(Pose2{0.5 * sx, sy - 0.5 * t, 0.0}, sx, t)},
      {"wall_west", Footprint::box(Pose2{0.5 * t, 0.5 * sy, 0.0}, t, sy - 2.0 * t)},
      {"wall_east", Footprint::box(Pose2{sx - 0.5 * t, 0.5 * sy, 0.0}, t, sy - 2.0 * t)},
  }};
}

Rect inner_area(const Arena& arena) {
  const double t = arena.wall_thickness_m;
  return Rect{Vec2{t, t}, Vec2{arena.size_x_m - t, arena.size_y_m - t}};
}

bool contains(const Rect& rect, Vec2 point) {
  return point.x_m >= rect.lower.x_m && point.x_m <= rect.upper.x_m && point.y_m >= rect.lower.y_m &&
         point.y_m <= rect.upper.y_m;
}

double wrap_angle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

double distance_to(const Footprint& footprint, Vec2 point) {
  if (footprint.kind == Footprint::Kind::kCircle) {
    return std::max(length(minus(point, footprint.centre)) - footprint.radius_m, 0.0);
  }
  return std::max(point_box_signed_distance(footprint, point), 0.0);
}

std::optional<double> ray_distance(const Footprint& footprint, Vec2 origin, double heading_rad, double max_range_m) {
  const Vec2 direction{std::cos(heading_rad), std::sin(heading_rad)};
  double hit = std::numeric_limits<double>::infinity();
  if (footprint.kind == Footprint::Kind::kCircle) {
    const Vec2 m = minus(origin, footprint.centre);
    const double c = dot(m, m) - footprint.radius_m * footprint.radius_m;
    if (c <= 0.0) return 0.0;
    const double b = dot(m, direction);
    const double discriminant = b * b - c;
    if (b > 0.0 || discriminant < 0.0) return std::nullopt;
    hit = -b - std::sqrt(discriminant);
  } else {
    const Vec2 local = to_box_frame(footprint, origin);
    if (std::abs(local.x_m) <= footprint.half_x_m && std::abs(local.y_m) <= footprint.half_y_m) return 0.0;
    // the ray's direction in the box frame, then the slab test on both axes
    const auto [ax, ay] = axes_of(footprint);
    const std::array<double, 2> start{local.x_m, local.y_m};
    const std::array<double, 2> step{dot(direction, ax), dot(direction, ay)};
    const std::array<double, 2> half{footprint.half_x_m, footprint.half_y_m};
    double t_near = -std::numeric_limits<double>::infinity();
    double t_far = std::numeric_limits<double>::infinity();
    for (std::size_t axis = 0; axis < 2; ++axis) {
      // a ray parallel to a slab misses unless it runs inside it
      if (std::abs(step[axis]) < 1e-12) {
        if (std::abs(start[axis]) > half[axis]) return std::nullopt;
        continue;
      }
      const double t1 = (-half[axis] - start[axis]) / step[axis];
      const double t2 = (half[axis] - start[axis]) / step[axis];
      t_near = std::max(t_near, std::min(t1, t2));
      t_far = std::min(t_far, std::max(t1, t2));
    }
    if (t_far < t_near || t_near < 0.0) return std::nullopt;
    hit = t_near;
  }
  if (hit > max_range_m) return std::nullopt;
  return hit;
}

FootprintGrid::FootprintGrid(double cell_m) : cell_m_(cell_m > 0.0 && std::isfinite(cell_m) ? cell_m : 1.0) {}

double FootprintGrid::cell_for(const std::vector<Footprint>& footprints, double margin_m) {
  constexpr double kSmallestCell_m = 0.1;
  if (footprints.empty()) return 1.0;
  std::vector<double> radii;
  radii.reserve(footprints.size());
  for (const Footprint& footprint : footprints) radii.push_back(footprint.bounding_radius_m());
  const auto middle = radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 2);
  std::nth_element(radii.begin(), middle, radii.end());
  const double cell = 2.0 * *middle + std::max(margin_m, 0.0);
  return std::isfinite(cell) ? std::max(cell, kSmallestCell_m) : 1.0;
}

long long FootprintGrid::key_of(long long x, long long y) {
  // cells are within +-2^31 of the origin for any arena the loader accepts
  return (x << 32) ^ (y & 0xffffffffLL);
}

FootprintGrid::CellRange FootprintGrid::cells_of(const Footprint& footprint, double margin_m) const {
  const double reach = footprint.bounding_radius_m() + margin_m;
  const auto cell = [&](double v) { return static_cast<long long>(std::floor(v / cell_m_)); };
  return {cell(footprint.centre.x_m - reach), cell(footprint.centre.y_m - reach), cell(footprint.centre.x_m + reach),
          cell(footprint.centre.y_m + reach)};
}

void FootprintGrid::insert(std::size_t index, const Footprint& footprint) {
  const CellRange range = cells_of(footprint, 0.0);
  const double count = static_cast<double>(range.x1 - range.x0 + 1) * static_cast<double>(range.y1 - range.y0 + 1);
  if (count > static_cast<double>(kMaxCellsPerFootprint)) {
    oversized_.push_back(index);
    return;
  }
  for (long long x = range.x0; x <= range.x1; ++x) {
    for (long long y = range.y0; y <= range.y1; ++y) cells_[key_of(x, y)].push_back(index);
  }
}

std::vector<std::size_t> FootprintGrid::near(const Footprint& footprint, double margin_m) const {
  std::vector<std::size_t> out = oversized_;
  const CellRange range = cells_of(footprint, margin_m);
  const double count = static_cast<double>(range.x1 - range.x0 + 1) * static_cast<double>(range.y1 - range.y0 + 1);
  if (count > static_cast<double>(cells_.size())) {
    // a query larger than the grid's content: every stored index
    for (const auto& [key, indices] : cells_) out.insert(out.end(), indices.begin(), indices.end());
  } else {
    for (long long x = range.x0; x <= range.x1; ++x) {
      for (long long y = range.y0; y <= range.y1; ++y) {
        if (const auto it = cells_.find(key_of(x, y)); it != cells_.end()) {
          out.insert(out.end(), it->second.begin(), it->second.end());
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace picket::scenario
