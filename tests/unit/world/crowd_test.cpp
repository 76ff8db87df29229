// a world of 50,000 static obstacles: built and stepped in linear time (ODE's hash space clears an n x n
// bit matrix on every collide, so only the static geoms near a vehicle take part in a step), and a robot
// among them moves exactly as it does in a world without the far ones
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "world_builders.hpp"

namespace {

using picket::scenario::Scenario;
using picket::sim::Pose2;
using picket::sim::World;
using picket::test::box_obstacle;
using picket::test::open_arena;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// a 500 m arena with a 0.4 m crate at (5, 3), and with `crowd` 0.3 m boxes on a 2 m lattice that leaves the
// corridor y = 3 free (its rows stand at y = 2 and y = 4)
Scenario crowded(int crowd) {
  Scenario s = open_arena("crowd", 500.0, 500.0);
  s.obstacles.push_back(box_obstacle("crate", 5.0, 3.0, 0.4, 0.4));
  for (int i = 0; i < crowd; ++i) {
    const int col = i % 224, row = i / 224;
    s.obstacles.push_back(box_obstacle("b" + std::to_string(i), 2.0 + 2.0 * col, 2.0 + 2.0 * row, 0.3, 0.3));
  }
  return s;
}

constexpr double kStepBudget_s = 10.0;  // wall seconds all the steps may take

struct Drive {
  std::vector<double> trace;  // x, y, yaw of robot 1 after every step
  bool hit_crate{false};
  double step_wall_s{0.0};    // wall seconds for all the steps
};

// robot 1 drives east along the corridor into the crate for `steps` physics steps
Drive drive_into_crate(World& world, int steps) {
  world.add_robot(1, Pose2{3.0, 3.0, 0.0});
  world.set_wheel_speeds(1, 4.0, 4.0);
  Drive d;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    // a return of the quadratic step (seconds each at 50k) fails in seconds, not hours
    if (seconds_since(t0) > kStepBudget_s) break;
    world.step();
    const Pose2 p = *world.robot_pose(1);
    d.trace.insert(d.trace.end(), {p.x_m, p.y_m, p.yaw_rad});
  }
  d.step_wall_s = seconds_since(t0);
  for (const auto& c : world.take_contacts()) {
    d.hit_crate = d.hit_crate || c.body_a_name == "crate" || c.body_b_name == "crate";
  }
  return d;
}

}  // namespace

TEST_CASE("50,000 static obstacles: built and stepped in linear time, physics as without them",
          "[world][scale]") {
  constexpr int kSteps = 2000;  // 8 s at the default 4 ms step: the robot reaches the crate (1.6 m ahead)
  World alone(crowded(0));
  const Drive reference = drive_into_crate(alone, kSteps);
  REQUIRE(reference.hit_crate);

  const auto built = std::chrono::steady_clock::now();
  World world(crowded(50'000));
  const double build_s = seconds_since(built);
  const Drive crowded_run = drive_into_crate(world, kSteps);
  INFO("built in " << build_s << " s; " << kSteps << " steps in " << crowded_run.step_wall_s << " s (alone "
                   << reference.step_wall_s << " s)");
  // measured 0.3 s to build and 0.5 s for the steps on a loaded 2-core box; before, the name check made the
  // build quadratic (26 s) and every step cleared 312 MB (about 10 s a step): the bounds catch a return
  CHECK(build_s < 10.0);
  CHECK(crowded_run.step_wall_s < kStepBudget_s);
  CHECK(crowded_run.hit_crate);
  // the same contacts in the same order: bit for bit the same motion
  REQUIRE(crowded_run.trace.size() == reference.trace.size());
  CHECK(std::memcmp(crowded_run.trace.data(), reference.trace.data(), reference.trace.size() * sizeof(double)) == 0);
}
