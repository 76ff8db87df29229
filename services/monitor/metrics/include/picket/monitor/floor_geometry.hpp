// the monitor's named footprints (a body's name and kind with its shape) and the floor map; the
// geometry itself is picket/scenario/footprint.hpp's, shared with the loader and the world
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "picket/monitor/truth_frame.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::monitor {

enum class FootprintShape { kBox, kCircle };

// one body's footprint on the floor: an oriented rectangle or a circle
struct Footprint {
  std::string name;                         // body name
  BodyKind kind{BodyKind::kObstacle};       // obstacle or wall (robots are circles made on the fly)
  FootprintShape shape{FootprintShape::kBox};  // box or circle
  double x_m{0.0};                          // centre x
  double y_m{0.0};                          // centre y
  double yaw_rad{0.0};                      // box orientation
  double half_x_m{0.5};                     // box half extent along its own x
  double half_y_m{0.5};                     // box half extent along its own y
  double radius_m{0.5};                     // circle radius
};

// Distance from point (x, y) to the footprint's outline; 0 when the point is inside it.
double distance_to_footprint(const Footprint& footprint, double x_m, double y_m);

// Distance along the ray from (x, y) in direction `heading_rad` to the footprint's outline, if it
// is met within `max_range_m`; 0 when the origin is inside it.
std::optional<double> ray_distance(const Footprint& footprint, double x_m, double y_m, double heading_rad,
                                   double max_range_m);

// the floor as the monitor knows it from the scenario file
struct FloorMap {
  double size_x_m{0.0};                 // arena extent x
  double size_y_m{0.0};                 // arena extent y
  double wall_thickness_m{0.0};         // boundary wall thickness (walls lie inside the rectangle)
  std::vector<Footprint> static_bodies; // the four walls, then every static obstacle
  std::vector<Footprint> moving_bodies; // moving obstacles at their start pose (truth moves them)
  std::vector<std::string> intruders;   // intruder names, scenario order
};

// The four boundary walls (wall_south, wall_north, wall_west, wall_east): scenario::arena_walls,
// the walls the world builds.
std::vector<Footprint> wall_footprints(const scenario::Arena& arena);

// Walls, static and moving obstacles and intruder names of a scenario.
FloorMap make_floor_map(const scenario::Scenario& scenario);

}  // namespace picket::monitor
