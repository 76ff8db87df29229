// pure motion logic: steering, polyline paths, intruder scripts
#include <picket/sim/motion.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using picket::scenario::IntruderMotion;
using picket::scenario::MotionKind;
using picket::scenario::Pose2;
using picket::sim::DiffDriveGeometry;
using picket::sim::IntruderScript;
using picket::sim::PolylinePath;
using picket::sim::Rect;
using picket::sim::steer;
using picket::sim::Velocity2;
using picket::sim::WheelSpeeds;

TEST_CASE("steering straight ahead gives equal wheels at v / r", "[motion][steer]") {
  const DiffDriveGeometry geometry;
  const WheelSpeeds w = steer(Velocity2{0.11, 0.0}, 0.0, geometry);
  CHECK(w.left_rad_s == Approx(0.11 / geometry.wheel_radius_m));
  CHECK(w.right_rad_s == Approx(0.11 / geometry.wheel_radius_m));
  const WheelSpeeds stop = steer(Velocity2{}, 1.0, geometry);
  CHECK(stop.left_rad_s == 0.0);
  CHECK(stop.right_rad_s == 0.0);
}

TEST_CASE("steering turns toward the desired direction", "[motion][steer]") {
  const DiffDriveGeometry geometry;
  // desired to the left: right wheel faster
  const WheelSpeeds left = steer(Velocity2{0.0, 0.2}, 0.0, geometry);
  CHECK(left.right_rad_s > left.left_rad_s);
  CHECK(left.left_rad_s + left.right_rad_s == Approx(0.0).margin(1e-12));  // 90 deg: in place
  // behind: turn in place, no forward drive
  const WheelSpeeds behind = steer(Velocity2{-0.2, -0.01}, 0.0, geometry);
  CHECK(behind.left_rad_s == Approx(-behind.right_rad_s));
  CHECK(behind.left_rad_s > 0.0);  // turning clockwise to reach -179 deg
}

TEST_CASE("steering keeps both wheels inside the limit", "[motion][steer]") {
  DiffDriveGeometry geometry;
  geometry.max_wheel_speed_rad_s = 2.0;
  const WheelSpeeds w = steer(Velocity2{1.0, 0.3}, 0.0, geometry);
  CHECK(std::max(std::abs(w.left_rad_s), std::abs(w.right_rad_s)) == Approx(2.0));
  CHECK(w.right_rad_s > w.left_rad_s);
}

TEST_CASE("a polyline path walks its segments and stops at the end", "[motion][path]") {
  PolylinePath path({0.0, 0.0}, {{1.0, 0.0}, {1.0, 1.0}}, false);
  auto p = path.advance(0.5);
  CHECK(p.x_m == Approx(0.5));
  p = path.advance(1.0);
  CHECK(p.x_m == Approx(1.0));
  CHECK(p.y_m == Approx(0.5));
  p = path.advance(10.0);
  CHECK(p.y_m == Approx(1.0));
  CHECK(path.finished());
}

TEST_CASE("a looping path returns to its first waypoint", "[motion][path]") {
  PolylinePath path({0.0, 0.0}, {{1.0, 0.0}, {1.0, 1.0}}, true);
  auto p = path.advance(1.0 + 1.0 + 0.5);  // to wp0, to wp1, halfway back to wp0
  CHECK(p.x_m == Approx(1.0));
  CHECK(p.y_m == Approx(0.5));
  CHECK_FALSE(path.finished());
  PolylinePath still({2.0, 3.0}, {}, true);
  CHECK(still.advance(5.0).x_m == 2.0);
  PolylinePath degenerate({0.0, 0.0}, {{1.0, 0.0}}, true);  // a one-point loop: no infinite walk
  CHECK(degenerate.advance(5.0).x_m == Approx(1.0));
}

TEST_CASE("a straight script waits for its start time", "[motion][script]") {
  IntruderMotion motion;
  motion.kind = MotionKind::kStraight;
  motion.heading_rad = std::numbers::pi / 2.0;
  motion.start_time_s = 3.0;
  IntruderScript script(motion, Pose2{5.0, 5.0, 0.0}, Rect{0.0, 0.0, 10.0, 10.0});
  const Velocity2 before = script.update(2.9, Pose2{5.0, 5.0, 0.0}, 0.0, 0.004);
  CHECK(before.vx_m_s == 0.0);
  CHECK(before.vy_m_s == 0.0);
  const Velocity2 after = script.update(3.0, Pose2{5.0, 5.0, 0.0}, 0.0, 0.004);
  CHECK(after.vx_m_s == Approx(0.0).margin(1e-12));
  CHECK(after.vy_m_s == Approx(0.11));
  // at the north edge it stops
  const Velocity2 edge = script.update(9.0, Pose2{5.0, 9.9, 0.0}, 0.1, 0.004);
  CHECK(edge.vy_m_s == 0.0);
}

TEST_CASE("a wander script is reproducible from its seed and turns away from walls", "[motion][script]") {
  IntruderMotion motion;
  motion.kind = MotionKind::kWander;
  motion.seed = 42;
  motion.turn_period_s = 1.0;
  const Rect area{0.0, 0.0, 10.0, 10.0};
  IntruderScript a(motion, Pose2{5.0, 5.0, 0.0}, area);
  IntruderScript b(motion, Pose2{5.0, 5.0, 0.0}, area);
  motion.seed = 43;
  IntruderScript c(motion, Pose2{5.0, 5.0, 0.0}, area);
  bool differs = false;
  for (int i = 0; i < 5000; ++i) {
    const double t = i * 0.004;
    const Velocity2 va = a.update(t, Pose2{5.0, 5.0, a.heading_rad()}, 0.11, 0.004);
    const Velocity2 vb = b.update(t, Pose2{5.0, 5.0, b.heading_rad()}, 0.11, 0.004);
    const Velocity2 vc = c.update(t, Pose2{5.0, 5.0, c.heading_rad()}, 0.11, 0.004);
    REQUIRE(va.vx_m_s == vb.vx_m_s);
    REQUIRE(va.vy_m_s == vb.vy_m_s);
    differs = differs || va.vx_m_s != vc.vx_m_s;
  }
  CHECK(differs);
  // near the east edge and heading east: it turns back inward
  IntruderScript d(motion, Pose2{9.5, 5.0, 0.0}, area);
  const Velocity2 v = d.update(0.0, Pose2{9.5, 5.0, 0.0}, 0.11, 0.004);
  CHECK(v.vx_m_s < 0.0);
}

TEST_CASE("a waypoint script advances and loops", "[motion][script]") {
  IntruderMotion motion;
  motion.kind = MotionKind::kWaypoints;
  motion.waypoints = {{1.0, 0.0}, {1.0, 1.0}};
  motion.loop = true;
  IntruderScript script(motion, Pose2{0.0, 0.0, 0.0}, Rect{-5.0, -5.0, 5.0, 5.0});
  Velocity2 v = script.update(0.0, Pose2{0.0, 0.0, 0.0}, 0.0, 0.004);
  CHECK(v.vx_m_s == Approx(0.11));
  v = script.update(1.0, Pose2{1.0, 0.05, 0.0}, 0.0, 0.004);  // reached the first
  CHECK(script.waypoint_index() == 1);
  CHECK(v.vy_m_s > 0.0);
  script.update(2.0, Pose2{1.0, 0.95, 0.0}, 0.0, 0.004);
  CHECK(script.waypoint_index() == 0);
}
