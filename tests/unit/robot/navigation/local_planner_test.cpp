// the picket policy's local planner and wedge escape on constructed obstacle points and scans
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "picket/robot/explorer.hpp"
#include "picket/robot/local_planner.hpp"
#include "picket/robot/wedge_escape.hpp"

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

constexpr double kPi = std::numbers::pi;

// the body and sonar ring come from picket/thesis/constants.hpp: the numbers, bit for bit, the planner was
// tuned with (the Pioneer 3-DX's as SEED.md gives them) and the sim's sonar casts from
TEST_CASE("the planner's body geometry and sonar ring are the Pioneer's", "[navigation]") {
  constexpr BodyGeometry body;
  STATIC_REQUIRE(body.wheel_radius_m == 0.0975);
  STATIC_REQUIRE(body.axle_track_m == 0.33);
  STATIC_REQUIRE(body.front_m == 0.225);
  STATIC_REQUIRE(body.rear_m == 0.225);
  STATIC_REQUIRE(body.half_width_m == 0.19);
  constexpr std::array<std::array<double, 2>, kSonarCount> xy{{{0.061, 0.140}, {0.110, 0.121}, {0.146, 0.079},
                                                              {0.164, 0.028}, {0.164, -0.028}, {0.146, -0.079},
                                                              {0.110, -0.121}, {0.061, -0.140}}};
  constexpr std::array<double, kSonarCount> deg{90.0, 50.0, 30.0, 10.0, -10.0, -30.0, -50.0, -90.0};
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    CHECK(body.sonar_xy_m[i] == xy[i]);
    CHECK(kSonarHeadingDeg[i] == deg[i]);
  }
}

// a wall across the robot's path `distance_m` ahead of the origin, from y = -half to +half
std::vector<LocalPoint> wall_ahead(double distance_m, double half_m = 3.0) {
  std::vector<LocalPoint> pts;
  for (double y = -half_m; y <= half_m + 1e-9; y += 0.1) pts.push_back({distance_m, y});
  return pts;
}

// a scan whose front sonars see a wall `d` ahead (perpendicular), the sides nothing
SonarScan scan_wall(double d) {
  SonarScan s;
  const BodyGeometry body;
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    const double h = kSonarHeadingDeg[i] * kPi / 180.0;
    const double r = (d - body.sonar_xy_m[i][0]) / std::cos(h);
    s.range_m[i] = std::abs(kSonarHeadingDeg[i]) < 40.0 ? r : test::kNoEcho;
  }
  return s;
}

}  // namespace

TEST_CASE("planner: open space toward the goal drives at the wanted speed and turns toward it", "[navigation]") {
  const PlannedMotion m = plan_motion({}, 0.3, 0.3, 0.0, BodyGeometry{}, PlannerConfig{});
  CHECK_FALSE(m.blocked);
  CHECK(m.heading_rad == Approx(0.3));
  CHECK(m.turn_rad_s > 0.0);
  CHECK(m.speed_m_s > 0.2);
}

TEST_CASE("planner: a wall straight ahead (equal left and right) is never driven into", "[navigation]") {
  const BodyGeometry body;
  const PlannerConfig config;
  for (double d : {0.35, 0.5, 0.7}) {
    INFO("wall at " << d << " m");
    const PlannedMotion m = plan_motion(wall_ahead(d), 0.0, 0.4, 0.0, body, config);
    CHECK(m.speed_m_s < 0.02);            // no forward push
    CHECK(std::abs(m.turn_rad_s) > 0.5);  // it turns away instead, to one side
    CHECK(std::abs(m.heading_rad) > 0.8);
  }
  // farther away it slows down as the clearance runs out
  const PlannedMotion far = plan_motion(wall_ahead(2.0), 0.0, 0.4, 0.0, body, config);
  const PlannedMotion near = plan_motion(wall_ahead(1.1), 0.0, 0.4, 0.0, body, config);
  CHECK(far.speed_m_s > near.speed_m_s);
}

TEST_CASE("planner: an obstacle on the goal line is passed on its open side", "[navigation]") {
  // a box 1.2 m ahead from y = -0.1 to +0.6: going right of it is shorter
  std::vector<LocalPoint> pts;
  for (double y = -0.1; y <= 0.6; y += 0.05) pts.push_back({1.2, y});
  const PlannedMotion m = plan_motion(pts, 0.0, 0.3, 0.0, BodyGeometry{}, PlannerConfig{});
  CHECK(m.heading_rad < -0.1);
  CHECK(m.clearance_m > 0.55);
}

TEST_CASE("planner: a goal closer than the standoff reverses, unless something is behind", "[navigation]") {
  const PlannedMotion back = plan_motion({}, 0.1, -0.15, 0.0, BodyGeometry{}, PlannerConfig{});
  CHECK(back.speed_m_s < -0.1);
  const PlannedMotion blocked = plan_motion({{-0.3, 0.0}}, 0.1, -0.15, 0.0, BodyGeometry{}, PlannerConfig{});
  CHECK(blocked.speed_m_s == Approx(0.0));
}

TEST_CASE("wheels_for: forward speed and turn to wheel speeds within the limit", "[navigation]") {
  const BodyGeometry body;
  const WheelCommand straight = wheels_for(0.0975, 0.0, body, 5.24);
  CHECK(straight.left_rad_s == Approx(1.0));
  CHECK(straight.right_rad_s == Approx(1.0));
  const WheelCommand spin = wheels_for(0.0, 1.0, body, 5.24);
  CHECK(spin.left_rad_s < 0.0);
  CHECK(spin.right_rad_s == Approx(-spin.left_rad_s));
  const WheelCommand fast = wheels_for(5.0, 1.0, body, 5.24);
  CHECK(std::max(std::abs(fast.left_rad_s), std::abs(fast.right_rad_s)) == Approx(5.24));
}

TEST_CASE("escape: pushing against a wall ahead for a second backs off, then turns toward the open side",
          "[navigation]") {
  const BodyGeometry body;
  const PlannerConfig planner;
  WedgeEscape escape;
  // a box 0.3 m ahead, across the left of the front; the left side has an obstacle, the right is open
  std::vector<LocalPoint> pts;
  for (double y = -0.1; y <= 0.4; y += 0.05) pts.push_back({0.3, y});
  for (double x = -0.5; x <= 0.3; x += 0.1) pts.push_back({x, 0.45});
  const SonarScan scan = scan_wall(0.3);
  const Pose stuck{1.0, 1.0, 0.0};
  double t = 0.0;
  std::optional<EscapeCommand> cmd;
  // the robot asks to drive forward and does not move
  for (int k = 0; k < 20 && !cmd; ++k, t += 0.064) {
    cmd = escape.update(t, true, stuck, scan, pts, 0.0, body, planner);
    if (!cmd) escape.commanded(0.3, 0.0);
  }
  REQUIRE(cmd);
  CHECK(t <= 1.2);  // within about a second
  CHECK(cmd->speed_m_s < 0.0);   // backing off
  CHECK(cmd->turn_rad_s < 0.0);  // turning right, toward the open side
  CHECK(escape.escapes() == 1);
  // after the back-off it turns in place toward the same side, then hands back
  bool turned = false;
  bool ended = false;
  for (int k = 0; k < 60 && !ended; ++k, t += 0.064) {
    auto c = escape.update(t, true, stuck, scan, pts, 0.0, body, planner);
    if (!c) {
      ended = true;
    } else if (c->speed_m_s == 0.0) {
      turned = true;
      CHECK(c->turn_rad_s < 0.0);
    }
  }
  CHECK(turned);
  CHECK(ended);
}

TEST_CASE("escape: a robot that moves, or does not ask to move, is not wedged", "[navigation]") {
  const BodyGeometry body;
  const PlannerConfig planner;
  WedgeEscape escape;
  const SonarScan scan = test::clear_scan();
  double x = 0.0;
  for (int k = 0; k < 40; ++k) {
    CHECK_FALSE(escape.update(0.064 * k, true, {x, 0.0, 0.0}, scan, {}, 0.0, body, planner));
    escape.commanded(0.3, 0.0);
    x += 0.3 * 0.064;
  }
  WedgeEscape holding;
  for (int k = 0; k < 40; ++k) {
    CHECK_FALSE(holding.update(0.064 * k, true, {0.0, 0.0, 0.0}, scan, {}, 0.0, body, planner));
    holding.commanded(0.0, 0.0);
  }
}

TEST_CASE("escape: a sonar that touches for half a second starts an escape even without odometry", "[navigation]") {
  WedgeEscape escape;
  SonarScan scan = test::clear_scan();
  scan.range_m[3] = 0.1;
  std::optional<EscapeCommand> cmd;
  double t = 0.0;
  for (int k = 0; k < 12 && !cmd; ++k, t += 0.064) cmd = escape.update(t, false, {}, scan, {}, 0.0, {}, {});
  REQUIRE(cmd);
  CHECK(t < 0.7);
}

TEST_CASE("escape: a robot pushed sideways (a body no sensor sees) escapes toward the side it is pushed to",
          "[navigation]") {
  const BodyGeometry body;
  const PlannerConfig planner;
  const SonarScan scan = test::clear_scan();  // nothing echoes: the body meets it at a grazing angle
  for (const double push : {0.25, -0.25}) {
    INFO("sideways speed " << push << " m/s");
    WedgeEscape escape;
    // driving forward at 0.3 m/s (it moves: not wedged), facing +y, while sliding sideways
    double x = 0.0;
    double y = 0.0;
    std::optional<EscapeCommand> cmd;
    double t = 0.0;
    for (int k = 0; k < 20 && !cmd; ++k, t += 0.064) {
      cmd = escape.update(t, true, {x, y, kPi / 2}, scan, {}, 0.0, body, planner);
      if (!cmd) escape.commanded(0.3, 0.0);
      y += 0.3 * 0.064;
      x -= push * 0.064;  // facing +y, the robot's left is -x
    }
    REQUIRE(cmd);
    CHECK(t < 0.6);                              // within a few frames
    CHECK(cmd->speed_m_s < 0.0);                 // backing off ...
    CHECK(cmd->turn_rad_s * push > 0.0);         // ... turning toward the side it is pushed to, away from the body
  }
  // driving an arc at full turn (the chord lies along the mid heading): not pushed
  WedgeEscape arc;
  double yaw = 0.0;
  Pose p{0.0, 0.0, 0.0};
  for (int k = 0; k < 40; ++k) {
    CHECK_FALSE(arc.update(0.064 * k, true, p, scan, {}, 0.0, body, planner));
    arc.commanded(0.45, 1.4);
    const double next = yaw + 1.4 * 0.064;
    const double r = 0.45 / 1.4;
    p = {p.x_m + r * (std::sin(next) - std::sin(yaw)), p.y_m - r * (std::cos(next) - std::cos(yaw)), next};
    yaw = next;
  }
}

TEST_CASE("explorer: prefers open, unvisited space to where it has been", "[navigation]") {
  Explorer explorer;
  const BodyGeometry body;
  const PlannerConfig planner;
  // the cells ahead (east) are well visited; north-east is fresh
  for (int k = 0; k < 200; ++k) explorer.visit({2.0, 0.0, 0.0});
  const double h = explorer.goal_heading(0.0, true, {0.0, 0.0, 0.0}, {}, body, planner);
  CHECK(std::abs(h) > 0.2);
  // with walls all round ahead it turns around
  std::vector<LocalPoint> box = wall_ahead(0.4);
  for (double x = -0.5; x <= 0.4; x += 0.1) {
    box.push_back({x, 0.4});
    box.push_back({x, -0.4});
  }
  Explorer boxed;
  CHECK(std::abs(boxed.goal_heading(0.0, true, {}, box, body, planner)) == Approx(kPi));
}

TEST_CASE("obstacle memory: points seen earlier stay where they were as the robot moves", "[navigation]") {
  ObstacleMemory memory(PlannerConfig{}, BodyGeometry{});
  memory.begin_frame(0.0, true, {0.0, 0.0, 0.0});
  memory.add_local({1.0, 0.5});
  memory.add_transient({2.0, 0.0});
  // the robot drove 0.5 m ahead and turned left by 90 degrees
  memory.begin_frame(0.5, true, {0.5, 0.0, 0.5 * kPi});
  REQUIRE(memory.points().size() == 1);  // the transient point is gone
  CHECK(memory.points()[0].x_m == Approx(0.5));
  CHECK(memory.points()[0].y_m == Approx(-0.5));
  memory.begin_frame(3.0, true, {0.5, 0.0, 0.5 * kPi});
  CHECK(memory.points().empty());  // forgotten after memory_s
}

}  // namespace picket::robot
