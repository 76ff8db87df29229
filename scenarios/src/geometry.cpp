// exact footprint tests; small enough that O(n^2) over a scenario's bodies is instant
#include "geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

}  // namespace picket::scenario
