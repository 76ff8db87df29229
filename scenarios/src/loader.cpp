// load_scenario / parse_scenario: read every section strictly, then check the world as a whole
// (unique names and ids, bodies inside the walls, no overlaps), then place the seeded clutter
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <unordered_map>

#include "clutter.hpp"
#include "picket/config/reader.hpp"
#include "picket/scenario/footprint.hpp"
#include "picket/scenario/scenario.hpp"
#include "settings.hpp"
#include "values.hpp"

namespace picket::scenario {
namespace {

using config::Map;
using config::Value;

constexpr double kDegToRad = std::numbers::pi / 180.0;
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
};

std::string format_point(Vec2 point) {
  return "(" + config::format_number(point.x_m) + ", " + config::format_number(point.y_m) + ")";
}

std::string describe_inner_area(const Arena& arena) {
  const Rect inner = inner_area(arena);
  return "[" + config::format_number(inner.lower.x_m) + ", " + config::format_number(inner.upper.x_m) + "] x [" +
         config::format_number(inner.lower.y_m) + ", " + config::format_number(inner.upper.y_m) + "]";
}

// [x, y] sizes, each inside `range`
std::pair<double, double> read_size(const Value& value, const config::Range& range) {
  if (!value.node().IsSequence() || value.node().size() != 2) value.expected("a list of 2 numbers");
  const std::vector<Value> parts = value.items();
  return {parts[0].number(range), parts[1].number(range)};
}

std::vector<Vec2> read_points(const Value& value) {
  std::vector<Vec2> out;
  const std::vector<Value> items = value.items();
  if (items.empty()) value.expected("a non-empty list of points");
  for (const Value& item : items) out.push_back(read_point(item));
  return out;
}

// a name that can be part of a topic name (intruder/<name>/wheels)
std::string read_body_name(const Value& value) {
  const std::string name = value.text();
  const bool valid = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
  if (!valid) value.expected("a name of letters, digits and '_'");
  if (name.size() > kMaxBodyNameLength) {
    value.expected("a name of at most " + std::to_string(kMaxBodyNameLength) + " characters (it has " +
                   std::to_string(name.size()) + "): intruder names travel in bounded wire strings");
  }
  return name;
}

// an enum written as one of its names
template <typename E, std::size_t N>
E read_choice(const Value& value, const std::array<std::pair<std::string_view, E>, N>& choices,
              const std::string& what) {
  const std::string text = value.node().IsScalar() ? value.node().Scalar() : "";
  for (const auto& [name, choice] : choices) {
    if (text == name) return choice;
  }
  value.expected(what);
}

Arena parse_arena(const Value& value) {
  const Map fields = value.map(config::key_names(arena_keys(), {"size", "wall_color", "floor_color"}));
  Arena arena;
  if (const auto size = fields.get("size")) {
    std::tie(arena.size_x_m, arena.size_y_m) = read_size(*size, arena_size_range());
  }
  config::read_keys(fields, arena_keys(), arena);
  if (const auto v = fields.get("wall_color")) arena.wall_color = read_color(*v);
  if (const auto v = fields.get("floor_color")) arena.floor_color = read_color(*v);
  if (const auto problem = arena_relations(arena, value.key())) {
    fields.get("wall_thickness_m").value_or(fields.where("size")).fail(*problem);
  }
  return arena;
}

Obstacle parse_obstacle(const Value& value, std::size_t index, Notes& notes) {
  const Map fields = value.map(config::key_names(obstacle_keys(), {"name", "shape", "pose", "size", "color", "waypoints"}));
  Obstacle obstacle;
  if (const auto shape = fields.get("shape")) {
    static constexpr std::array<std::pair<std::string_view, Shape>, 2> kShapes{
        {{"box", Shape::kBox}, {"cylinder", Shape::kCylinder}}};
    obstacle.shape = read_choice(*shape, kShapes, "box or cylinder");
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
  obstacle.pose = read_pose(pose);
  if (const auto size = fields.get("size")) {
    if (!is_box) size->fail("only a box has a size; a cylinder has radius_m");
    std::tie(obstacle.size_x_m, obstacle.size_y_m) = read_size(*size, config::above(0.0));
  }
  if (const auto radius = fields.get("radius_m"); radius && is_box) {
    radius->fail("only a cylinder has a radius; a box has size: [x, y]");
  }
  if (const auto v = fields.get("color")) obstacle.color = read_color(*v);
  if (const auto waypoints = fields.get("waypoints")) obstacle.waypoints = read_points(*waypoints);
  for (const char* motion_key : {"loop", "speed_m_s"}) {
    if (const auto v = fields.get(motion_key); v && obstacle.waypoints.empty()) {
      v->fail("only used by a moving obstacle (one with waypoints)");
    }
  }
  config::read_keys(fields, obstacle_keys(), obstacle);
  const Footprint footprint = footprint_of(obstacle);
  if (const auto waypoints = fields.get("waypoints")) {
    const std::vector<Value> items = waypoints->items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      notes.waypoints.push_back({items[i].key(), items[i].line(), obstacle.waypoints[i], footprint.bounding_radius_m()});
    }
  }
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
  robot.start = read_pose(start);
  notes.robot_ids.push_back({std::to_string(robot.id), id.key(), id.line()});
  notes.bodies.push_back({start.key(), start.line(), "robot " + std::to_string(robot.id),
                          Footprint::circle({robot.start.x_m, robot.start.y_m}, kPioneerFootprintRadius_m)});
  return robot;
}

constexpr std::array<std::pair<std::string_view, MotionKind>, 4> kMotionKinds{{
    {"still", MotionKind::kStill},
    {"straight", MotionKind::kStraight},
    {"waypoints", MotionKind::kWaypoints},
    {"wander", MotionKind::kWander},
}};

std::string kind_name(MotionKind kind) {
  for (const auto& [name, value] : kMotionKinds) {
    if (value == kind) return std::string(name);
  }
  return "?";
}

IntruderMotion parse_motion(const Value& value, double waypoint_margin_m, Notes& notes) {
  const Map fields = value.map(config::key_names(motion_keys(), {"kind", "heading_deg", "waypoints"}));
  IntruderMotion motion;
  if (const auto kind = fields.get("kind")) {
    motion.kind = read_choice(*kind, kMotionKinds, "still, straight, waypoints or wander");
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
      for (const MotionKind k : use.kinds) kinds += (kinds.empty() ? "" : " or ") + kind_name(k);
      v->fail("only used when kind is " + kinds + " (kind here is " + kind_name(motion.kind) + ")");
    }
  }
  if (const auto v = fields.get("heading_deg")) motion.heading_rad = v->number() * kDegToRad;
  config::read_keys(fields, motion_keys(), motion);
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
  const Map fields = value.map(config::key_names(intruder_keys(), {"name", "color", "start", "motion"}));
  Intruder intruder;
  const Value name = fields.require("name");
  intruder.name = read_body_name(name);
  if (const auto v = fields.get("color")) intruder.color = read_color(*v);
  const Value start = fields.require("start");
  intruder.start = read_pose(start);
  config::read_keys(fields, intruder_keys(), intruder);
  const Footprint footprint = Footprint::box(intruder.start, intruder.length_m, intruder.width_m);
  if (const auto v = fields.get("motion")) intruder.motion = parse_motion(*v, footprint.bounding_radius_m(), notes);

  notes.names.push_back({intruder.name, name.key(), name.line()});
  notes.bodies.push_back({start.key(), start.line(), "intruder '" + intruder.name + "'", footprint});
  return intruder;
}

Lighting parse_lighting(const Value& value) {
  const Map fields = value.map(config::key_names(lighting_keys(), {"directional_color"}));
  Lighting lighting;
  config::read_keys(fields, lighting_keys(), lighting);
  if (const auto v = fields.get("directional_color")) lighting.directional_color = read_color(*v);
  return lighting;
}

SonarSettings parse_sonar(const Value& value) {
  const Map fields = value.map(config::key_names(sonar_keys()));
  SonarSettings sonar;
  config::read_keys(fields, sonar_keys(), sonar);
  if (const auto problem = sonar_relations(sonar, value.key())) {
    // blame the range the file names: min_range_m if given, else max_range_m
    fields.get("min_range_m").value_or(fields.where("max_range_m")).fail(problem->message);
  }
  return sonar;
}

CameraSettings parse_camera(const std::optional<Value>& value, double sonar_period_s) {
  CameraSettings camera;
  // the camera's period defaults to the sonar's, so one control period drives both
  camera.period_s = sonar_period_s;
  if (!value) return camera;
  const Map fields = value->map(config::key_names(camera_keys()));
  config::read_keys(fields, camera_keys(), camera);
  if (const auto problem = camera_relations(camera, value->key())) {
    if (problem->key.ends_with("min_range_m")) {
      fields.get("min_range_m").value_or(fields.where("max_range_m")).fail(problem->message);
    }
    fields.fail(*problem);
  }
  return camera;
}

PhysicsSettings parse_physics(const Value& value) {
  const Map fields = value.map(config::key_names(physics_keys()));
  PhysicsSettings physics;
  config::read_keys(fields, physics_keys(), physics);
  return physics;
}

ClutterSettings parse_clutter(const Value& value, const Arena& arena) {
  const Map fields = value.map(config::key_names(clutter_keys(), {"region_min", "region_max"}));
  ClutterSettings clutter;
  // an unnamed region is the whole floor inside the walls
  const Rect inner = inner_area(arena);
  clutter.region_min = inner.lower;
  clutter.region_max = inner.upper;
  config::read_keys(fields, clutter_keys(), clutter);
  if (const auto v = fields.get("region_min")) clutter.region_min = read_point(*v);
  if (const auto v = fields.get("region_max")) clutter.region_max = read_point(*v);
  const Value region_where = fields.get("region_max").value_or(fields.where("region_min"));
  if (clutter.max_size_m < clutter.min_size_m) {
    fields.get("max_size_m").value_or(fields.where("min_size_m")).fail(*clutter_relations(clutter, value.key()));
  }
  if (!(clutter.region_max.x_m > clutter.region_min.x_m && clutter.region_max.y_m > clutter.region_min.y_m)) {
    region_where.fail("region_max " + format_point(clutter.region_max) + " must be above and right of region_min " +
                      format_point(clutter.region_min));
  }
  const Footprint region = Footprint::box(
      Pose2{(clutter.region_min.x_m + clutter.region_max.x_m) / 2.0, (clutter.region_min.y_m + clutter.region_max.y_m) / 2.0, 0.0},
      clutter.region_max.x_m - clutter.region_min.x_m, clutter.region_max.y_m - clutter.region_min.y_m);
  if (!inside_rectangle(region, inner.lower, inner.upper)) {
    region_where.fail("region " + format_point(clutter.region_min) + " .. " + format_point(clutter.region_max) +
                      " reaches outside the arena's inner area " + describe_inner_area(arena));
  }
  return clutter;
}

// the checks that need the whole world: unique names and ids, inside the walls, no overlaps; each
// in O(n) (hash maps, a footprint grid), so 50,000 obstacles load in a fraction of a second
void check_world(const Scenario& scenario, const Notes& notes) {
  const std::string& file = scenario.source_file;
  const auto check_unique = [&](const std::vector<NameUse>& uses, const std::string& what) {
    std::unordered_map<std::string_view, std::size_t> first_use;
    first_use.reserve(uses.size());
    for (std::size_t i = 0; i < uses.size(); ++i) {
      const auto [it, inserted] = first_use.emplace(uses[i].name, i);
      if (inserted) continue;
      const NameUse& first = uses[it->second];
      throw ScenarioError(file, uses[i].line, uses[i].key,
                          "duplicate " + what + " '" + uses[i].name + "' (first used by " + first.key + " at line " +
                              std::to_string(first.line) + ")");
    }
  };
  check_unique(notes.robot_ids, "robot id");
  check_unique(notes.names, "name");

  const Rect inner = inner_area(scenario.arena);
  for (const Body& body : notes.bodies) {
    if (!inside_rectangle(body.footprint, inner.lower, inner.upper)) {
      throw ScenarioError(file, body.line, body.key,
                          body.label + " at " + format_point(body.footprint.centre) +
                              " reaches outside the arena's inner area " + describe_inner_area(scenario.arena));
    }
  }
  for (const WaypointCheck& waypoint : notes.waypoints) {
    if (!inside_rectangle(Footprint::circle(waypoint.point, waypoint.margin_m), inner.lower, inner.upper)) {
      throw ScenarioError(file, waypoint.line, waypoint.key,
                          "waypoint " + format_point(waypoint.point) + " leaves no room for its body (" +
                              config::format_number(waypoint.margin_m) + " m) inside the arena's inner area " +
                              describe_inner_area(scenario.arena));
    }
  }
  std::vector<Footprint> footprints;
  footprints.reserve(notes.bodies.size());
  for (const Body& body : notes.bodies) footprints.push_back(body.footprint);
  FootprintGrid grid(FootprintGrid::cell_for(footprints, 0.0));
  for (std::size_t j = 0; j < notes.bodies.size(); ++j) {
    for (const std::size_t i : grid.near(footprints[j], kTouchTolerance_m)) {
      const double separation = separation_m(footprints[i], footprints[j]);
      if (separation >= -kTouchTolerance_m) continue;
      // blame the one written later: that is usually the one just added
      const bool i_first = notes.bodies[i].line <= notes.bodies[j].line;
      const Body& earlier = i_first ? notes.bodies[i] : notes.bodies[j];
      const Body& later = i_first ? notes.bodies[j] : notes.bodies[i];
      throw ScenarioError(file, later.line, later.key,
                          later.label + " overlaps " + earlier.label + " (" + earlier.key + ", line " +
                              std::to_string(earlier.line) + ") by " + config::format_number(-separation) + " m");
    }
    grid.insert(j, footprints[j]);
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
  std::unordered_map<std::string_view, std::size_t> clutter_names;
  clutter_names.reserve(placed.obstacles.size());
  for (std::size_t i = 0; i < placed.obstacles.size(); ++i) clutter_names.emplace(placed.obstacles[i].name, i);
  for (const NameUse& use : notes.names) {
    if (clutter_names.contains(use.name)) {
      throw ScenarioError(scenario.source_file, use.line, use.key,
                          "name '" + use.name + "' is taken by the seeded clutter (clutter_0, clutter_1, ...)");
    }
  }
  scenario.obstacles.insert(scenario.obstacles.end(), placed.obstacles.begin(), placed.obstacles.end());
}

Scenario parse_root(const Value& root, const std::string& file) {
  const Map fields = root.map({"name", "description", "duration_s", "seed", "arena", "obstacles", "clutter", "robots",
                               "spawn_points", "intruders", "lighting", "sonar", "camera", "physics"});
  Scenario scenario;
  Notes notes;
  scenario.source_file = file;
  scenario.name = std::filesystem::path(file).stem().string();
  if (const auto v = fields.get("name")) scenario.name = v->text();
  if (const auto v = fields.get("description")) scenario.description = v->text();
  config::read_keys(fields, scenario_keys(), scenario);
  if (const auto v = fields.get("arena")) scenario.arena = parse_arena(*v);
  if (const auto v = fields.get("obstacles")) {
    const std::vector<Value> items = v->items();
    scenario.obstacles.reserve(items.size());
    notes.bodies.reserve(items.size());
    notes.names.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) scenario.obstacles.push_back(parse_obstacle(items[i], i, notes));
  }
  if (const auto v = fields.get("robots")) {
    for (const Value& item : v->items()) scenario.robots.push_back(parse_robot(item, notes));
  }
  if (const auto v = fields.get("spawn_points")) {
    const std::vector<Value> items = v->items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Pose2 pose = read_pose(items[i]);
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
  if (const auto problem = period_relations(scenario)) {
    // a period against the step: blame the period if the file names it, else the step
    const auto value_at = [&](std::string_view section, std::vector<std::string_view> keys,
                              std::string_view key) -> std::optional<Value> {
      const auto v = fields.get(section);
      if (!v) return std::nullopt;
      return v->map(std::move(keys)).get(key);
    };
    std::optional<Value> where = problem->key.starts_with("sonar")
                                     ? value_at("sonar", config::key_names(sonar_keys()), "period_s")
                                     : value_at("camera", config::key_names(camera_keys()), "period_s");
    if (!where) where = value_at("physics", config::key_names(physics_keys()), "step_s");
    where.value_or(root).fail(*problem);
  }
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
  const Value root = config::parse_document(yaml_text, file_label);
  try {
    return parse_root(root, file_label);
  } catch (const YAML::Exception& error) {
    // every node is type-checked before use, so this is a yaml-cpp surprise; still name the line
    throw ScenarioError(file_label, error.mark.is_null() ? 0 : error.mark.line + 1, "", "YAML error: " + error.msg);
  }
}

Scenario load_scenario(const std::filesystem::path& file) {
  const Value root = config::load_document(file);
  try {
    return parse_root(root, file.string());
  } catch (const YAML::Exception& error) {
    throw ScenarioError(file.string(), error.mark.is_null() ? 0 : error.mark.line + 1, "", "YAML error: " + error.msg);
  }
}

std::optional<RobotSpec> find_robot(const Scenario& scenario, std::uint32_t id) {
  for (const RobotSpec& robot : scenario.robots) {
    if (robot.id == id) return robot;
  }
  return std::nullopt;
}

}  // namespace picket::scenario
