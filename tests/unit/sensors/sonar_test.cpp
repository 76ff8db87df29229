// the sonar ring: ranges to walls met head-on, no echo beyond the incidence limit or the range,
// side sonars, other bodies, noise; every world is built inline
#include <picket/sim/sensors.hpp>
#include <picket/sim/world.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "world_builders.hpp"

namespace {

using picket::scenario::Scenario;
using picket::sim::kPioneerSonars;
using picket::sim::Pose2;
using picket::sim::Sonar;
using picket::sim::SonarScan;
using picket::sim::World;
using picket::test::box_obstacle;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kCentre = 15.0;  // the robot stands in the middle of a 30 m arena: walls 15 m away

// a 30 x 30 arena with a 10 m long slab whose near face is `distance_m` ahead of (15, 15)
Scenario wall_ahead(double distance_m) {
  Scenario scenario = picket::test::open_arena("sonar", 30.0, 30.0);
  scenario.obstacles.push_back(box_obstacle("slab", kCentre + distance_m + 0.1, kCentre, 0.2, 10.0));
  return scenario;
}

SonarScan scan_once(const Scenario& scenario, const Pose2& pose) {
  World world(scenario);
  world.add_robot(1, pose);
  world.step();
  Sonar sonar(scenario.sonar);
  return sonar.scan(world, 1);
}

// the nearest cone ray of sonar `index` toward a wall face perpendicular to x at `face_x` (robot yaw 0)
double expected_front_range(std::size_t index, double face_x) {
  const auto& mount = kPioneerSonars[index];
  const double nearest_offset_deg = std::max(0.0, std::abs(mount.angle_deg) - 7.5);
  return (face_x - (kCentre + mount.x_m)) / std::cos(nearest_offset_deg * kDeg);
}

}  // namespace

TEST_CASE("cone rays spread evenly over the cone", "[sonar]") {
  const auto five = picket::sim::cone_ray_offsets_rad(5, 7.5);
  REQUIRE(five.size() == 5);
  CHECK(five[0] == Approx(-7.5 * kDeg));
  CHECK(five[1] == Approx(-3.75 * kDeg));
  CHECK(five[2] == Approx(0.0).margin(1e-15));
  CHECK(five[4] == Approx(7.5 * kDeg));
  CHECK(picket::sim::cone_ray_offsets_rad(1, 7.5) == std::vector<double>{0.0});
  CHECK(picket::sim::cone_ray_offsets_rad(0, 7.5).size() == 1);
}

TEST_CASE("an echo returns only within the incidence limit", "[sonar]") {
  const std::array<double, 3> normal{-1.0, 0.0, 0.0};
  const auto ray = [](double deg) { return std::array<double, 3>{std::cos(deg * kDeg), std::sin(deg * kDeg), 0.0}; };
  CHECK(picket::sim::echo_returns(ray(0.0), normal, 22.5));
  CHECK(picket::sim::echo_returns(ray(22.5), normal, 22.5));
  CHECK_FALSE(picket::sim::echo_returns(ray(22.6), normal, 22.5));
  CHECK(picket::sim::echo_returns(ray(-20.0), {1.0, 0.0, 0.0}, 22.5));  // either normal sign
}

TEST_CASE("a wall ahead gives its range on the front sonars", "[sonar]") {
  const double distance = 2.0;
  const SonarScan scan = scan_once(wall_ahead(distance), Pose2{kCentre, kCentre, 0.0});
  const double face_x = kCentre + distance;
  CHECK(scan[3] == Approx(expected_front_range(3, face_x)).margin(0.02));
  CHECK(scan[4] == Approx(expected_front_range(4, face_x)).margin(0.02));
  CHECK(scan[3] == Approx(scan[4]).margin(1e-9));
  CHECK(scan[2] == Approx(expected_front_range(2, face_x)).margin(0.02));  // its edge ray at 22.5 deg
  CHECK(std::isinf(scan[1]));  // 42.5-57.5 deg off the normal
  CHECK(std::isinf(scan[6]));
  CHECK(std::isinf(scan[0]));  // nothing beside the robot
  CHECK(std::isinf(scan[7]));
}

TEST_CASE("a wall met beyond 22.5 degrees of incidence gives no echo", "[sonar]") {
  // turned 45 deg left: so3 meets the wall at 47.5-62.5 deg, so4 at 27.5-42.5, so5 at 7.5-22.5
  const SonarScan scan = scan_once(wall_ahead(2.0), Pose2{kCentre, kCentre, 45.0 * kDeg});
  CHECK(std::isinf(scan[3]));
  CHECK(std::isinf(scan[4]));
  CHECK(std::isfinite(scan[5]));
  CHECK(std::isfinite(scan[6]));  // -50 + 45 = -5 deg: head-on
}

TEST_CASE("nothing within the maximum range gives no echo", "[sonar]") {
  const SonarScan far = scan_once(wall_ahead(5.5), Pose2{kCentre, kCentre, 0.0});
  for (const double range : far) CHECK(std::isinf(range));
  const SonarScan near_limit = scan_once(wall_ahead(4.9), Pose2{kCentre, kCentre, 0.0});
  CHECK(near_limit[3] == Approx(expected_front_range(3, kCentre + 4.9)).margin(0.02));
}

TEST_CASE("a side sonar sees a side wall", "[sonar]") {
  Scenario scenario = wall_ahead(20.0);  // slab out of the way (outside the arena's 5 m reach)
  scenario.obstacles.clear();
  scenario.obstacles.push_back(box_obstacle("left_wall", kCentre, kCentre + 1.0 + 0.1, 10.0, 0.2));
  const SonarScan scan = scan_once(scenario, Pose2{kCentre, kCentre, 0.0});
  CHECK(scan[0] == Approx(1.0 - kPioneerSonars[0].y_m).margin(0.02));
  CHECK(std::isinf(scan[7]));
  // and the right one when the robot turns round
  const SonarScan turned = scan_once(scenario, Pose2{kCentre, kCentre, std::numbers::pi});
  CHECK(turned[7] == Approx(1.0 - kPioneerSonars[0].y_m).margin(0.02));
  CHECK(std::isinf(turned[0]));
}

TEST_CASE("readings closer than the minimum range clamp to it", "[sonar]") {
  const SonarScan scan = scan_once(wall_ahead(0.24), Pose2{kCentre, kCentre, 0.0});
  CHECK(scan[3] == Approx(0.1));
  CHECK(scan[4] == Approx(0.1));
}

TEST_CASE("sonars see other robots and pillars but not their own robot", "[sonar]") {
  Scenario scenario = wall_ahead(20.0);
  scenario.obstacles.clear();
  scenario.obstacles.push_back(picket::test::cylinder_obstacle("pillar", kCentre, kCentre - 2.0, 0.3));  // right
  World world(scenario);
  world.add_robot(1, Pose2{kCentre, kCentre, 0.0});
  world.add_robot(2, Pose2{kCentre + 1.5, kCentre, 0.0});  // ahead, facing away
  world.step();
  Sonar sonar(scenario.sonar);
  const SonarScan scan = sonar.scan(world, 1);
  const double rear_face = kCentre + 1.5 - 0.5 * picket::scenario::kPioneerLength_m;
  CHECK(scan[3] == Approx(expected_front_range(3, rear_face)).margin(0.02));
  // so7 looks straight at the pillar's near side, 2 m - 0.3 m away less its 0.14 m offset
  CHECK(scan[7] == Approx(2.0 - 0.3 + kPioneerSonars[7].y_m).margin(0.02));
  const SonarScan nobody = sonar.scan(world, 99);
  for (const double range : nobody) CHECK(std::isinf(range));
}

TEST_CASE("sonar noise changes readings and is reproducible from its seed", "[sonar]") {
  Scenario scenario = wall_ahead(2.0);
  World world(scenario);
  world.add_robot(1, Pose2{kCentre, kCentre, 0.0});
  world.add_robot(2, Pose2{kCentre, kCentre - 3.0, 0.0});
  world.step();
  Sonar clean(scenario.sonar);
  scenario.sonar.noise = true;
  Sonar noisy_a(scenario.sonar);
  Sonar noisy_b(scenario.sonar);
  scenario.sonar.seed += 1;
  Sonar noisy_other(scenario.sonar);
  const SonarScan truth = clean.scan(world, 1);
  bool changed = false;
  bool other_differs = false;
  for (int frame = 0; frame < 20; ++frame) {
    const SonarScan a = noisy_a.scan(world, 1);
    const SonarScan b = noisy_b.scan(world, 1);
    const SonarScan c = noisy_other.scan(world, 1);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isinf(truth[i])) {
        CHECK(std::isinf(a[i]));
        continue;
      }
      CHECK(a[i] == b[i]);
      changed = changed || a[i] != truth[i];
      other_differs = other_differs || a[i] != c[i];
      CHECK(std::abs(a[i] - truth[i]) < 6.0 * 0.01 * truth[i]);  // sigma = 1 % of the range
    }
  }
  CHECK(changed);
  CHECK(other_differs);
  // each robot has its own stream: robot 2's readings do not shift robot 1's
  Sonar noisy_c(scenario.sonar);
  Sonar noisy_d(scenario.sonar);
  noisy_d.scan(world, 2);
  CHECK(noisy_c.scan(world, 1) == noisy_d.scan(world, 1));
}

TEST_CASE("a sonar array reads the robots of its world", "[sonar]") {
  const Scenario scenario = wall_ahead(2.0);
  World world(scenario);
  world.add_robot(5, Pose2{kCentre, kCentre, 0.0});
  world.step();
  picket::sim::SonarArray sonars(world);
  const SonarScan scan = sonars.scan(5);
  CHECK(scan[3] == Approx(expected_front_range(3, kCentre + 2.0)).margin(0.02));
}
