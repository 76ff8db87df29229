// load_scenario / parse_scenario: read every section strictly, then check the world as a whole
// (unique names and ids, bodies inside the walls, no overlaps), then place the seeded clutter
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <tuple>

#include "clutter.hpp"
#include "geometry.hpp"
#include "picket/scenario/scenario.hpp"
#include "yaml_reader.hpp"

namespace picket::scenario {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// a field of view must be a proper cone
constexpr double kMaxFieldOfView_deg = 180.0;
// a sonar cone or an incidence limit beyond a right angle means nothing
constexpr double kRightAngle_deg = 90.0;
// lighting bounds (scenario.hpp)
constexpr double kMaxAmbient = 2.0;
constexpr double kMaxDirectionalIntensity = 4.0;
// beyond these a file is surely wrong (and rendering or placement would take forever)
constexpr std::int64_t kMaxImageSide_px = 4096;
constexpr std::int64_t kMaxRaysPerCone = 1000;
constexpr std::int64_t kMaxClutterCount = 10000;
constexpr std::int64_t kMaxRobotId = std::numeric_limits<std::uint32_t>::max();

// a body that occupies floor, remembered with where the file put it, for the whole-world checks
struct Body {
  std::string key;    // key of its pose ("robots[1].start")
  int line{0};        // line of its pose
  std::string label;  // how a message names it ("robot 2")
  Footprint footprint;
};

// a waypoint that must leave room for its body inside the walls
struct WaypointCheck {
  std::string key;
  int line{0};
  Vec2 point;
  double margin_m{0.0};
};

// a body name, remembered for the uniqueness check
struct NameUse {
  std::string name;
  std::string key;
  int line{0};
};

// everything the whole-world checks need beyond the Scenario itself
struct Notes {
  std::vector<Body> bodies;
  std::vector<WaypointCheck> waypoints;
  std::vector<NameUse> names;
  std::vector<NameUse> robot_ids;  // the id as text, for the uniqueness check
  std::optional<Value> clutter;    // the clutter section, when the file has one
  std::optional<Value> arena;      // the arena section, when the file has one
};

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string format_point(Vec2 point) {
  return "(" + format_number(point.x_m) + ", " + format_number(point.y_m) + ")";
}

// the floor inside the boundary walls
Vec2 inner_lower(const Arena& arena) { return {arena.wall_thickness_m, arena.wall_thickness_m}; }
Vec2 inner_upper(const Arena& arena) {
  return {arena.size_x_m - arena.wall_thickness_m, arena.size_y_m - arena.wall_thickness_m};
}
std::string describe_inner_area(const Arena& arena) {
  const Vec2 lower = inner_lower(arena);
  const Vec2 upper = inner_upper(arena);
  return "[" + format_number(lower.x_m) + ", " + format_number(upper.x_m) + "] x [" + format_number(lower.y_m) +
         ", " + format_number(upper.y_m) + "]";
}

// [x, y] sizes, both > 0
std::pair<double, double> read_size(const Value& value) {
  if (!value.node().IsSequence() || value.node().size() != 2) value.expected("a list of 2 numbers");
  const std::vector<Value> parts = value.items();
  return {parts[0].number_above(0.0), parts[1].number_above(0.0)};
}

std::vector<Vec2> read_points(const Value& value) {
  std::vector<Vec2> out;
  const std::vector<Value> items = value.items();
  if (items.empty()) value.expected("a non-empty list of points");
  for (const Value& item : items) out.push_back(item.point());
  return out;
}

// a name that can be part of a topic name (intruder/<name>/wheels)
std::string read_body_name(const Value& value) {
  const std::string name = value.text();
  const bool valid = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
  if (!valid) value.expected("a name of letters, digits and '_'");
  return name;
}

Arena parse_arena(const Value& value) {
  const Map fields = value.map({"size", "wall_height_m", "wall_thickness_m", "wall_color", "floor_color"});
  Arena arena;
  if (const auto size = fields.get("size")) std::tie(arena.size_x_m, arena.size_y_m) = read_size(*size);
  if (const auto v = fields.get("wall_height_m")) arena.wall_height_m = v->number_above(0.0);
  if (const auto v = fields.get("wall_thickness_m")) arena.wall_thickness_m = v->number_above(0.0);
  if (const auto v = fields.get("wall_color")) arena.wall_color = v->color();
  if (const auto v = fields.get("floor_color")) arena.floor_color = v->color();
  if (2.0 * arena.wall_thickness_m >= std::min(arena.size_x_m, arena.size_y_m)) {
    const Value where = fields.get("wall_thickness_m").value_or(fields.get("size").value_or(value));
    where.fail("walls " + format_number(arena.wall_thickness_m) + " m thick leave no floor in an arena of " +
               format_number(arena.size_x_m) + " x " + format_number(arena.size_y_m) + " m");
  }
  return arena;
}

Obstacle parse_obstacle(const Value& value, std::size_t index, Notes& notes) {
  const Map fields = value.map(
      {"name", "shape", "pose", "size", "radius_m", "height_m", "color", "waypoints", "loop", "speed_m_s"});
  Obstacle obstacle;
  if (const auto shape = fields.get("shape")) {
    const std::string text = shape->node().IsScalar() ? shape->node().Scalar() : "";
    if (text == "box") {
      obstacle.shape = Shape::kBox;
    } else if (text == "cylinder") {
      obstacle.shape = Shape::kCylinder;
    } else {
      shape->expected("box or cylinder");
    }
  }
  const bool is_box = obstacle.shape == Shape::kBox;
  obstacle.name = "obstacle_" + std::to_string(index);
  int name_line = value.line();
  std::string name_key = value.key();
  if (const auto name = fields.get("name")) {
    obstacle.name = read_body_name(*name);
    name_line = name->line();
    name_key = name->key();
  }
  const Value pose = fields.require("pose");
  obstacle.pose = pose.pose();
  if (const auto size = fields.get("size")) {
    if (!is_box) size->fail("only a box has a size; a cylinder has radius_m");
    std::tie(obstacle.size_x_m, obstacle.size_y_m) = read_size(*size);
  }
  if (const auto radius = fields.get("radius_m")) {
    if (is_box) radius->fail("only a cylinder has a radius; a box has size: [x, y]");
    obstacle.radius_m = radius->number_above(0.0);
  }
  if (const auto v = fields.get("height_m")) obstacle.height_m = v->number_above(0.0);
  if (const auto v = fields.get("color")) obstacle.color = v->color();
  const Footprint footprint = footprint_of(obstacle);
  if (const auto waypoints = fields.get("waypoints")) {
    obstacle.waypoints = read_points(*waypoints);
    const std::vector<Value> items = waypoints->items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      notes.waypoints.push_back({items[i].key(), items[i].line(), obstacle.waypoints[i], footprint.bounding_radius_m()});
    }
  }
  for (const char* motion_key : {"loop", "speed_m_s"}) {
    if (const auto v = fields.get(motion_key); v && obstacle.waypoints.empty()) {
      v->fail("only used by a moving obstacle (one with waypoints)");
    }
  }
  if (const auto v = fields.get("loop")) obstacle.loop = v->boolean();
  if (const auto v = fields.get("speed_m_s")) obstacle.speed_m_s = v->number_above(0.0);

  notes.names.push_back({obstacle.name, name_key, name_line});
  notes.bodies.push_back({pose.key(), pose.line(), "obstacle '" + obstacle.name + "'", footprint});
  return obstacle;
}

RobotSpec parse_robot(const Value& value, Notes& notes) {
  const Map fields = value.map({"id", "start"});
  RobotSpec robot;
  const Value id = fields.require("id");
  robot.id = static_cast<std::uint32_t>(id.integer(1, kMaxRobotId));
  const Value start = fields.require("start");
  robot.start = start.pose();
  notes.robot_ids.push_back({std::to_string(robot.id), id.key(), id.line()});
  notes.bodies.push_back({start.key(), start.line(), "robot " + std::to_string(robot.id),
                          Footprint::circle({robot.start.x_m, robot.start.y_m}, kPioneerFootprintRadius_m)});
  return robot;
}

const char* kind_name(MotionKind kind) {
  switch (kind) {
    case MotionKind::kStill:
      return "still";
    case MotionKind::kStraight:
      return "straight";
    case MotionKind::kWaypoints:
      return "waypoints";
    case MotionKind::kWander:
      return "wander";
  }
  return "?";
}

IntruderMotion parse_motion(const Value& value, double waypoint_margin_m, Notes& notes) {
  const Map fields =
      value.map({"kind", "heading_deg", "speed_m_s", "start_time_s", "waypoints", "loop", "seed", "turn_period_s"});
  IntruderMotion motion;
  if (const auto kind = fields.get("kind")) {
    const std::string text = kind->node().IsScalar() ? kind->node().Scalar() : "";
    if (text == "still") {
      motion.kind = MotionKind::kStill;
    } else if (text == "straight") {
      motion.kind = MotionKind::kStraight;
    } else if (text == "waypoints") {
      motion.kind = MotionKind::kWaypoints;
    } else if (text == "wander") {
      motion.kind = MotionKind::kWander;
    } else {
      kind->expected("still, straight, waypoints or wander");
    }
  }
  // a key the chosen kind ignores is a mistake in the file, not something to drop silently
  struct Use {
    const char* key;
    std::vector<MotionKind> kinds;
  };
  const std::vector<Use> uses{
      {"heading_deg", {MotionKind::kStraight}},
      {"speed_m_s", {MotionKind::kStraight, MotionKind::kWaypoints, MotionKind::kWander}},
      {"start_time_s", {MotionKind::kStraight, MotionKind::kWaypoints, MotionKind::kWander}},
      {"waypoints", {MotionKind::kWaypoints}},
      {"loop", {MotionKind::kWaypoints}},
      {"seed", {MotionKind::kWander}},
      {"turn_period_s", {MotionKind::kWander}},
  };
  for (const Use& use : uses) {
    const auto v = fields.get(use.key);
    if (v && std::find(use.kinds.begin(), use.kinds.end(), motion.kind) == use.kinds.end()) {
      std::string kinds;
      for (const MotionKind k : use.kinds) kinds += (kinds.empty() ? "" : " or ") + std::string(kind_name(k));
      v->fail("only used when kind is " + kinds + " (kind here is " + kind_name(motion.kind) + ")");
    }
  }
  if (const auto v = fields.get("heading_deg")) motion.heading_rad = v->number() * kDegToRad;
  if (const auto v = fields.get("speed_m_s")) motion.speed_m_s = v->number_above(0.0);
  if (const auto v = fields.get("start_time_s")) motion.start_time_s = v->number_at_least(0.0);
  if (const auto v = fields.get("loop")) motion.loop = v->boolean();
  if (const auto v = fields.get("seed")) motion.seed = v->unsigned64();
  if (const auto v = fields.get("turn_period_s")) motion.turn_period_s = v->number_above(0.0);
  if (motion.kind == MotionKind::kWaypoints) {
    const Value waypoints = fields.require("waypoints");
    motion.waypoints = read_points(waypoints);
    const std::vector<Value> items = waypoints.items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      notes.waypoints.push_back({items[i].key(), items[i].line(), motion.waypoints[i], waypoint_margin_m});
    }
  }
  return motion;
}

Intruder parse_intruder(const Value& value, Notes& notes) {
  const Map fields = value.map({"name", "color", "start", "motion", "length_m", "width_m", "height_m"});
  Intruder intruder;
  const Value name = fields.require("name");
  intruder.name = read_body_name(name);
  if (const auto v = fields.get("color")) intruder.color = v->color();
  const Value start = fields.require("start");
  intruder.start = start.pose();
  if (const auto v = fields.get("length_m")) intruder.length_m = v->number_above(0.0);
  if (const auto v = fields.get("width_m")) intruder.width_m = v->number_above(0.0);
  if (const auto v = fields.get("height_m")) intruder.height_m = v->number_above(0.0);
  const Footprint footprint = Footprint::box(intruder.start, intruder.length_m, intruder.width_m);
  if (const auto v = fields.get("motion")) intruder.motion = parse_motion(*v, footprint.bounding_radius_m(), notes);

  notes.names.push_back({intruder.name, name.key(), name.line()});
  notes.bodies.push_back({start.key(), start.line(), "intruder '" + intruder.name + "'", footprint});
  return intruder;
}

Lighting parse_lighting(const Value& value) {
  const Map fields = value.map({"ambient", "directional_intensity", "directional_color", "direction_azimuth_deg",
                                "direction_elevation_deg"});
  Lighting lighting;
  if (const auto v = fields.get("ambient")) lighting.ambient = v->number_within(0.0, kMaxAmbient);
  if (const auto v = fields.get("directional_intensity")) {
    lighting.directional_intensity = v->number_within(0.0, kMaxDirectionalIntensity);
  }
  if (const auto v = fields.get("directional_color")) lighting.directional_color = v->color();
  if (const auto v = fields.get("direction_azimuth_deg")) lighting.direction_azimuth_deg = v->number();
  if (const auto v = fields.get("direction_elevation_deg")) {
    lighting.direction_elevation_deg = v->number_within(0.0, kRightAngle_deg);
  }
  return lighting;
}

SonarSettings parse_sonar(const Value& value) {
  const Map fields = value.map({"period_s", "max_range_m", "min_range_m", "cone_half_angle_deg", "rays_per_cone",
                                "max_incidence_deg", "noise", "noise_stddev_fraction", "seed"});
  SonarSettings sonar;
  if (const auto v = fields.get("period_s")) sonar.period_s = v->number_above(0.0);
  if (const auto v = fields.get("max_range_m")) sonar.max_range_m = v->number_above(0.0);
  if (const auto v = fields.get("min_range_m")) sonar.min_range_m = v->number_at_least(0.0);
  if (sonar.min_range_m >= sonar.max_range_m) {
    fields.get("min_range_m").value_or(fields.get("max_range_m").value_or(value))
        .fail("min_range_m " + format_number(sonar.min_range_m) + " must be below max_range_m " +
              format_number(sonar.max_range_m));
  }
  if (const auto v = fields.get("cone_half_angle_deg")) sonar.cone_half_angle_deg = v->number_between(0.0, kRightAngle_deg);
  if (const auto v = fields.get("rays_per_cone")) sonar.rays_per_cone = static_cast<int>(v->integer(1, kMaxRaysPerCone));
  if (const auto v = fields.get("max_incidence_deg")) sonar.max_incidence_deg = v->number_within(0.0, kRightAngle_deg);
  if (const auto v = fields.get("noise")) sonar.noise = v->boolean();
  if (const auto v = fields.get("noise_stddev_fraction")) sonar.noise_stddev_fraction = v->number_at_least(0.0);
  if (const auto v = fields.get("seed")) sonar.seed = v->unsigned64();
  return sonar;
}

CameraSettings parse_camera(const std::optional<Value>& value, double sonar_period_s) {
  CameraSettings camera;
  // the camera's period defaults to the sonar's, so one control period drives both
  camera.period_s = sonar_period_s;
  if (!value) return camera;
  const Map fields = value->map({"enabled", "width_px", "height_px", "hfov_deg", "vfov_deg", "period_s",
                                 "min_range_m", "max_range_m", "mount_height_m", "mount_forward_m", "depth_noise",
                                 "depth_noise_coeff", "color_noise", "color_noise_stddev", "seed"});
  if (const auto v = fields.get("enabled")) camera.enabled = v->boolean();
  if (const auto v = fields.get("width_px")) camera.width_px = static_cast<int>(v->integer(1, kMaxImageSide_px));
  if (const auto v = fields.get("height_px")) camera.height_px = static_cast<int>(v->integer(1, kMaxImageSide_px));
  if (const auto v = fields.get("hfov_deg")) camera.hfov_deg = v->number_between(0.0, kMaxFieldOfView_deg);
  if (const auto v = fields.get("vfov_deg")) camera.vfov_deg = v->number_between(0.0, kMaxFieldOfView_deg);
  if (const auto v = fields.get("period_s")) camera.period_s = v->number_above(0.0);
  if (const auto v = fields.get("min_range_m")) camera.min_range_m = v->number_at_least(0.0);
  if (const auto v = fields.get("max_range_m")) camera.max_range_m = v->number_above(0.0);
  if (camera.min_range_m >= camera.max_range_m) {
    fields.get("min_range_m").value_or(fields.get("max_range_m").value_or(*value))
        .fail("min_range_m " + format_number(camera.min_range_m) + " must be below max_range_m " +
              format_number(camera.max_range_m));
  }
  if (const auto v = fields.get("mount_height_m")) camera.mount_height_m = v->number_above(0.0);
  if (const auto v = fields.get("mount_forward_m")) camera.mount_forward_m = v->number();
  if (const auto v = fields.get("depth_noise")) camera.depth_noise = v->boolean();
  if (const auto v = fields.get("depth_noise_coeff")) camera.depth_noise_coeff = v->number_at_least(0.0);
  if (const auto v = fields.get("color_noise")) camera.color_noise = v->boolean();
  if (const auto v = fields.get("color_noise_stddev")) camera.color_noise_stddev = v->number_at_least(0.0);
  if (const auto v = fields.get("seed")) camera.seed = v->unsigned64();
  return camera;
}

PhysicsSettings parse_physics(const Value& value) {
  const Map fields = value.map({"step_s", "max_wheel_speed_rad_s", "wheel_max_torque_nm", "watchdog_s",
                                "friction_mu", "gravity_m_s2"});
  PhysicsSettings physics;
  if (const auto v = fields.get("step_s")) physics.step_s = v->number_above(0.0);
  if (const auto v = fields.get("max_wheel_speed_rad_s")) physics.max_wheel_speed_rad_s = v->number_above(0.0);
  if (const auto v = fields.get("wheel_max_torque_nm")) physics.wheel_max_torque_nm = v->number_above(0.0);
  if (const auto v = fields.get("watchdog_s")) physics.watchdog_s = v->number_above(0.0);
  if (const auto v = fields.get("friction_mu")) physics.friction_mu = v->number_at_least(0.0);
  if (const auto v = fields.get("gravity_m_s2")) physics.gravity_m_s2 = v->number_at_least(0.0);
  return physics;
}

ClutterSettings parse_clutter(const Value& value, const Arena& arena) {
  const Map fields = value.map(
      {"count", "seed", "region_min", "region_max", "min_size_m", "max_size_m", "height_m", "clearance_m"});
  ClutterSettings clutter;
  // an unnamed region is the whole floor inside the walls
  clutter.region_min = inner_lower(arena);
  clutter.region_max = inner_upper(arena);
  if (const auto v = fields.get("count")) clutter.count = static_cast<int>(v->integer(0, kMaxClutterCount));
  if (const auto v = fields.get("seed")) clutter.seed = v->unsigned64();
  if (const auto v = fields.get("region_min")) clutter.region_min = v->point();
  if (const auto v = fields.get("region_max")) clutter.region_max = v->point();
  if (const auto v = fields.get("min_size_m")) clutter.min_size_m = v->number_above(0.0);
  if (const auto v = fields.get("max_size_m")) clutter.max_size_m = v->number_above(0.0);
  if (const auto v = fields.get("height_m")) clutter.height_m = v->number_above(0.0);
  if (const auto v = fields.get("clearance_m")) clutter.clearance_m = v->number_at_least(0.0);
  if (clutter.max_size_m < clutter.min_size_m) {
    fields.get("max_size_m").value_or(fields.get("min_size_m").value_or(value))
        .fail("max_size_m " + format_number(clutter.max_size_m) + " is below min_size_m " +
              format_number(clutter.min_size_m));
  }
  const Value region_where = fields.get("region_max").value_or(fields.get("region_min").value_or(value));
  if (!(clutter.region_max.x_m > clutter.region_min.x_m && clutter.region_max.y_m > clutter.region_min.y_m)) {
    region_where.fail("region_max " + format_point(clutter.region_max) + " must be above and right of region_min " +
                      format_point(clutter.region_min));
  }
  const Footprint region = Footprint::box(
      Pose2{(clutter.region_min.x_m + clutter.region_max.x_m) / 2.0, (clutter.region_min.y_m + clutter.region_max.y_m) / 2.0, 0.0},
      clutter.region_max.x_m - clutter.region_min.x_m, clutter.region_max.y_m - clutter.region_min.y_m);
  if (!inside_rectangle(region, inner_lower(arena), inner_upper(arena))) {
    region_where.fail("region " + format_point(clutter.region_min) + " .. " + format_point(clutter.region_max) +
                      " reaches outside the arena's inner area " + describe_inner_area(arena));
  }
  return clutter;
}

// the checks that need the whole world: unique names and ids, inside the walls, no overlaps
void check_world(const Scenario& scenario, const Notes& notes) {
  const std::string& file = scenario.source_file;
  const auto check_unique = [&](const std::vector<NameUse>& uses, const std::string& what) {
    for (std::size_t i = 0; i < uses.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (uses[i].name == uses[j].name) {
          throw ScenarioError(file, uses[i].line, uses[i].key,
                              "duplicate " + what + " '" + uses[i].name + "' (first used by " + uses[j].key +
                                  " at line " + std::to_string(uses[j].line) + ")");
        }
      }
    }
  };
  check_unique(notes.robot_ids, "robot id");
  check_unique(notes.names, "name");

  const Vec2 lower = inner_lower(scenario.arena);
  const Vec2 upper = inner_upper(scenario.arena);
  for (const Body& body : notes.bodies) {
    if (!inside_rectangle(body.footprint, lower, upper)) {
      throw ScenarioError(file, body.line, body.key,
                          body.label + " at " + format_point(body.footprint.centre) +
                              " reaches outside the arena's inner area " + describe_inner_area(scenario.arena));
    }
  }
  for (const WaypointCheck& waypoint : notes.waypoints) {
    if (!inside_rectangle(Footprint::circle(waypoint.point, waypoint.margin_m), lower, upper)) {
      throw ScenarioError(file, waypoint.line, waypoint.key,
                          "waypoint " + format_point(waypoint.point) + " leaves no room for its body (" +
                              format_number(waypoint.margin_m) + " m) inside the arena's inner area " +
                              describe_inner_area(scenario.arena));
    }
  }
  for (std::size_t i = 0; i < notes.bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < notes.bodies.size(); ++j) {
      const double separation = separation_m(notes.bodies[i].footprint, notes.bodies[j].footprint);
      if (separation >= -kTouchTolerance_m) continue;
      // blame the one written later: that is usually the one just added
      const bool i_first = notes.bodies[i].line <= notes.bodies[j].line;
      const Body& earlier = i_first ? notes.bodies[i] : notes.bodies[j];
      const Body& later = i_first ? notes.bodies[j] : notes.bodies[i];
      throw ScenarioError(file, later.line, later.key,
                          later.label + " overlaps " + earlier.label + " (" + earlier.key + ", line " +
                              std::to_string(earlier.line) + ") by " + format_number(-separation) + " m");
    }
  }
}

void expand_clutter(Scenario& scenario, const Notes& notes) {
  if (scenario.clutter.count == 0) return;
  std::vector<Footprint> occupied;
  occupied.reserve(notes.bodies.size());
  for (const Body& body : notes.bodies) occupied.push_back(body.footprint);
  ClutterResult placed = place_clutter(scenario.clutter, occupied);
  if (!placed.complete) {
    throw ScenarioError(scenario.source_file, notes.clutter->line(), notes.clutter->key(),
                        "placed only " + std::to_string(placed.obstacles.size()) + " of " +
                            std::to_string(scenario.clutter.count) + " obstacles in " + std::to_string(placed.tries) +
                            " tries (seed " + std::to_string(scenario.clutter.seed) +
                            "): lower count, max_size_m or clearance_m, or enlarge the region");
  }
  for (const Obstacle& obstacle : placed.obstacles) {
    for (const NameUse& use : notes.names) {
      if (use.name == obstacle.name) {
        throw ScenarioError(scenario.source_file, use.line, use.key,
                            "name '" + use.name + "' is taken by the seeded clutter (clutter_0, clutter_1, ...)");
      }
    }
  }
  scenario.obstacles.insert(scenario.obstacles.end(), placed.obstacles.begin(), placed.obstacles.end());
}

Scenario parse_root(const YAML::Node& root, const std::string& file) {
  const int root_line = root.IsDefined() && !root.IsNull() ? root.Mark().line + 1 : 0;
  const Value root_value(&file, root, "", root_line);
  const Map fields = root_value.map({"name", "description", "duration_s", "seed", "arena", "obstacles", "clutter",
                                     "robots", "spawn_points", "intruders", "lighting", "sonar", "camera",
                                     "physics"});
  Scenario scenario;
  Notes notes;
  scenario.source_file = file;
  scenario.name = std::filesystem::path(file).stem().string();
  if (const auto v = fields.get("name")) scenario.name = v->text();
  if (const auto v = fields.get("description")) scenario.description = v->text();
  if (const auto v = fields.get("duration_s")) scenario.duration_s = v->number_above(0.0);
  if (const auto v = fields.get("seed")) scenario.seed = v->unsigned64();
  if (const auto v = fields.get("arena")) scenario.arena = parse_arena(*v);
  if (const auto v = fields.get("obstacles")) {
    const std::vector<Value> items = v->items();
    for (std::size_t i = 0; i < items.size(); ++i) scenario.obstacles.push_back(parse_obstacle(items[i], i, notes));
  }
  if (const auto v = fields.get("robots")) {
    for (const Value& item : v->items()) scenario.robots.push_back(parse_robot(item, notes));
  }
  if (const auto v = fields.get("spawn_points")) {
    const std::vector<Value> items = v->items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Pose2 pose = items[i].pose();
      scenario.spawn_points.push_back(pose);
      notes.bodies.push_back({items[i].key(), items[i].line(), "spawn point " + std::to_string(i),
                              Footprint::circle({pose.x_m, pose.y_m}, kPioneerFootprintRadius_m)});
    }
  }
  if (const auto v = fields.get("intruders")) {
    for (const Value& item : v->items()) scenario.intruders.push_back(parse_intruder(item, notes));
  }
  if (const auto v = fields.get("lighting")) scenario.lighting = parse_lighting(*v);
  if (const auto v = fields.get("sonar")) scenario.sonar = parse_sonar(*v);
  scenario.camera = parse_camera(fields.get("camera"), scenario.sonar.period_s);
  if (const auto v = fields.get("physics")) scenario.physics = parse_physics(*v);
  if (const auto v = fields.get("clutter")) {
    scenario.clutter = parse_clutter(*v, scenario.arena);
    notes.clutter = v;
  }
  check_world(scenario, notes);
  expand_clutter(scenario, notes);
  return scenario;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_label) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(file_label, error.mark.line + 1, "", "YAML syntax error: " + error.msg);
  }
  try {
    return parse_root(root, file_label);
  } catch (const YAML::Exception& error) {
    // every node is type-checked before use, so this is a yaml-cpp surprise; still name the line
    throw ScenarioError(file_label, error.mark.is_null() ? 0 : error.mark.line + 1, "", "YAML error: " + error.msg);
  }
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string(), 0, "", "cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(file.string(), 0, "", "cannot read the scenario file");
  return parse_scenario(text.str(), file.string());
}

std::optional<RobotSpec> find_robot(const Scenario& scenario, std::uint32_t id) {
  for (const RobotSpec& robot : scenario.robots) {
    if (robot.id == id) return robot;
  }
  return std::nullopt;
}

}  // namespace picket::scenario
