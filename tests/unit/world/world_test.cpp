// the ODE world: drive kinematics, walls and contacts, intruder scripts, moving obstacles, free
// poses, determinism; every scenario is built inline
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "world_builders.hpp"

namespace {

using picket::scenario::Intruder;
using picket::scenario::MotionKind;
using picket::scenario::Obstacle;
using picket::scenario::Scenario;
using picket::scenario::Shape;
using picket::sim::BodyKind;
using picket::sim::BodyState;
using picket::sim::Pose2;
using picket::sim::World;
using picket::test::body_named;
using picket::test::box_obstacle;
using picket::test::cylinder_obstacle;
using picket::test::intruder_at;
using picket::test::open_arena;
using picket::test::run_for;

constexpr double kWheelRadius = picket::scenario::kPioneerWheelRadius_m;
constexpr double kTrack = picket::scenario::kPioneerAxleTrack_m;

// drives robot 1 with constant wheel speeds, settles, then measures mean speed and turn rate
struct DriveMeasurement {
  double speed_m_s;
  double yaw_rate_rad_s;
};

DriveMeasurement measure_drive(double left_rad_s, double right_rad_s, double start_yaw_rad = 0.0) {
  World world(open_arena("test", 20.0, 20.0));
  world.add_robot(1, Pose2{10.0, 10.0, start_yaw_rad});
  world.set_wheel_speeds(1, left_rad_s, right_rad_s);
  run_for(world, 1.0);  // settle
  const double window_s = 2.0;
  const auto steps = static_cast<long>(std::lround(window_s / world.step_s()));
  double path_m = 0.0;
  double turned_rad = 0.0;
  Pose2 previous = *world.robot_pose(1);
  for (long i = 0; i < steps; ++i) {
    world.step();
    const Pose2 now = *world.robot_pose(1);
    path_m += std::hypot(now.x_m - previous.x_m, now.y_m - previous.y_m);
    turned_rad += picket::sim::wrap_angle(now.yaw_rad - previous.yaw_rad);
    previous = now;
  }
  return {path_m / window_s, turned_rad / window_s};
}

}  // namespace

TEST_CASE("equal wheel speeds drive straight at r * w", "[world][drive]") {
  const double w = 0.5 * 5.24;  // the thesis cruise
  const DriveMeasurement m = measure_drive(w, w);
  const double expected = kWheelRadius * w;
  CHECK(m.speed_m_s == Approx(expected).epsilon(0.05));
  CHECK(std::abs(m.yaw_rate_rad_s) < 0.01);
}

TEST_CASE("opposite wheel speeds turn in place at (wr - wl) r / track", "[world][drive]") {
  const DriveMeasurement m = measure_drive(-1.5, 1.5);
  CHECK(m.yaw_rate_rad_s == Approx(3.0 * kWheelRadius / kTrack).epsilon(0.05));
  CHECK(m.speed_m_s < 0.02);
}

TEST_CASE("unequal wheel speeds drive an arc", "[world][drive]") {
  const double left = 2.0;
  const double right = 3.0;
  const DriveMeasurement m = measure_drive(left, right);
  CHECK(m.speed_m_s == Approx(kWheelRadius * (left + right) / 2.0).epsilon(0.05));
  CHECK(m.yaw_rate_rad_s == Approx((right - left) * kWheelRadius / kTrack).epsilon(0.05));
  // and clockwise the other way round
  const DriveMeasurement mirrored = measure_drive(right, left);
  CHECK(mirrored.yaw_rate_rad_s == Approx(-(right - left) * kWheelRadius / kTrack).epsilon(0.05));
}

TEST_CASE("driving does not depend on the heading", "[world][drive]") {
  const double yaw = 2.3;
  World world(open_arena("test", 20.0, 20.0));
  world.add_robot(4, Pose2{10.0, 10.0, yaw});
  world.set_wheel_speeds(4, 2.0, 2.0);
  run_for(world, 3.0);
  const Pose2 pose = *world.robot_pose(4);
  const double moved = std::hypot(pose.x_m - 10.0, pose.y_m - 10.0);
  CHECK(std::atan2(pose.y_m - 10.0, pose.x_m - 10.0) == Approx(yaw).margin(0.01));
  CHECK(pose.yaw_rad == Approx(yaw).margin(0.01));
  CHECK(moved == Approx(3.0 * 2.0 * kWheelRadius).epsilon(0.05));
  const BodyState& truth = body_named(world.bodies(), "robot_4");
  CHECK(truth.kind == BodyKind::kRobot);
  CHECK(truth.robot_id == 4);
  CHECK(std::hypot(truth.vx_m_s, truth.vy_m_s) == Approx(2.0 * kWheelRadius).epsilon(0.05));
}

TEST_CASE("a robot at rest stays put and touches only the floor", "[world][contacts]") {
  World world(open_arena("test", 20.0, 20.0));
  world.add_robot(1, Pose2{5.0, 6.0, 0.4});
  run_for(world, 2.0);
  const Pose2 pose = *world.robot_pose(1);
  CHECK(pose.x_m == Approx(5.0).margin(0.002));
  CHECK(pose.y_m == Approx(6.0).margin(0.002));
  CHECK(pose.yaw_rad == Approx(0.4).margin(0.002));
  CHECK(world.take_contacts().empty());
  CHECK(world.time_s() == Approx(2.0));
  CHECK(world.step_count() == 500);
}

TEST_CASE("a robot driven into a wall stops at it and reports the contact", "[world][contacts]") {
  World world(open_arena("test", 20.0, 20.0));
  // facing the west wall, whose face is at x = 0.2
  world.add_robot(1, Pose2{2.0, 10.0, std::numbers::pi});
  world.set_wheel_speeds(1, 4.0, 4.0);
  run_for(world, 8.0);
  const auto contacts = world.take_contacts();
  bool touched_wall = false;
  for (const auto& contact : contacts) {
    const bool robot_wall = (contact.body_a_name == "robot_1" && contact.body_b_name == "wall_west") ||
                            (contact.body_b_name == "robot_1" && contact.body_a_name == "wall_west");
    touched_wall = touched_wall || robot_wall;
    CHECK((contact.body_a_name == "robot_1" || contact.body_b_name == "robot_1"));
  }
  CHECK(touched_wall);
  const Pose2 pose = *world.robot_pose(1);
  const picket::sim::VehicleLayout layout = picket::sim::pioneer_layout();
  const double front_m = layout.chassis_center_x_m + 0.5 * layout.length_m;
  CHECK(pose.x_m == Approx(0.2 + front_m).margin(0.02));
  CHECK(pose.y_m == Approx(10.0).margin(0.05));
  const BodyState& truth = body_named(world.bodies(), "robot_1");
  CHECK(std::hypot(truth.vx_m_s, truth.vy_m_s) < 0.02);
  // one contact event per pair per step
  for (std::size_t i = 1; i < contacts.size(); ++i) {
    const bool same = contacts[i].step == contacts[i - 1].step &&
                      contacts[i].body_a_name == contacts[i - 1].body_a_name &&
                      contacts[i].body_b_name == contacts[i - 1].body_b_name;
    CHECK_FALSE(same);
  }
  CHECK(world.contacts().empty());
}

TEST_CASE("a straight intruder waits, then moves at 0.11 m/s along its heading", "[world][intruder]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  Intruder intruder = intruder_at("green", Pose2{4.0, 8.0, 0.3}, picket::scenario::Color{0, 200, 0});
  intruder.motion.kind = MotionKind::kStraight;
  intruder.motion.heading_rad = 0.3;
  intruder.motion.speed_m_s = 0.11;
  intruder.motion.start_time_s = 2.0;
  scenario.intruders.push_back(intruder);
  World world(scenario);
  run_for(world, 1.9);
  const Pose2 before = *world.intruder_pose("green");
  CHECK(std::hypot(before.x_m - 4.0, before.y_m - 8.0) < 0.002);
  run_for(world, 2.1);  // now t = 4 s: well past the start and the acceleration
  const Pose2 from = *world.intruder_pose("green");
  run_for(world, 12.0);
  const Pose2 to = *world.intruder_pose("green");
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  CHECK(std::hypot(dx, dy) / 12.0 == Approx(0.11).epsilon(0.05));
  CHECK(std::atan2(dy, dx) == Approx(0.3).margin(0.02));
  const BodyState& truth = body_named(world.bodies(), "green");
  CHECK(truth.kind == BodyKind::kIntruder);
  CHECK(truth.color.g == 200);
  CHECK(truth.height_m == Approx(intruder.height_m));
}

TEST_CASE("a straight intruder stops at the arena's edge", "[world][intruder]") {
  Scenario scenario = open_arena("test", 6.0, 6.0);
  Intruder intruder = intruder_at("blue", Pose2{3.0, 3.0, 0.0});
  intruder.motion.kind = MotionKind::kStraight;
  intruder.motion.speed_m_s = 0.3;
  scenario.intruders.push_back(intruder);
  World world(scenario);
  run_for(world, 20.0);
  const BodyState& truth = body_named(world.bodies(), "blue");
  CHECK(truth.x_m > 4.5);
  CHECK(truth.x_m + 0.3 < 5.8);
  CHECK(std::hypot(truth.vx_m_s, truth.vy_m_s) < 0.01);
  CHECK(world.take_contacts().empty());
}

TEST_CASE("an override drives an intruder until it is cleared", "[world][intruder]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  Intruder intruder = intruder_at("blue", Pose2{5.0, 5.0, 0.0});  // still by default
  scenario.intruders.push_back(intruder);
  World world(scenario);
  REQUIRE(world.set_intruder_override("blue", 2.0, 2.0));
  CHECK(world.intruder_overridden("blue"));
  run_for(world, 3.0);
  const Pose2 driven = *world.intruder_pose("blue");
  CHECK(driven.x_m - 5.0 > 0.4);
  REQUIRE(world.clear_intruder_override("blue"));
  run_for(world, 1.0);  // the still script brakes it
  const Pose2 braked = *world.intruder_pose("blue");
  run_for(world, 2.0);
  const Pose2 later = *world.intruder_pose("blue");
  CHECK(std::hypot(later.x_m - braked.x_m, later.y_m - braked.y_m) < 0.002);
  CHECK_FALSE(world.set_intruder_override("nobody", 1.0, 1.0));
  CHECK_FALSE(world.clear_intruder_override("nobody"));
}

TEST_CASE("a waypoint intruder visits its waypoints and stops at the last", "[world][intruder]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  Intruder intruder = intruder_at("blue", Pose2{4.0, 4.0, 0.0});
  intruder.motion.kind = MotionKind::kWaypoints;
  intruder.motion.speed_m_s = 0.3;
  intruder.motion.loop = false;
  intruder.motion.waypoints = {{6.0, 4.0}, {6.0, 6.0}};
  scenario.intruders.push_back(intruder);
  World world(scenario);
  bool passed_first = false;
  for (int i = 0; i < 100; ++i) {
    run_for(world, 0.25);
    const Pose2 pose = *world.intruder_pose("blue");
    passed_first = passed_first || std::hypot(pose.x_m - 6.0, pose.y_m - 4.0) < 0.2;
  }
  const Pose2 end = *world.intruder_pose("blue");
  CHECK(passed_first);
  CHECK(std::hypot(end.x_m - 6.0, end.y_m - 6.0) < 0.2);
}

TEST_CASE("a wandering intruder keeps moving and stays inside the walls", "[world][intruder]") {
  Scenario scenario = open_arena("test", 8.0, 8.0);
  Intruder intruder = intruder_at("green", Pose2{4.0, 4.0, 0.0});
  intruder.motion.kind = MotionKind::kWander;
  intruder.motion.speed_m_s = 0.3;
  intruder.motion.turn_period_s = 3.0;
  intruder.motion.seed = 5;
  scenario.intruders.push_back(intruder);
  World world(scenario);
  double travelled_m = 0.0;
  Pose2 previous = *world.intruder_pose("green");
  for (int i = 0; i < 240; ++i) {
    run_for(world, 0.5);
    const Pose2 pose = *world.intruder_pose("green");
    travelled_m += std::hypot(pose.x_m - previous.x_m, pose.y_m - previous.y_m);
    previous = pose;
    CHECK(pose.x_m > 0.4);
    CHECK(pose.x_m < 7.6);
    CHECK(pose.y_m > 0.4);
    CHECK(pose.y_m < 7.6);
  }
  CHECK(travelled_m > 0.5 * 0.3 * 120.0);
}

TEST_CASE("a moving obstacle follows its waypoints and pushes a robot", "[world][obstacle]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  Obstacle mover = box_obstacle("cart", 5.0, 5.0, 0.6, 0.6, 0.8);
  mover.waypoints = {{9.0, 5.0}};
  mover.loop = false;
  mover.speed_m_s = 0.5;
  scenario.obstacles.push_back(mover);
  World world(scenario);
  world.add_robot(2, Pose2{7.0, 5.0, 0.0});
  run_for(world, 2.0);
  CHECK(body_named(world.bodies(), "cart").x_m == Approx(6.0).margin(0.01));
  CHECK(body_named(world.bodies(), "cart").vx_m_s == Approx(0.5).margin(0.01));
  run_for(world, 8.0);
  const BodyState& cart = body_named(world.bodies(), "cart");
  CHECK(cart.x_m == Approx(9.0).margin(0.01));
  CHECK(std::abs(cart.vx_m_s) < 1e-9);
  CHECK(body_named(world.bodies(), "robot_2").x_m > 9.0);  // pushed ahead of the cart
  bool pushed = false;
  for (const auto& contact : world.take_contacts()) {
    pushed = pushed || (contact.body_a_name == "cart" || contact.body_b_name == "cart");
  }
  CHECK(pushed);
}

TEST_CASE("a looping moving obstacle goes round its waypoints", "[world][obstacle]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  Obstacle mover = cylinder_obstacle("pillar", 4.0, 4.0, 0.3);
  mover.waypoints = {{6.0, 4.0}, {6.0, 6.0}};
  mover.speed_m_s = 1.0;
  scenario.obstacles.push_back(mover);
  World world(scenario);
  // 2 m to the first waypoint, 2 m to the second, 2 m back to the first, then 1 m up again
  run_for(world, 7.0);
  const BodyState& pillar = body_named(world.bodies(), "pillar");
  CHECK(pillar.x_m == Approx(6.0).margin(0.01));
  CHECK(pillar.y_m == Approx(5.0).margin(0.01));
  CHECK(pillar.shape == Shape::kCylinder);
}

TEST_CASE("free poses avoid walls, obstacles and bodies", "[world][spawn]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  scenario.obstacles.push_back(box_obstacle("crate", 10.0, 10.0, 2.0, 1.0, 1.0, std::numbers::pi / 4.0));
  scenario.spawn_points = {{10.0, 10.0, 0.0}, {3.0, 3.0, 0.0}, {5.0, 5.0, 0.0}};
  World world(scenario);
  const double r = picket::scenario::kPioneerFootprintRadius_m;
  CHECK_FALSE(world.is_pose_free(Pose2{10.0, 10.0, 0.0}, r));
  CHECK_FALSE(world.is_pose_free(Pose2{10.9, 10.9, 0.0}, r));  // along the rotated box's long axis
  CHECK(world.is_pose_free(Pose2{11.0, 9.0, 0.0}, r));         // beside it
  CHECK_FALSE(world.is_pose_free(Pose2{0.4, 5.0, 0.0}, r));    // in the west wall
  CHECK(world.is_pose_free(Pose2{0.6, 5.0, 0.0}, r));
  CHECK_FALSE(world.is_pose_free(Pose2{25.0, 5.0, 0.0}, r));   // outside the arena
  REQUIRE(world.free_spawn_point().has_value());
  CHECK(world.free_spawn_point()->x_m == 3.0);
  world.add_robot(7, *world.free_spawn_point());
  CHECK(world.free_spawn_point()->x_m == 5.0);
  CHECK_FALSE(world.is_pose_free(Pose2{3.2, 3.0, 0.0}, r));
  world.add_robot(8, *world.free_spawn_point());
  CHECK_FALSE(world.free_spawn_point().has_value());
  CHECK(world.robot_ids() == std::vector<std::uint32_t>{7, 8});
}

TEST_CASE("bad inputs are rejected with the offending field", "[world][errors]") {
  Scenario scenario = open_arena("test", 20.0, 20.0);
  scenario.physics.step_s = 0.0;
  CHECK_THROWS_WITH(World(scenario), Catch::Contains("step_s"));
  scenario = open_arena("test", 20.0, 20.0);
  Obstacle flat;
  flat.name = "flat";
  flat.height_m = -1.0;
  scenario.obstacles.push_back(flat);
  CHECK_THROWS_WITH(World(scenario), Catch::Contains("flat") && Catch::Contains("height_m"));
  World world(open_arena("test", 20.0, 20.0));
  world.add_robot(3, Pose2{2.0, 2.0, 0.0});
  CHECK_THROWS_WITH(world.add_robot(3, Pose2{4.0, 4.0, 0.0}), Catch::Contains("exists"));
  CHECK_THROWS_WITH(world.add_robot(4, Pose2{-1.0, 4.0, 0.0}), Catch::Contains("outside"));
  CHECK_FALSE(world.set_wheel_speeds(99, 1.0, 1.0));
  CHECK_FALSE(world.robot_pose(99).has_value());
  // a non-finite command never reaches ODE: it stops the wheels
  REQUIRE(world.set_wheel_speeds(3, std::nan(""), 1.0));
  run_for(world, 0.5);
  CHECK(std::isfinite(world.robot_pose(3)->x_m));
}

namespace {

// a busy world: robots, a wandering and a straight intruder, a moving obstacle, a crate
Scenario busy_scenario() {
  Scenario scenario = open_arena("test", 12.0, 12.0);
  scenario.obstacles.push_back(box_obstacle("crate", 6.0, 6.0, 1.0, 1.0, 1.0, 0.3));
  Obstacle cart = box_obstacle("cart", 3.0, 9.0, 0.5, 0.5);
  cart.waypoints = {{9.0, 9.0}, {9.0, 3.0}};
  cart.speed_m_s = 0.4;
  scenario.obstacles.push_back(cart);
  Intruder wanderer = intruder_at("green", Pose2{8.0, 4.0, 1.0});
  wanderer.motion.kind = MotionKind::kWander;
  wanderer.motion.speed_m_s = 0.3;
  wanderer.motion.turn_period_s = 2.0;
  scenario.intruders.push_back(wanderer);
  Intruder walker = intruder_at("blue", Pose2{2.0, 2.0, 0.0});
  walker.motion.kind = MotionKind::kStraight;
  walker.motion.heading_rad = 0.78;
  scenario.intruders.push_back(walker);
  return scenario;
}

std::vector<double> run_busy(double left_bias) {
  World world(busy_scenario());
  world.add_robot(1, Pose2{2.0, 6.0, 0.0});
  world.add_robot(2, Pose2{4.0, 4.0, 0.5});
  world.add_robot(3, Pose2{5.0, 6.2, 3.0});  // will hit the crate
  const auto steps = static_cast<long>(std::lround(10.0 / world.step_s()));
  for (long i = 0; i < steps; ++i) {
    if (i % 16 == 0) {  // a new command every 64 ms, as the robots send them
      const double t = world.time_s();
      world.set_wheel_speeds(1, 2.0 + std::sin(t) + left_bias, 2.0 - std::sin(t));
      world.set_wheel_speeds(2, 3.0, 1.0 + 0.5 * std::cos(2.0 * t));
      world.set_wheel_speeds(3, 2.6, 2.6);
    }
    world.step();
  }
  std::vector<double> poses;
  for (const BodyState& body : world.bodies()) {
    poses.insert(poses.end(), {body.x_m, body.y_m, body.yaw_rad, body.vx_m_s, body.vy_m_s, body.yaw_rate_rad_s});
  }
  return poses;
}

}  // namespace

TEST_CASE("two worlds driven alike stay bit-identical", "[world][determinism]") {
  const std::vector<double> first = run_busy(0.0);
  const std::vector<double> second = run_busy(0.0);
  REQUIRE(first.size() == second.size());
  CHECK(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)) == 0);
  const std::vector<double> other = run_busy(1e-6);
  CHECK(std::memcmp(first.data(), other.data(), first.size() * sizeof(double)) != 0);
}

TEST_CASE("a moved world keeps working", "[world]") {
  World original(open_arena("test", 20.0, 20.0));
  original.add_robot(1, Pose2{5.0, 5.0, 0.0});
  World moved(std::move(original));
  moved.set_wheel_speeds(1, 2.0, 2.0);
  run_for(moved, 1.0);
  CHECK(moved.robot_pose(1)->x_m > 5.1);
}

namespace {

// a column driving west into the wall: each robot pushes the one ahead (not perfectly lined
// up: an exactly symmetric stack makes rows of the exact LCP exactly degenerate)
void build_jam(World& world, int count) {
  for (int i = 0; i < count; ++i) {
    world.add_robot(static_cast<std::uint32_t>(i + 1),
                    Pose2{0.8 + 0.5 * i, 10.0 + 0.01 * i, std::numbers::pi + 0.003 * i});
    world.set_wheel_speeds(static_cast<std::uint32_t>(i + 1), 3.0, 3.0);
  }
}

}  // namespace

TEST_CASE("a jam of touching robots switches to the iterative solver and stays sane", "[world][solver]") {
  World world(open_arena("test", 20.0, 20.0));
  const int count = 6;
  build_jam(world, count);
  run_for(world, 6.0);
  CHECK(world.quick_steps() > 0);
  double previous_x = -1.0;
  for (int i = 0; i < count; ++i) {
    const Pose2 pose = *world.robot_pose(static_cast<std::uint32_t>(i + 1));
    CHECK(pose.x_m > previous_x + 0.4);  // still in order, none pushed through another
    CHECK(pose.y_m == Approx(10.0).margin(0.3));
    previous_x = pose.x_m;
  }
}

TEST_CASE("the iterative solver is deterministic too", "[world][solver][determinism]") {
  World first(open_arena("test", 20.0, 20.0));
  World second(open_arena("test", 20.0, 20.0));
  build_jam(first, 5);
  build_jam(second, 5);
  run_for(first, 4.0);
  run_for(second, 4.0);
  REQUIRE(first.quick_steps() > 0);
  for (std::uint32_t id = 1; id <= 5; ++id) {
    const Pose2 a = *first.robot_pose(id);
    const Pose2 b = *second.robot_pose(id);
    CHECK(std::memcmp(&a, &b, sizeof a) == 0);
  }
}

TEST_CASE("a hard reversal at full speed does not tip the base", "[world][drive]") {
  World world(open_arena("test", 20.0, 20.0));
  world.add_robot(1, Pose2{10.0, 10.0, 0.0});
  const double max = world.scenario().physics.max_wheel_speed_rad_s;
  world.set_wheel_speeds(1, max, max);
  run_for(world, 2.0);
  world.set_wheel_speeds(1, -max, -max);
  run_for(world, 2.0);
  const BodyState& truth = body_named(world.bodies(), "robot_1");
  CHECK(truth.vx_m_s == Approx(-max * kWheelRadius).epsilon(0.05));
  CHECK(truth.yaw_rad == Approx(0.0).margin(0.01));
  CHECK(std::abs(truth.vy_m_s) < 0.01);
}
