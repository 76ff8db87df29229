#include "wire_convert.hpp"

#include "picket/wire/sample.hpp"
#include "picket/wire/topics.hpp"

#include <cmath>
#include <cstring>

namespace picket::monitor {
namespace {

constexpr double kNsPerS = 1e9;

std::string str(const char* s) { return s == nullptr ? std::string() : std::string(s); }

BodyKind to_kind(picket_msg_BodyKind k) {
  switch (k) {
    case picket_msg_BODY_ROBOT: return BodyKind::kRobot;
    case picket_msg_BODY_INTRUDER: return BodyKind::kIntruder;
    case picket_msg_BODY_OBSTACLE: return BodyKind::kObstacle;
    case picket_msg_BODY_WALL: return BodyKind::kWall;
  }
  return BodyKind::kObstacle;
}

double seconds(std::int64_t ns) { return static_cast<double>(ns) / kNsPerS; }

}  // namespace

TruthFrame to_truth_frame(const picket_msg_WorldTruth& m) {
  TruthFrame t;
  t.frame = m.frame;
  t.t_s = seconds(m.sim_time_ns);
  t.wall_time_s = m.wall_time_s;
  t.rtf = m.rtf;
  t.bodies.reserve(wire::view(m.bodies).size());
  for (const picket_msg_BodyTruth& b : wire::view(m.bodies)) {
    t.bodies.push_back({str(b.name), to_kind(b.kind), b.robot_id, b.x_m, b.y_m, b.yaw_rad, b.vx_m_s, b.vy_m_s});
  }
  t.views.reserve(wire::view(m.views).size());
  for (const picket_msg_CameraTruth& v : wire::view(m.views)) {
    t.views.push_back({v.robot_id, str(v.intruder), v.pixels, static_cast<double>(v.distance_m)});
  }
  t.contacts.reserve(wire::view(m.contacts).size());
  for (const picket_msg_ContactTruth& c : wire::view(m.contacts)) t.contacts.push_back({str(c.a), str(c.b)});
  t.robots.reserve(wire::view(m.robots).size());
  for (const picket_msg_RobotTruth& r : wire::view(m.robots)) {
    RobotSample s;
    s.robot_id = r.robot_id;
    s.online = r.online;
    s.session = r.session;
    s.frames_published = r.frames_published;
    s.frames_answered = r.frames_answered;
    s.frames_late = r.frames_late;
    s.last_answered_frame = r.last_answered_frame;
    s.last_latency_ms = static_cast<double>(r.last_latency_ms);
    s.commands_rejected = r.commands_rejected;
    s.commands_clamped = r.commands_clamped;
    s.watchdog_stopped = r.watchdog_stopped;
    t.robots.push_back(s);
  }
  return t;
}

std::optional<std::string> claim_out_of_bounds(const picket_msg_Claim& m) {
  auto too_long = [](const char* s) { return s != nullptr && ::strnlen(s, kMaxClaimString + 1) > kMaxClaimString; };
  if (wire::length(m.sightings) > kMaxClaimSightings) return std::string("too_many_sightings");
  if (too_long(m.target)) return std::string("string_too_long");
  for (const picket_msg_Sighting& s : wire::view(m.sightings)) {
    if (too_long(s.intruder)) return std::string("string_too_long");
  }
  return std::nullopt;
}

ClaimSample to_claim(const picket_msg_Claim& m) {
  ClaimSample c;
  c.robot_id = m.robot_id;
  c.session = m.session;
  c.frame = m.frame;
  c.t_s = seconds(m.sim_time_ns);
  c.seq = m.seq;
  c.mode = picket::wire::claim_mode_name(m.mode);
  c.target = str(m.target);
  c.target_distance_m = static_cast<double>(m.target_distance_m);
  c.target_bearing_rad = static_cast<double>(m.target_bearing_rad);
  c.has_pose = m.has_pose;
  c.x_m = m.x_m;
  c.y_m = m.y_m;
  c.yaw_rad = m.yaw_rad;
  c.decision_us = static_cast<double>(m.decision_us);
  const picket_msg_RobotRefusals& r = m.refused;
  c.robot_refused = {{"frames_not_the_sim", r.frames_not_the_sim}, {"frames_before_sim", r.frames_before_sim},
                     {"unknown_writer", r.unknown_writer},         {"events_foreign", r.events_foreign},
                     {"claims_not_owner", r.claims_not_owner},     {"claims_no_presence", r.claims_no_presence},
                     {"claims_unknown_writer", r.claims_unknown_writer},
                     {"claims_malformed", r.claims_malformed}};
  c.sightings.reserve(wire::view(m.sightings).size());
  for (const picket_msg_Sighting& s : wire::view(m.sightings)) {
    c.sightings.push_back({str(s.intruder), s.pixels_left, s.pixels_right, static_cast<double>(s.distance_m),
                           static_cast<double>(s.bearing_rad)});
  }
  return c;
}


EventSample to_event(const picket_msg_SimEvent& m) {
  return {m.seq, seconds(m.sim_time_ns), m.frame, picket::wire::event_kind_name(m.kind), m.robot_id, str(m.subject), str(m.detail)};
}

CameraImage to_camera_image(const picket_msg_RgbdFrame& m) {
  CameraImage img;
  img.frame = m.frame;
  const std::size_t expected = static_cast<std::size_t>(m.intrinsics.width_px) * m.intrinsics.height_px * 3;
  const auto color = wire::view(m.color);
  if (m.color_encoding != picket_msg_COLOR_RGB8 || expected == 0 || color.size() < expected) return img;
  img.width_px = m.intrinsics.width_px;
  img.height_px = m.intrinsics.height_px;
  img.rgb.assign(color.begin(), color.begin() + static_cast<std::ptrdiff_t>(expected));
  return img;
}

std::array<float, 8> to_sonar_ranges(const picket_msg_SonarScan& m) {
  std::array<float, 8> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = m.range_m[i];
  return out;
}

TruthFrame to_run_frame(const picket_msg_WorldTruth& msg, std::uint64_t run_frame, double run_t_s) {
  TruthFrame frame = to_truth_frame(msg);
  const std::uint64_t frame_offset = run_frame - frame.frame;
  frame.frame = run_frame;
  frame.t_s = run_t_s;
  for (RobotSample& r : frame.robots) {
    if (r.frames_answered > 0) r.last_answered_frame += frame_offset;
  }
  return frame;
}

}  // namespace picket::monitor
