#include "picket/monitor/floor_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace picket::monitor {
namespace {

// (x, y) in the box's own frame
struct Local {
  double x;
  double y;
};

Local to_local(const Footprint& f, double x_m, double y_m) {
  const double dx = x_m - f.x_m;
  const double dy = y_m - f.y_m;
  const double c = std::cos(f.yaw_rad);
  const double s = std::sin(f.yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

Footprint box(std::string name, BodyKind kind, double x_m, double y_m, double yaw_rad, double size_x_m,
              double size_y_m) {
  Footprint f;
  f.name = std::move(name);
  f.kind = kind;
  f.shape = FootprintShape::kBox;
  f.x_m = x_m;
  f.y_m = y_m;
  f.yaw_rad = yaw_rad;
  f.half_x_m = 0.5 * size_x_m;
  f.half_y_m = 0.5 * size_y_m;
  return f;
}

Footprint obstacle_footprint(const scenario::Obstacle& o) {
  if (o.shape == scenario::Shape::kCylinder) {
    Footprint f;
    f.name = o.name;
    f.kind = BodyKind::kObstacle;
    f.shape = FootprintShape::kCircle;
    f.x_m = o.pose.x_m;
    f.y_m = o.pose.y_m;
    f.radius_m = o.radius_m;
    return f;
  }
  return box(o.name, BodyKind::kObstacle, o.pose.x_m, o.pose.y_m, o.pose.yaw_rad, o.size_x_m, o.size_y_m);
}

}  // namespace

double distance_to_footprint(const Footprint& f, double x_m, double y_m) {
  if (f.shape == FootprintShape::kCircle) {
    return std::max(std::hypot(x_m - f.x_m, y_m - f.y_m) - f.radius_m, 0.0);
  }
  const Local p = to_local(f, x_m, y_m);
  const double qx = std::max(std::abs(p.x) - f.half_x_m, 0.0);
  const double qy = std::max(std::abs(p.y) - f.half_y_m, 0.0);
  return std::hypot(qx, qy);
}

std::optional<double> ray_distance(const Footprint& f, double x_m, double y_m, double heading_rad,
                                   double max_range_m) {
  const double dx = std::cos(heading_rad);
  const double dy = std::sin(heading_rad);
  double hit = std::numeric_limits<double>::infinity();
  if (f.shape == FootprintShape::kCircle) {
    const double mx = x_m - f.x_m;
    const double my = y_m - f.y_m;
    const double c = mx * mx + my * my - f.radius_m * f.radius_m;
    if (c <= 0.0) return 0.0;
    const double b = mx * dx + my * dy;
    const double disc = b * b - c;
    if (b > 0.0 || disc < 0.0) return std::nullopt;
    hit = -b - std::sqrt(disc);
  } else {
    const Local o = to_local(f, x_m, y_m);
    if (std::abs(o.x) <= f.half_x_m && std::abs(o.y) <= f.half_y_m) return 0.0;
    // the ray's direction in the box frame, then the slab test on both axes
    const double c = std::cos(f.yaw_rad);
    const double s = std::sin(f.yaw_rad);
    const double ldx = c * dx + s * dy;
    const double ldy = -s * dx + c * dy;
    double t_near = -std::numeric_limits<double>::infinity();
    double t_far = std::numeric_limits<double>::infinity();
    const double origin[2] = {o.x, o.y};
    const double dir[2] = {ldx, ldy};
    const double half[2] = {f.half_x_m, f.half_y_m};
    for (int axis = 0; axis < 2; ++axis) {
      if (std::abs(dir[axis]) < 1e-12) {
        if (std::abs(origin[axis]) > half[axis]) return std::nullopt;
        continue;
      }
      const double t1 = (-half[axis] - origin[axis]) / dir[axis];
      const double t2 = (half[axis] - origin[axis]) / dir[axis];
      t_near = std::max(t_near, std::min(t1, t2));
      t_far = std::min(t_far, std::max(t1, t2));
    }
    if (t_far < t_near || t_near < 0.0) return std::nullopt;
    hit = t_near;
  }
  if (hit > max_range_m) return std::nullopt;
  return hit;
}

std::vector<Footprint> wall_footprints(const scenario::Arena& a) {
  const double t = a.wall_thickness_m;
  return {
      box("wall_south", BodyKind::kWall, 0.5 * a.size_x_m, 0.5 * t, 0.0, a.size_x_m, t),
      box("wall_north", BodyKind::kWall, 0.5 * a.size_x_m, a.size_y_m - 0.5 * t, 0.0, a.size_x_m, t),
      box("wall_west", BodyKind::kWall, 0.5 * t, 0.5 * a.size_y_m, 0.0, t, a.size_y_m),
      box("wall_east", BodyKind::kWall, a.size_x_m - 0.5 * t, 0.5 * a.size_y_m, 0.0, t, a.size_y_m),
  };
}

FloorMap make_floor_map(const scenario::Scenario& sc) {
  FloorMap map;
  map.size_x_m = sc.arena.size_x_m;
  map.size_y_m = sc.arena.size_y_m;
  map.wall_thickness_m = sc.arena.wall_thickness_m;
  map.static_bodies = wall_footprints(sc.arena);
  for (const auto& o : sc.obstacles) {
    (o.waypoints.empty() ? map.static_bodies : map.moving_bodies).push_back(obstacle_footprint(o));
  }
  for (const auto& i : sc.intruders) map.intruders.push_back(i.name);
  return map;
}

}  // namespace picket::monitor
