// builders for the monitor's tests: a small scenario and truth frames written inline
#pragma once

#include <string>

#include "picket/monitor/run_metrics.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::monitor::test {

// a 20 x 10 m arena (walls 0.2 m thick), a 2 x 2 m crate at (10, 5)... or whatever a test adds
inline scenario::Scenario arena_scenario() {
  scenario::Scenario s;
  s.name = "unit";
  s.arena.size_x_m = 20.0;
  s.arena.size_y_m = 10.0;
  s.arena.wall_thickness_m = 0.2;
  scenario::Intruder blue;
  blue.name = "blue";
  blue.color = {20, 40, 230};
  scenario::Intruder green;
  green.name = "green";
  green.color = {20, 210, 40};
  s.intruders = {blue, green};
  return s;
}

inline scenario::Obstacle box(const std::string& name, double x, double y, double sx, double sy) {
  scenario::Obstacle o;
  o.name = name;
  o.shape = scenario::Shape::kBox;
  o.pose = {x, y, 0.0};
  o.size_x_m = sx;
  o.size_y_m = sy;
  return o;
}

inline BodySample robot(std::uint32_t id, double x, double y, double yaw = 0.0) {
  BodySample b;
  b.name = "robot_" + std::to_string(id);
  b.kind = BodyKind::kRobot;
  b.robot_id = id;
  b.x_m = x;
  b.y_m = y;
  b.yaw_rad = yaw;
  return b;
}

inline BodySample intruder(const std::string& name, double x, double y, double vx = 0.0, double vy = 0.0) {
  BodySample b;
  b.name = name;
  b.kind = BodyKind::kIntruder;
  b.x_m = x;
  b.y_m = y;
  b.vx_m_s = vx;
  b.vy_m_s = vy;
  return b;
}

inline RobotSample online(std::uint32_t id, bool is_online = true) {
  RobotSample r;
  r.robot_id = id;
  r.online = is_online;
  r.session = 100 + id;
  return r;
}

// truth frame k at k * 64 ms
inline TruthFrame frame(std::uint64_t k) {
  TruthFrame t;
  t.frame = k;
  t.t_s = 0.064 * static_cast<double>(k);
  t.rtf = 1.0;
  return t;
}

// robot `id`'s claim on frame `frame_number`, numbered by its frame (a robot claims once a frame; the
// monitor counts a second claim with the same robot, session and seq as the first one again)
inline ClaimSample claim(std::uint32_t id, std::uint64_t frame_number, const std::string& target,
                         const std::string& mode = "pursue") {
  ClaimSample c;
  c.robot_id = id;
  c.session = 100 + id;
  c.seq = frame_number;
  c.frame = frame_number;
  c.t_s = 0.064 * static_cast<double>(frame_number);
  c.mode = mode;
  c.target = target;
  return c;
}

// a sighting of colour class `cls` at `distance` (depth, m) and `bearing` (rad, in the robot's frame)
inline SightingSample sighting(const std::string& cls, double distance, double bearing) {
  SightingSample s;
  s.intruder = cls;
  s.pixels_left = 20;
  s.pixels_right = 20;
  s.distance_m = distance;
  s.bearing_rad = bearing;
  return s;
}

}  // namespace picket::monitor::test
