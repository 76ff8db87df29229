// parsing: defaults, units, the accepted forms, and every per-value error with its line and key
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "scenario_test_util.hpp"

using picket::scenario::Color;
using picket::scenario::MotionKind;
using picket::scenario::Scenario;
using picket::scenario::ScenarioError;
using picket::scenario::Shape;
using picket::scenario::test::error_of;
using picket::scenario::test::parse;

namespace {

constexpr double kPi = std::numbers::pi;

bool same_color(const Color& a, const Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

TEST_CASE("a minimal file keeps every default of the structs", "[scenario][parse]") {
  const Scenario loaded = parse(R"(
description: nothing but defaults
)");
  const Scenario defaults;
  CHECK(loaded.name == "test");  // the label's stem
  CHECK(loaded.source_file == "test.yaml");
  CHECK(loaded.description == "nothing but defaults");
  CHECK(loaded.duration_s == defaults.duration_s);
  CHECK(loaded.seed == defaults.seed);
  CHECK(loaded.arena.size_x_m == defaults.arena.size_x_m);
  CHECK(loaded.arena.wall_thickness_m == defaults.arena.wall_thickness_m);
  CHECK(same_color(loaded.arena.wall_color, defaults.arena.wall_color));
  CHECK(loaded.obstacles.empty());
  CHECK(loaded.robots.empty());
  CHECK(loaded.intruders.empty());
  CHECK(loaded.clutter.count == 0);
  CHECK(loaded.lighting.ambient == defaults.lighting.ambient);
  CHECK(loaded.sonar.max_range_m == defaults.sonar.max_range_m);
  CHECK(loaded.sonar.rays_per_cone == defaults.sonar.rays_per_cone);
  CHECK(loaded.camera.hfov_deg == defaults.camera.hfov_deg);
  CHECK(loaded.camera.width_px == defaults.camera.width_px);
  CHECK(loaded.camera.period_s == defaults.camera.period_s);
  CHECK(loaded.physics.step_s == defaults.physics.step_s);
  CHECK(loaded.physics.watchdog_s == defaults.physics.watchdog_s);
}

TEST_CASE("fields a section does not name keep their defaults", "[scenario][parse]") {
  const Scenario loaded = parse(R"(
name: partial
arena: {wall_height_m: 2.5}
sonar: {noise: true}
camera: {width_px: 320}
physics: {watchdog_s: 0.25}
obstacles:
  - {pose: [5, 5]}
intruders:
  - {name: blue, start: [8, 8]}
)");
  const Scenario defaults;
  CHECK(loaded.name == "partial");
  CHECK(loaded.arena.wall_height_m == 2.5);
  CHECK(loaded.arena.size_x_m == defaults.arena.size_x_m);
  CHECK(loaded.sonar.noise);
  CHECK(loaded.sonar.noise_stddev_fraction == defaults.sonar.noise_stddev_fraction);
  CHECK(loaded.camera.width_px == 320);
  CHECK(loaded.camera.height_px == defaults.camera.height_px);
  CHECK(loaded.physics.watchdog_s == 0.25);
  CHECK(loaded.physics.step_s == defaults.physics.step_s);

  REQUIRE(loaded.obstacles.size() == 1);
  const auto& obstacle = loaded.obstacles[0];
  const picket::scenario::Obstacle default_obstacle;
  CHECK(obstacle.name == "obstacle_0");
  CHECK(obstacle.shape == Shape::kBox);
  CHECK(obstacle.size_x_m == default_obstacle.size_x_m);
  CHECK(obstacle.height_m == default_obstacle.height_m);
  CHECK(same_color(obstacle.color, default_obstacle.color));
  CHECK(obstacle.waypoints.empty());

  REQUIRE(loaded.intruders.size() == 1);
  const auto& intruder = loaded.intruders[0];
  const picket::scenario::Intruder default_intruder;
  CHECK(same_color(intruder.color, default_intruder.color));
  CHECK(intruder.motion.kind == MotionKind::kStill);
  CHECK(intruder.motion.speed_m_s == default_intruder.motion.speed_m_s);
  CHECK(intruder.length_m == default_intruder.length_m);
}

TEST_CASE("angles are written in degrees and stored in radians", "[scenario][parse]") {
  const Scenario loaded = parse(R"(
robots:
  - {id: 1, start: {x: 2, y: 2, yaw_deg: 90}}
  - {id: 2, start: [4, 2, -45]}
  - {id: 3, start: [6, 2]}
obstacles:
  - {shape: box, pose: {x: 10, y: 10, yaw_deg: 30}, size: [1, 2]}
intruders:
  - name: blue
    start: {x: 15, y: 15, yaw_deg: 180}
    motion: {kind: straight, heading_deg: 135}
)");
  REQUIRE(loaded.robots.size() == 3);
  CHECK(loaded.robots[0].start.yaw_rad == Approx(kPi / 2));
  CHECK(loaded.robots[1].start.x_m == 4.0);
  CHECK(loaded.robots[1].start.yaw_rad == Approx(-kPi / 4));
  CHECK(loaded.robots[2].start.yaw_rad == 0.0);
  CHECK(loaded.obstacles[0].pose.yaw_rad == Approx(kPi / 6));
  CHECK(loaded.obstacles[0].size_y_m == 2.0);
  CHECK(loaded.intruders[0].start.yaw_rad == Approx(kPi));
  CHECK(loaded.intruders[0].motion.kind == MotionKind::kStraight);
  CHECK(loaded.intruders[0].motion.heading_rad == Approx(3 * kPi / 4));
}

TEST_CASE("colours are [r, g, b] lists or palette names", "[scenario][parse]") {
  const Scenario loaded = parse(R"(
arena: {wall_color: [1, 2, 3], floor_color: grey}
obstacles:
  - {pose: [5, 5], color: brown}
intruders:
  - {name: blue, color: blue, start: [10, 10]}
  - {name: green, color: green, start: [12, 10]}
lighting: {directional_color: [255, 240, 200]}
)");
  CHECK(same_color(loaded.arena.wall_color, Color{1, 2, 3}));
  CHECK(same_color(loaded.arena.floor_color, Color{128, 128, 128}));
  CHECK(same_color(loaded.obstacles[0].color, Color{120, 80, 45}));
  CHECK(same_color(loaded.intruders[0].color, Color{20, 40, 230}));
  CHECK(same_color(loaded.intruders[1].color, Color{20, 210, 40}));
  CHECK(same_color(loaded.lighting.directional_color, Color{255, 240, 200}));
}

TEST_CASE("every motion kind reads its own fields", "[scenario][parse]") {
  const Scenario loaded = parse(R"(
intruders:
  - name: a
    start: [3, 3]
    motion: {kind: waypoints, speed_m_s: 0.3, start_time_s: 5, loop: false, waypoints: [[4, 4], {x: 5, y: 6}]}
  - name: b
    start: [8, 8]
    motion: {kind: wander, seed: 99, turn_period_s: 2.5}
  - name: c
    start: [12, 12]
    motion: {kind: still}
obstacles:
  - {name: door, pose: [15, 15], waypoints: [[15, 17]], loop: false, speed_m_s: 0.5}
)");
  const auto& a = loaded.intruders[0].motion;
  CHECK(a.kind == MotionKind::kWaypoints);
  CHECK(a.speed_m_s == 0.3);
  CHECK(a.start_time_s == 5.0);
  CHECK_FALSE(a.loop);
  REQUIRE(a.waypoints.size() == 2);
  CHECK(a.waypoints[1].x_m == 5.0);
  CHECK(a.waypoints[1].y_m == 6.0);
  const auto& b = loaded.intruders[1].motion;
  CHECK(b.kind == MotionKind::kWander);
  CHECK(b.seed == 99);
  CHECK(b.turn_period_s == 2.5);
  CHECK(loaded.intruders[2].motion.kind == MotionKind::kStill);
  const auto& door = loaded.obstacles[0];
  REQUIRE(door.waypoints.size() == 1);
  CHECK_FALSE(door.loop);
  CHECK(door.speed_m_s == 0.5);
}

TEST_CASE("the camera period follows the sonar's unless named", "[scenario][parse]") {
  CHECK(parse("sonar: {period_s: 0.1}\n").camera.period_s == 0.1);
  CHECK(parse("sonar: {period_s: 0.1}\ncamera: {period_s: 0.2}\n").camera.period_s == 0.2);
}

TEST_CASE("find_robot finds a robot by id", "[scenario][parse]") {
  const Scenario loaded = parse(R"(
robots:
  - {id: 3, start: [2, 2]}
  - {id: 7, start: [4, 2]}
)");
  REQUIRE(picket::scenario::find_robot(loaded, 7));
  CHECK(picket::scenario::find_robot(loaded, 7)->start.x_m == 4.0);
  CHECK_FALSE(picket::scenario::find_robot(loaded, 1));
}

TEST_CASE("load_scenario reads a file and names it in errors", "[scenario][parse]") {
  const auto dir = std::filesystem::temp_directory_path() / ("picket_scenario_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto good = dir / "tiny.yaml";
  const auto bad = dir / "bad.yaml";
  std::ofstream(good) << "robots:\n  - {id: 1, start: [2, 2]}\n";
  std::ofstream(bad) << "robots:\n  - {id: 1, start: [2, 2]}\n  - {id: 1, start: [4, 2]}\n";

  const Scenario loaded = picket::scenario::load_scenario(good);
  CHECK(loaded.name == "tiny");
  CHECK(loaded.source_file == good.string());
  try {
    (void)picket::scenario::load_scenario(bad);
    FAIL("a duplicate id loaded");
  } catch (const ScenarioError& error) {
    CHECK(error.file() == bad.string());
    CHECK(error.line() == 3);
    CHECK(error.key() == "robots[1].id");
  }
  try {
    (void)picket::scenario::load_scenario(dir / "missing.yaml");
    FAIL("a missing file loaded");
  } catch (const ScenarioError& error) {
    CHECK(error.line() == 0);
    CHECK_THAT(error.what(), Catch::Matchers::Contains("cannot open"));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the message names file, line and key as a user reads them", "[scenario][parse][errors]") {
  const ScenarioError error = error_of(R"(
obstacles:
  - {pose: [3, 3]}
  - {pose: [6, 3]}
  - pose: [9, 3]
    size: abc
)");
  CHECK(std::string(error.what()) == "test.yaml:5: key 'obstacles[2].size': expected a list of 2 numbers, got 'abc'");
  CHECK(error.line() == 5);
  CHECK(error.key() == "obstacles[2].size");
}

TEST_CASE("YAML syntax errors carry their line", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR(R"(
name: broken
robots: [1, 2
duration_s: 3
)", 3, "", "YAML syntax error");
  CHECK_SCENARIO_ERROR(R"(
name: broken
arena:
  size: [10, 10]
    wall_height_m: 1
)", 4, "", "YAML syntax error");
  CHECK_SCENARIO_ERROR("", 0, "", "expected a map");
  CHECK_SCENARIO_ERROR("- just\n- a list\n", 1, "", "expected a map");
}

TEST_CASE("unknown keys are errors at every level, with a suggestion", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR(R"(
name: x
duraton_s: 5
)", 2, "duraton_s", "did you mean 'duration_s'");
  CHECK_SCENARIO_ERROR(R"(
arena:
  size: [10, 10]
  wall_colour: [1, 2, 3]
)", 3, "arena.wall_colour", "did you mean 'wall_color'");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - {pose: [3, 3]}
  - pose: [6, 3]
    colour: grey
)", 4, "obstacles[1].colour", "did you mean 'color'");
  CHECK_SCENARIO_ERROR(R"(
robots:
  - id: 1
    start: {x: 2, y: 2, yaw: 90}
)", 3, "robots[0].start.yaw", "did you mean 'yaw_deg'");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: blue
    start: [5, 5]
    motion:
      kind: straight
      heading: 45
)", 6, "intruders[0].motion.heading", "did you mean 'heading_deg'");
  CHECK_SCENARIO_ERROR(R"(
camera:
  hfov_deg: 57
  fov_deg: 43
)", 3, "camera.fov_deg", "did you mean");
  CHECK_SCENARIO_ERROR(R"(
clutter:
  count: 2
  spacing_m: 1
)", 3, "clutter.spacing_m", "valid keys here");
  CHECK_SCENARIO_ERROR("sonar: {period_s: 0.1}\nlighting: {sun: 1}\n", 2, "lighting.sun", "unknown key");
  CHECK_SCENARIO_ERROR("physics: {stepsize: 0.1}\n", 1, "physics.stepsize", "unknown key");
  CHECK_SCENARIO_ERROR("clutter: {region_min: {x: 1, z: 2}}\n", 1, "clutter.region_min.z", "unknown key; valid keys here: x, y");
}

TEST_CASE("a key given twice is an error", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR(R"(
name: a
duration_s: 5
name: b
)", 3, "name", "duplicate key (first given at line 1)");
}

TEST_CASE("wrong types name the value as written", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR("duration_s: long\n", 1, "duration_s", "expected a number > 0, got 'long'");
  CHECK_SCENARIO_ERROR("duration_s: \"90\"\n", 1, "duration_s", "got the quoted string '90'");
  CHECK_SCENARIO_ERROR("duration_s: [90]\n", 1, "duration_s", "got '[90]'");
  CHECK_SCENARIO_ERROR("duration_s:\n", 1, "duration_s", "got nothing");
  CHECK_SCENARIO_ERROR("duration_s: .nan\n", 1, "duration_s", "expected a number");
  CHECK_SCENARIO_ERROR("seed: -3\n", 1, "seed", "expected a non-negative integer, got '-3'");
  CHECK_SCENARIO_ERROR("sonar: {noise: maybe}\n", 1, "sonar.noise", "expected true or false, got 'maybe'");
  CHECK_SCENARIO_ERROR("camera: {width_px: 160.5}\n", 1, "camera.width_px", "expected an integer in [1, 1280]");
  CHECK_SCENARIO_ERROR("robots: {id: 1}\n", 1, "robots", "expected a list");
  CHECK_SCENARIO_ERROR("arena: [20, 20]\n", 1, "arena", "expected a map with keys size");
  CHECK_SCENARIO_ERROR("arena: {size: [20]}\n", 1, "arena.size", "expected a list of 2 numbers, got '[20]'");
  CHECK_SCENARIO_ERROR(R"(
robots:
  - id: 1
    start: here
)", 3, "robots[0].start", "expected a pose {x, y, yaw_deg} or [x, y, yaw_deg], got 'here'");
  CHECK_SCENARIO_ERROR(R"(
robots:
  - id: 1
    start: [1, 2, 3, 4]
)", 3, "robots[0].start", "expected a pose");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - pose: [5, 5]
    shape: sphere
)", 3, "obstacles[0].shape", "expected box or cylinder, got 'sphere'");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - pose: [5, 5]
    color: purple
)", 3, "obstacles[0].color", "expected a colour [r, g, b] of integers 0..255 or one of: blue");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: teleport}
)", 4, "intruders[0].motion.kind", "expected still, straight, waypoints or wander");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: waypoints, waypoints: [[6, 6], [7]]}
)", 4, "intruders[0].motion.waypoints[1]", "expected a point {x, y} or [x, y]");
  CHECK_SCENARIO_ERROR("intruders:\n  - {name: 'blue team', start: [5, 5]}\n", 2, "intruders[0].name",
                       "expected a name of letters, digits and '_'");
}

TEST_CASE("values out of range are errors", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - pose: [5, 5]
    size: [1.0, -0.5]
)", 3, "obstacles[0].size[1]", "expected a number > 0, got '-0.5'");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - shape: cylinder
    pose: [5, 5]
    radius_m: 0
)", 4, "obstacles[0].radius_m", "expected a number > 0, got '0'");
  CHECK_SCENARIO_ERROR("obstacles:\n  - {pose: [5, 5], height_m: -1}\n", 2, "obstacles[0].height_m", "> 0");
  CHECK_SCENARIO_ERROR("arena: {size: [0, 10]}\n", 1, "arena.size[0]", "in (0, 1000]");
  CHECK_SCENARIO_ERROR("arena: {size: [10, 10], wall_thickness_m: 5}\n", 1, "arena.wall_thickness_m",
                       "leave no floor");
  CHECK_SCENARIO_ERROR("physics:\n  step_s: 0\n", 2, "physics.step_s", "expected a number in [0.0001, 0.05]");
  CHECK_SCENARIO_ERROR("physics:\n  step_s: -0.001\n", 2, "physics.step_s", "got '-0.001'");
  CHECK_SCENARIO_ERROR("physics: {max_wheel_speed_rad_s: 0}\n", 1, "physics.max_wheel_speed_rad_s", "> 0");
  CHECK_SCENARIO_ERROR("physics: {friction_mu: -0.1}\n", 1, "physics.friction_mu", ">= 0");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - pose: [5, 5]
    color: [10, 256, 10]
)", 3, "obstacles[0].color[1]", "expected an integer in [0, 255], got '256'");
  CHECK_SCENARIO_ERROR("arena: {floor_color: [10, 20, -1]}\n", 1, "arena.floor_color[2]", "[0, 255]");
  CHECK_SCENARIO_ERROR("arena: {floor_color: [10, 20, 2.5]}\n", 1, "arena.floor_color[2]", "got '2.5'");
  CHECK_SCENARIO_ERROR("arena: {floor_color: [10, 20]}\n", 1, "arena.floor_color", "expected a colour");
  CHECK_SCENARIO_ERROR("camera:\n  hfov_deg: 180\n", 2, "camera.hfov_deg", "expected a number in (0, 180), got '180'");
  CHECK_SCENARIO_ERROR("camera:\n  vfov_deg: 0\n", 2, "camera.vfov_deg", "(0, 180)");
  CHECK_SCENARIO_ERROR("camera: {period_s: 0}\n", 1, "camera.period_s", "in [0.001, 10]");
  CHECK_SCENARIO_ERROR("camera: {width_px: 0}\n", 1, "camera.width_px", "[1, 1280]");
  CHECK_SCENARIO_ERROR("camera: {min_range_m: 12}\n", 1, "camera.min_range_m", "must be below max_range_m 10");
  CHECK_SCENARIO_ERROR("sonar: {period_s: -1}\n", 1, "sonar.period_s", "in [0.001, 10]");
  CHECK_SCENARIO_ERROR("sonar: {max_range_m: 0.05}\n", 1, "sonar.max_range_m", "must be below max_range_m");
  CHECK_SCENARIO_ERROR("sonar: {rays_per_cone: 0}\n", 1, "sonar.rays_per_cone", "[1, 1000]");
  CHECK_SCENARIO_ERROR("sonar: {cone_half_angle_deg: 90}\n", 1, "sonar.cone_half_angle_deg", "(0, 90)");
  CHECK_SCENARIO_ERROR("sonar: {noise_stddev_fraction: -0.01}\n", 1, "sonar.noise_stddev_fraction", ">= 0");
  CHECK_SCENARIO_ERROR("lighting: {ambient: 3}\n", 1, "lighting.ambient", "[0, 2]");
  CHECK_SCENARIO_ERROR("lighting: {direction_elevation_deg: 95}\n", 1, "lighting.direction_elevation_deg", "[0, 90]");
  CHECK_SCENARIO_ERROR("duration_s: 0\n", 1, "duration_s", "> 0");
  CHECK_SCENARIO_ERROR("robots:\n  - {id: 0, start: [2, 2]}\n", 2, "robots[0].id", "expected an integer in [1, ");
  CHECK_SCENARIO_ERROR("robots:\n  - {id: 4294967296, start: [2, 2]}\n", 2, "robots[0].id", "4294967295]");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: straight, speed_m_s: 0}
)", 4, "intruders[0].motion.speed_m_s", "> 0");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: wander, turn_period_s: -2}
)", 4, "intruders[0].motion.turn_period_s", "> 0");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: straight, start_time_s: -1}
)", 4, "intruders[0].motion.start_time_s", ">= 0");
  CHECK_SCENARIO_ERROR("intruders:\n  - {name: x, start: [5, 5], width_m: 0}\n", 2, "intruders[0].width_m", "> 0");
  CHECK_SCENARIO_ERROR("obstacles:\n  - {pose: [5, 5], waypoints: [[6, 6]], speed_m_s: 0}\n", 2,
                       "obstacles[0].speed_m_s", "> 0");
}

TEST_CASE("missing required keys name the key and the map's line", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - name: crate
    size: [1, 1]
)", 2, "obstacles[0].pose", "missing required key");
  CHECK_SCENARIO_ERROR("robots:\n  - start: [2, 2]\n", 2, "robots[0].id", "missing required key");
  CHECK_SCENARIO_ERROR("intruders:\n  - start: [2, 2]\n", 2, "intruders[0].name", "missing required key");
  CHECK_SCENARIO_ERROR("intruders:\n  - name: x\n", 2, "intruders[0].start", "missing required key");
  CHECK_SCENARIO_ERROR("robots:\n  - id: 1\n    start: {y: 2}\n", 3, "robots[0].start.x", "missing required key");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: waypoints}
)", 4, "intruders[0].motion.waypoints", "missing required key");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion: {kind: waypoints, waypoints: []}
)", 4, "intruders[0].motion.waypoints", "expected a non-empty list of points");
}

TEST_CASE("keys that do not apply to the chosen shape or motion are errors", "[scenario][parse][errors]") {
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - shape: cylinder
    pose: [5, 5]
    size: [1, 1]
)", 4, "obstacles[0].size", "only a box has a size");
  CHECK_SCENARIO_ERROR(R"(
obstacles:
  - pose: [5, 5]
    radius_m: 0.5
)", 3, "obstacles[0].radius_m", "only a cylinder has a radius");
  CHECK_SCENARIO_ERROR("obstacles:\n  - {pose: [5, 5], loop: false}\n", 2, "obstacles[0].loop",
                       "only used by a moving obstacle");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion:
      kind: wander
      heading_deg: 30
)", 6, "intruders[0].motion.heading_deg", "only used when kind is straight (kind here is wander)");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion:
      speed_m_s: 0.2
)", 5, "intruders[0].motion.speed_m_s", "(kind here is still)");
  CHECK_SCENARIO_ERROR(R"(
intruders:
  - name: x
    start: [5, 5]
    motion:
      kind: straight
      seed: 4
)", 6, "intruders[0].motion.seed", "only used when kind is wander");
}
