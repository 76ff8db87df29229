// moving bodies from the sonars' range rates, and the speed that lets them pass, on constructed scans
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "picket/robot/mover_watch.hpp"

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPeriod = 0.064;
// a sonar echoes from a surface met within this of its normal (22.5 deg incidence + 7.5 deg half cone),
// on the beam's axis in these scans
constexpr double kEchoLimitRad = 30.0 * kPi / 180.0;

struct Beam {
  double sx, sy, ux, uy;  // sonar position and beam direction, world
};

Beam beam_of(const Pose& pose, std::size_t i) {
  const BodyGeometry body;
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  const double mx = body.sonar_xy_m[i][0];
  const double my = body.sonar_xy_m[i][1];
  const double h = pose.yaw_rad + kSonarHeadingDeg[i] * kPi / 180.0;
  return {pose.x_m + c * mx - s * my, pose.y_m + s * mx + c * my, std::cos(h), std::sin(h)};
}

// range along the beam's axis to the line through (px, py) with direction angle `dir_rad`, when it echoes
std::optional<double> range_to_line(const Beam& b, double px, double py, double dir_rad) {
  const double nx = -std::sin(dir_rad);
  const double ny = std::cos(dir_rad);
  const double nu = nx * b.ux + ny * b.uy;
  if (std::abs(nu) < std::cos(kEchoLimitRad)) return std::nullopt;  // too oblique: no echo
  const double r = (nx * (px - b.sx) + ny * (py - b.sy)) / nu;
  if (r <= 0.0) return std::nullopt;
  return r;
}

// range along the beam's axis to a circle, when it echoes
std::optional<double> range_to_circle(const Beam& b, double cx, double cy, double radius) {
  const double along = (cx - b.sx) * b.ux + (cy - b.sy) * b.uy;
  const double off = std::abs(-(cx - b.sx) * b.uy + (cy - b.sy) * b.ux);
  if (along <= 0.0 || off >= radius * std::sin(kEchoLimitRad)) return std::nullopt;
  return along - std::sqrt(radius * radius - off * off);
}

SonarScan scan_of(double t, const Pose& pose, auto&& range) {
  SonarScan s = test::clear_scan();
  s.sim_time_s = t;
  s.has_odom = true;
  s.odom_x_m = pose.x_m;
  s.odom_y_m = pose.y_m;
  s.odom_yaw_rad = pose.yaw_rad;
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    if (const std::optional<double> r = range(beam_of(pose, i))) s.range_m[i] = *r;
  }
  return s;
}

// nearest approach of a mover to a robot driving straight at `speed` along its axis, over `horizon_s`
double nearest_approach(const LocalMover& m, double speed, double horizon_s) {
  double best = std::hypot(m.at.x_m, m.at.y_m);
  for (double t = 0.0; t <= horizon_s + 1e-9; t += 0.01) {
    best = std::min(best, std::hypot(m.at.x_m + (m.vx_m_s - speed) * t, m.at.y_m + m.vy_m_s * t));
  }
  return best;
}

}  // namespace

TEST_CASE("movers: walls and posts passed at any speed, or turned by, are no movers", "[navigation][movers]") {
  const BodyGeometry body;
  // (forward speed m/s, turn rate rad/s)
  const std::pair<double, double> motions[] = {{0.0, 0.0}, {0.2, 0.0}, {0.45, 0.0}, {0.0, 0.3}, {0.3, -0.3}};
  for (const std::pair<double, double>& motion : motions) {
    const double speed = motion.first;
    const double turn = motion.second;
    // walls through a point 1.2 m ahead-left or ahead-right, at every orientation (the ones a beam
    // meets within the echo limit give readings), and two posts beside the way; driving straight
    // or turning slowly (faster turns are not judged)
    auto pose_at = [&](double t) {
      if (turn == 0.0) return Pose{speed * t, 0.0, 0.0};
      const double radius = speed / turn;
      return Pose{radius * std::sin(turn * t), radius * (1.0 - std::cos(turn * t)), turn * t};
    };
    for (double side : {1.0, -1.0}) {
      for (double dir_deg = 0.0; dir_deg < 180.0; dir_deg += 7.5) {
        MoverWatch watch;
        for (int k = 0; k < 60; ++k) {
          const double t = kPeriod * k;
          const Pose pose = pose_at(t);
          watch.update(t, true, pose,
                       scan_of(t, pose, [&](const Beam& b) { return range_to_line(b, 1.2, side * 1.2, dir_deg * kPi / 180.0); }),
                       body);
        }
        INFO("speed " << speed << " turn " << turn << " side " << side << " wall at " << dir_deg << " deg");
        CHECK(watch.detections() == 0);
      }
      MoverWatch watch;
      for (int k = 0; k < 60; ++k) {
        const double t = kPeriod * k;
        const Pose pose = pose_at(t);
        watch.update(t, true, pose, scan_of(t, pose, [&](const Beam& b) { return range_to_circle(b, 1.6, side * 0.9, 0.35); }),
                     body);
      }
      INFO("speed " << speed << " turn " << turn << " post on side " << side);
      CHECK(watch.detections() == 0);
    }
  }
  // turning on the spot beside a wall sweeps the beams along it: not judged
  MoverWatch watch;
  for (int k = 0; k < 60; ++k) {
    const double t = kPeriod * k;
    const Pose pose{0.0, 0.0, 0.8 * t};
    watch.update(t, true, pose, scan_of(t, pose, [&](const Beam& b) { return range_to_line(b, 0.0, 1.0, 0.4); }), body);
  }
  CHECK(watch.detections() == 0);
}

TEST_CASE("movers: a body crossing toward a stopped or driving robot is found, with its motion", "[navigation][movers]") {
  const BodyGeometry body;
  // (robot speed, beam, closing speed along the beam): a post of radius 0.35 on a collision course
  // (constant bearing, decreasing range), from the left side toward a robot holding still, and from
  // ahead-left across the way of a robot driving at 0.3 m/s, and from ahead-right (a body going north at
  // 0.3 m/s) across the way of one at full speed
  struct Case {
    double speed;
    std::size_t beam;
    double closing;
  };
  for (const Case& c : {Case{0.0, 0, 0.25}, Case{0.3, 1, 0.35}, Case{0.45, 5, 0.6}}) {
    INFO("robot speed " << c.speed << " beam " << c.beam);
    const double h = kSonarHeadingDeg[c.beam] * kPi / 180.0;
    const double cx0 = body.sonar_xy_m[c.beam][0] + 2.35 * std::cos(h);
    const double cy0 = body.sonar_xy_m[c.beam][1] + 2.35 * std::sin(h);
    const double vx = c.speed - c.closing * std::cos(h);  // over the ground
    const double vy = -c.closing * std::sin(h);
    MoverWatch watch;
    Pose pose;
    double t = 0.0;
    for (int k = 0; k < 16; ++k) {
      t = kPeriod * k;
      pose = {c.speed * t, 0.0, 0.0};
      watch.update(t, true, pose,
                   scan_of(t, pose, [&](const Beam& b) { return range_to_circle(b, cx0 + vx * t, cy0 + vy * t, 0.35); }),
                   body);
    }
    REQUIRE(watch.detections() > 0);
    const std::vector<LocalMover> movers = watch.movers(pose);
    REQUIRE(movers.size() == 1);
    CHECK(movers[0].vx_m_s == Approx(vx).margin(0.05));
    CHECK(movers[0].vy_m_s == Approx(vy).margin(0.05));
    CHECK(std::hypot(movers[0].at.x_m - (cx0 + vx * t - pose.x_m), movers[0].at.y_m - (cy0 + vy * t)) < 0.1);
    // predicted on after it leaves the fan, then forgotten
    for (int k = 1; k <= 10; ++k) watch.update(t + kPeriod * k, true, pose, test::clear_scan(), body);
    CHECK(watch.movers(pose).size() == 1);
    watch.update(t + 2.0, true, pose, test::clear_scan(), body);
    CHECK(watch.movers(pose).empty());
  }
}

TEST_CASE("movers: a mover at a teammate's or an intruder's place is forgotten; no odometry, nothing judged",
          "[navigation][movers]") {
  const BodyGeometry body;
  MoverWatch watch;
  Pose pose;
  for (int k = 0; k < 16; ++k) {
    const double t = kPeriod * k;
    watch.update(t, true, pose, scan_of(t, pose, [&](const Beam& b) { return range_to_circle(b, 0.06, 2.2 - 0.25 * t, 0.35); }),
                 body);
  }
  REQUIRE(watch.movers(pose).size() == 1);
  const LocalMover m = watch.movers(pose)[0];
  watch.forget_near(m.at.x_m + 0.3, m.at.y_m, 0.2);  // not that near
  CHECK(watch.movers(pose).size() == 1);
  watch.forget_near(m.at.x_m + 0.3, m.at.y_m, 0.6);
  CHECK(watch.movers(pose).empty());

  MoverWatch blind;
  for (int k = 0; k < 16; ++k) {
    const double t = kPeriod * k;
    SonarScan s = scan_of(t, pose, [&](const Beam& b) { return range_to_circle(b, 0.06, 2.2 - 0.25 * t, 0.35); });
    blind.update(t, false, pose, s, body);
  }
  CHECK(blind.detections() == 0);
}

TEST_CASE("yield: the planned speed stays unless a mover would come too near; then the nearest speed that lets it pass",
          "[navigation][movers]") {
  MoverConfig config;
  config.clearance_m = 0.8;  // (off by default)
  CHECK(yield_speed({}, 0.3, -0.2, 0.45, config) == 0.3);
  // a body ahead-left going away, and one far off: no change
  const std::vector<LocalMover> harmless{{{1.0, 1.0}, 0.0, 0.3}, {{3.0, -2.5}, 0.0, 0.2}};
  CHECK(yield_speed(harmless, 0.3, -0.2, 0.45, config) == 0.3);

  // a body at the left side coming straight at a robot that holds still: it drives out of the way,
  // forward (ties go ahead, where the sensors look); one a little ahead of the axle: backing is shorter
  const std::vector<LocalMover> side{{{0.0, 1.4}, 0.0, -0.25}};
  const double out = yield_speed(side, 0.0, -0.2, 0.45, config);
  CHECK(out > 0.1);
  CHECK(nearest_approach(side[0], out, config.horizon_s) >= config.clearance_m - 0.01);
  const std::vector<LocalMover> side_ahead{{{0.1, 1.4}, 0.0, -0.25}};
  CHECK(yield_speed(side_ahead, 0.0, -0.2, 0.45, config) < -0.1);
  CHECK(nearest_approach(side[0], out, config.horizon_s) >= config.clearance_m - 0.01);
  // with no room ahead it backs out instead
  const double back = yield_speed(side, 0.0, -0.2, 0.0, config);
  CHECK(back < -0.1);
  CHECK(nearest_approach(side[0], back, config.horizon_s) >= config.clearance_m - 0.01);

  // a body crossing ahead from the left on a collision course at the planned 0.3 m/s
  const LocalMover crossing{{1.2, 1.2}, 0.05, -0.3};
  REQUIRE(nearest_approach(crossing, 0.3, config.horizon_s) < config.clearance_m);
  const double pass = yield_speed({crossing}, 0.3, -0.2, 0.45, config);
  CHECK(pass != 0.3);
  CHECK(nearest_approach(crossing, pass, config.horizon_s) >= config.clearance_m - 0.01);

  // the side chosen a moment ago wins over a nearer speed on the other side, while one is safe there
  CHECK(yield_speed(side, 0.0, -0.2, 0.45, config, -1) < -0.1);
  CHECK(yield_speed(side_ahead, 0.0, -0.2, 0.45, config, +1) > 0.1);
  CHECK(yield_speed(side, 0.0, -0.2, 0.0, config, +1) < -0.1);  // nothing safe ahead: back after all
  // no speed keeps it clear (no room either way): the least bad within the room
  CHECK(yield_speed(side, 0.0, 0.0, 0.0, config) == 0.0);
  // one already nearer than the clearance: moving apart is enough
  const std::vector<LocalMover> close{{{0.0, 0.6}, 0.0, 0.0}};
  CHECK(yield_speed(close, 0.2, -0.2, 0.45, config) == 0.2);
  // clearance 0 (the default): yielding is off
  CHECK(yield_speed(side, 0.0, -0.2, 0.45, MoverConfig{}) == 0.0);
}

}  // namespace picket::robot
