// the monitor's named footprints on top of the one floor geometry (picket/scenario/footprint.hpp):
// every distance, ray and wall comes from there, so the monitor measures the world the sim builds
#include "picket/monitor/floor_geometry.hpp"

#include <utility>

#include "picket/scenario/footprint.hpp"

namespace picket::monitor {
namespace {

// the shared geometry's footprint of a named body
scenario::Footprint shape_of(const Footprint& f) {
  if (f.shape == FootprintShape::kCircle) return scenario::Footprint::circle({f.x_m, f.y_m}, f.radius_m);
  return scenario::Footprint::box({f.x_m, f.y_m, f.yaw_rad}, 2.0 * f.half_x_m, 2.0 * f.half_y_m);
}

// a named body from the shared geometry's footprint
Footprint named(std::string name, BodyKind kind, const scenario::Footprint& shape) {
  Footprint f;
  f.name = std::move(name);
  f.kind = kind;
  f.shape = shape.kind == scenario::Footprint::Kind::kCircle ? FootprintShape::kCircle : FootprintShape::kBox;
  f.x_m = shape.centre.x_m;
  f.y_m = shape.centre.y_m;
  f.yaw_rad = shape.yaw_rad;
  f.half_x_m = shape.half_x_m;
  f.half_y_m = shape.half_y_m;
  f.radius_m = shape.radius_m;
  return f;
}

}  // namespace

double distance_to_footprint(const Footprint& f, double x_m, double y_m) {
  return scenario::distance_to(shape_of(f), {x_m, y_m});
}

std::optional<double> ray_distance(const Footprint& f, double x_m, double y_m, double heading_rad,
                                   double max_range_m) {
  return scenario::ray_distance(shape_of(f), {x_m, y_m}, heading_rad, max_range_m);
}

std::vector<Footprint> wall_footprints(const scenario::Arena& arena) {
  std::vector<Footprint> out;
  for (const scenario::Wall& wall : scenario::arena_walls(arena)) {
    out.push_back(named(std::string(wall.name), BodyKind::kWall, wall.footprint));
  }
  return out;
}

FloorMap make_floor_map(const scenario::Scenario& sc) {
  FloorMap map;
  map.size_x_m = sc.arena.size_x_m;
  map.size_y_m = sc.arena.size_y_m;
  map.wall_thickness_m = sc.arena.wall_thickness_m;
  map.static_bodies = wall_footprints(sc.arena);
  for (const auto& o : sc.obstacles) {
    (o.waypoints.empty() ? map.static_bodies : map.moving_bodies)
        .push_back(named(o.name, BodyKind::kObstacle, scenario::footprint_of(o)));
  }
  for (const auto& i : sc.intruders) map.intruders.push_back(i.name);
  return map;
}

}  // namespace picket::monitor
