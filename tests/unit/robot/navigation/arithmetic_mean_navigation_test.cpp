// Algorithm 1 on constructed sonar scans: every rule of SEED.md, at its edges
#include "picket/robot/arithmetic_mean_navigation.hpp"

#include <catch2/catch.hpp>

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

using test::kNoEcho;
using test::range_for_raw;
using test::scan_from_raw;

constexpr double kCruise = 0.5 * 5.24;  // thesis line 69
constexpr double kTurnFast = kCruise + 0.5;
constexpr double kTurnSlow = kCruise - 0.5;

NavigationResult run(const std::array<int, kSonarCount>& raw) {
  return navigate(scan_from_raw(raw), NavigationConfig{}, DriveConfig{});
}

NavigationResult run_raw(const std::array<double, kSonarCount>& raw) {
  return navigate_raw(raw, NavigationConfig{}, DriveConfig{});
}

// the defaults come from picket/thesis/constants.hpp; these are the thesis's C code's own numbers
TEST_CASE("Algorithm 1's defaults are the thesis's numbers", "[navigation]") {
  constexpr NavigationConfig nav;
  STATIC_REQUIRE(nav.sonar_max_value == 1024.0);    // MAX_SENSOR_VALUE, Fig. 14 line 18
  STATIC_REQUIRE(nav.sonar_max_range_m == 5.0);     // line 124
  STATIC_REQUIRE(nav.obstacle_trigger_m == 3.2);    // line 130
  STATIC_REQUIRE(nav.balance_band_m == 0.015);      // lines 133, 136
  STATIC_REQUIRE(nav.no_obstacle_raw == 700.0);     // lines 141-149
  constexpr DriveConfig drive;
  STATIC_REQUIRE(drive.max_wheel_speed_rad_s == 5.24);  // MAX_SPEED, Fig. 14 line 21
  STATIC_REQUIRE(drive.cruise_fraction == 0.5);         // line 69
  STATIC_REQUIRE(drive.turn_delta_rad_s == 0.5);        // lines 133-138
}

TEST_CASE("sonar raw value follows the Webots lookup 1024 at 0 m to 0 at 5 m", "[navigation]") {
  const NavigationConfig config;
  CHECK(sonar_raw_value(0.0, config) == 1024.0);
  CHECK(sonar_raw_value(2.5, config) == 512.0);
  CHECK(sonar_raw_value(5.0, config) == 0.0);
  CHECK(sonar_raw_value(7.0, config) == 0.0);
  CHECK(sonar_raw_value(kNoEcho, config) == 0.0);
  CHECK(sonar_raw_value(std::nan(""), config) == 0.0);
  CHECK(sonar_raw_value(-0.3, config) == 1024.0);
  CHECK(sonar_raw_value(range_for_raw(700), config) == 700.0);
  CHECK(sonar_raw_value(range_for_raw(699), config) == 699.0);
}

TEST_CASE("no obstacle anywhere: 5 m both sides, cruise, pursuit allowed", "[navigation]") {
  const NavigationResult r = run({0, 0, 0, 0, 0, 0, 0, 0});
  CHECK(r.distance_left_m == 5.0);
  CHECK(r.distance_right_m == 5.0);
  CHECK(r.set_point_m == 5.0);
  CHECK(r.branch == NavigationBranch::kClear);
  CHECK_FALSE(r.obstacle_mode);
  CHECK(r.wheels.left_rad_s == Approx(kCruise));
  CHECK(r.wheels.right_rad_s == Approx(kCruise));
}

TEST_CASE("obstacle on the left only: turn right", "[navigation]") {
  // raw 819 on so0..so3: dL = 5 (1 - 819/1024) = 1.0010, dR = 5, P = 3.0005 < 3.2, P - dL = 2.0
  const NavigationResult r = run({819, 819, 819, 819, 0, 0, 0, 0});
  CHECK(r.distance_left_m == Approx(5.0 * (1.0 - 819.0 / 1024.0)));
  CHECK(r.distance_right_m == 5.0);
  CHECK(r.set_point_m < 3.2);
  CHECK(r.branch == NavigationBranch::kTurnRight);
  CHECK(r.obstacle_mode);
  CHECK(r.wheels.left_rad_s == Approx(kTurnFast));
  CHECK(r.wheels.right_rad_s == Approx(kTurnSlow));
}

TEST_CASE("obstacle on the right only: turn left", "[navigation]") {
  const NavigationResult r = run({0, 0, 0, 0, 819, 819, 819, 819});
  CHECK(r.distance_left_m == 5.0);
  CHECK(r.branch == NavigationBranch::kTurnLeft);
  CHECK(r.obstacle_mode);
  CHECK(r.wheels.left_rad_s == Approx(kTurnSlow));
  CHECK(r.wheels.right_rad_s == Approx(kTurnFast));
}

TEST_CASE("obstacles on both sides at the same distance: straight at cruise", "[navigation]") {
  const NavigationResult r = run({819, 819, 819, 819, 819, 819, 819, 819});
  CHECK(r.set_point_m == Approx(r.distance_left_m));
  CHECK(r.set_point_m < 3.2);
  CHECK(r.branch == NavigationBranch::kStraight);
  CHECK(r.obstacle_mode);
  CHECK(r.wheels.left_rad_s == Approx(kCruise));
  CHECK(r.wheels.right_rad_s == Approx(kCruise));
}

TEST_CASE("a side mean counts only the sensors that see something", "[navigation]") {
  // left: so0 = 614, so1 = 819, so2/so3 silent -> mean (614 + 819) / 2, not / 4; right silent -> 5 m
  const NavigationResult r = run({614, 819, 0, 0, 0, 0, 0, 0});
  CHECK(r.mean_raw_left == 716.5);
  CHECK(r.mean_raw_right == 0.0);
  CHECK(r.distance_left_m == Approx(5.0 * (1.0 - 716.5 / 1024.0)));
  CHECK(r.distance_right_m == 5.0);
}

TEST_CASE("raw values are truncated to int before averaging, as the thesis's int arrays do",
          "[navigation]") {
  const NavigationResult r = run_raw({700.9, 0.0, 0.0, 0.0, 0.6, 0.0, 0.0, 0.0});
  CHECK(r.mean_raw_left == 700.0);
  // 0.6 truncates to 0: the right side then sees nothing
  CHECK(r.mean_raw_right == 0.0);
  CHECK(r.distance_right_m == 5.0);
  // the 700 test uses the double value
  CHECK(r.obstacle_mode);
  CHECK_FALSE(run_raw({699.99, 0, 0, 0, 0, 0, 0, 0}).obstacle_mode);
}

TEST_CASE("balance band: one raw unit inside and outside +-0.015 m", "[navigation]") {
  // with all four sensors of a side equal, P - dL = (dR - dL) / 2 = 5 (aL - aR) / 2048:
  // a difference of 6 gives 0.01465 (inside), 7 gives 0.01709 (outside)
  SECTION("left nearer by 6: inside the band, straight") {
    const NavigationResult r = run({800, 800, 800, 800, 794, 794, 794, 794});
    CHECK(r.set_point_m - r.distance_left_m == Approx(6.0 * 5.0 / 2048.0));
    CHECK(r.set_point_m - r.distance_left_m < 0.015);
    CHECK(r.branch == NavigationBranch::kStraight);
    CHECK(r.wheels.left_rad_s == Approx(kCruise));
  }
  SECTION("left nearer by 7: outside the band, turn right") {
    const NavigationResult r = run({800, 800, 800, 800, 793, 793, 793, 793});
    CHECK(r.set_point_m - r.distance_left_m > 0.015);
    CHECK(r.branch == NavigationBranch::kTurnRight);
  }
  SECTION("right nearer by 6: inside, straight") {
    const NavigationResult r = run({794, 794, 794, 794, 800, 800, 800, 800});
    CHECK(r.set_point_m - r.distance_left_m > -0.015);
    CHECK(r.branch == NavigationBranch::kStraight);
  }
  SECTION("right nearer by 7: outside, turn left") {
    const NavigationResult r = run({793, 793, 793, 793, 800, 800, 800, 800});
    CHECK(r.set_point_m - r.distance_left_m < -0.015);
    CHECK(r.branch == NavigationBranch::kTurnLeft);
  }
}

TEST_CASE("set point just below / above 3.2 m", "[navigation]") {
  // P = 5 - 5 (aL + aR) / 2048 < 3.2  <=>  aL + aR > 737.28
  SECTION("aL + aR = 738: P = 3.1982, steering applies") {
    const NavigationResult r = run({400, 0, 0, 0, 338, 0, 0, 0});
    CHECK(r.set_point_m == Approx(5.0 - 5.0 * 738.0 / 2048.0));
    CHECK(r.set_point_m < 3.2);
    CHECK(r.branch == NavigationBranch::kTurnRight);
    CHECK_FALSE(r.obstacle_mode);  // steering below 3.2 and pursuit can both be on
    CHECK(r.wheels.left_rad_s == Approx(kTurnFast));
  }
  SECTION("aL + aR = 737: P = 3.2007, no steering, cruise") {
    const NavigationResult r = run({400, 0, 0, 0, 337, 0, 0, 0});
    CHECK(r.set_point_m > 3.2);
    CHECK(r.branch == NavigationBranch::kClear);
    CHECK(r.wheels.left_rad_s == Approx(kCruise));
    CHECK(r.wheels.right_rad_s == Approx(kCruise));
  }
}

TEST_CASE("raw 699 is no obstacle, raw 700 is an obstacle", "[navigation]") {
  for (std::size_t sensor = 0; sensor < kSonarCount; ++sensor) {
    std::array<int, kSonarCount> raw{};
    raw[sensor] = 699;
    CHECK_FALSE(run(raw).obstacle_mode);
    raw[sensor] = 700;
    CHECK(run(raw).obstacle_mode);
  }
}

TEST_CASE("P >= 3.2 with one raw >= 700: the thesis keeps cruising straight", "[navigation]") {
  // so3 = 737 alone: dL = 1.40, dR = 5, P = 3.2007 >= 3.2 (lines 130-140 do nothing) while
  // find_target (lines 141-149) is false: obstacle mode, line 69's cruise on both wheels
  const NavigationResult r = run({0, 0, 0, 737, 0, 0, 0, 0});
  CHECK(r.set_point_m >= 3.2);
  CHECK(r.obstacle_mode);
  CHECK(r.branch == NavigationBranch::kClear);
  CHECK(r.wheels.left_rad_s == Approx(kCruise));
  CHECK(r.wheels.right_rad_s == Approx(kCruise));
}

TEST_CASE("navigation constants are the thesis's and are configurable", "[navigation]") {
  const NavigationConfig config;
  CHECK(config.sonar_max_value == 1024.0);
  CHECK(config.sonar_max_range_m == 5.0);
  CHECK(config.obstacle_trigger_m == 3.2);
  CHECK(config.balance_band_m == 0.015);
  CHECK(config.no_obstacle_raw == 700.0);
  DriveConfig fast;
  fast.max_wheel_speed_rad_s = 10.0;
  const NavigationResult r = navigate(scan_from_raw({0, 0, 0, 0, 0, 0, 0, 0}), config, fast);
  CHECK(r.wheels.left_rad_s == Approx(5.0));
  CHECK(to_string(NavigationBranch::kTurnLeft) == "turn_left");
}

}  // namespace
}  // namespace picket::robot
