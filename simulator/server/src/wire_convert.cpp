#include "wire_convert.hpp"

#include "picket/wire/sample.hpp"

namespace picket::sim {

picket_msg_BodyKind to_wire(BodyKind kind) {
  switch (kind) {
    case BodyKind::kRobot: return picket_msg_BODY_ROBOT;
    case BodyKind::kIntruder: return picket_msg_BODY_INTRUDER;
    case BodyKind::kObstacle: return picket_msg_BODY_OBSTACLE;
    case BodyKind::kWall: return picket_msg_BODY_WALL;
  }
  return picket_msg_BODY_OBSTACLE;
}

std::optional<picket_msg_EventKind> event_kind_of(CommandIssue issue) {
  switch (issue) {
    case CommandIssue::kNonFinite: return picket_msg_EVENT_COMMAND_REJECTED;
    case CommandIssue::kClamped: return picket_msg_EVENT_COMMAND_CLAMPED;
    case CommandIssue::kForeign:
    case CommandIssue::kWrongSession: return picket_msg_EVENT_COMMAND_FOREIGN;
    case CommandIssue::kNoOwner: return std::nullopt;
  }
  return std::nullopt;
}

picket_msg_SimEvent to_wire(const EventRecord& event) {
  picket_msg_SimEvent e{};
  e.seq = event.seq;
  e.sim_time_ns = event.sim_time_ns;
  e.frame = event.frame;
  e.kind = event.kind;
  e.robot_id = event.robot_id;
  e.session = event.session;
  e.subject = wire::borrow(event.subject);
  e.detail = wire::borrow(event.detail);
  return e;
}

picket_msg_SonarScan to_sonar_sample(std::uint32_t robot_id, std::uint64_t frame, std::int64_t sim_time_ns,
                                     const SonarScan& ranges, const std::optional<scenario::Pose2>& odometry) {
  picket_msg_SonarScan s{};
  s.robot_id = robot_id;
  s.frame = frame;
  s.sim_time_ns = sim_time_ns;
  static_assert(sizeof s.range_m / sizeof s.range_m[0] == std::tuple_size_v<SonarScan>);
  for (std::size_t i = 0; i < ranges.size(); ++i) s.range_m[i] = static_cast<float>(ranges[i]);
  if (odometry) {
    s.has_odom = true;
    s.odom_x_m = odometry->x_m;
    s.odom_y_m = odometry->y_m;
    s.odom_yaw_rad = odometry->yaw_rad;
  }
  return s;
}

picket_msg_CameraIntrinsics to_intrinsics(const render::CameraModel& m) {
  return {static_cast<uint16_t>(m.width_px), static_cast<uint16_t>(m.height_px), static_cast<float>(m.fx()),
          static_cast<float>(m.fy()),        static_cast<float>(m.cx()),         static_cast<float>(m.cy()),
          static_cast<float>(m.min_range_m), static_cast<float>(m.max_range_m)};
}

picket_msg_RgbdFrame to_rgbd_sample(std::uint32_t robot_id, std::uint64_t frame, std::int64_t sim_time_ns,
                                    const picket_msg_CameraIntrinsics& intrinsics, std::span<const std::uint8_t> rgb,
                                    std::span<const std::uint16_t> depth_mm) {
  picket_msg_RgbdFrame f{};
  f.robot_id = robot_id;
  f.frame = frame;
  f.sim_time_ns = sim_time_ns;
  f.intrinsics = intrinsics;
  f.color_encoding = picket_msg_COLOR_RGB8;
  f.depth_encoding = picket_msg_DEPTH_MM_U16;
  f.color = wire::borrow_seq(rgb);
  f.depth_mm = wire::borrow_seq(depth_mm);
  return f;
}

Announcement from_wire(const picket_msg_RobotPresence& p) {
  Announcement r;
  r.info.robot_id = p.robot_id;
  r.info.session = p.session;
  r.pid = p.pid;
  if (p.has_pose) r.asked = scenario::Pose2{p.x_m, p.y_m, p.yaw_rad};
  return r;
}

OverrideRead from_wire(const picket_msg_IntruderOverride& o) { return {o.active, o.left_rad_s, o.right_rad_s}; }

const picket_msg_WorldTruth& TruthMessage::build(const TruthFrame& frame) {
  bodies_.clear();
  for (const BodyState& b : frame.bodies) {
    picket_msg_BodyTruth t{};
    t.name = wire::borrow(b.name);
    t.kind = to_wire(b.kind);
    t.robot_id = b.robot_id;
    t.x_m = b.x_m;
    t.y_m = b.y_m;
    t.yaw_rad = b.yaw_rad;
    t.vx_m_s = b.vx_m_s;
    t.vy_m_s = b.vy_m_s;
    t.yaw_rate_rad_s = b.yaw_rate_rad_s;
    bodies_.push_back(t);
  }
  views_.clear();
  if (frame.views != nullptr) {
    for (const ViewTruth& v : *frame.views) {
      views_.push_back({v.robot_id, wire::borrow(v.intruder), v.pixels, v.distance_m});
    }
  }
  contacts_.clear();
  if (frame.contacts != nullptr) {
    for (const BodyPair& c : *frame.contacts) contacts_.push_back({wire::borrow(c.first), wire::borrow(c.second)});
  }
  robots_.clear();
  for (const RobotStatus& s : frame.robots) {
    picket_msg_RobotTruth r{};
    r.robot_id = s.robot_id;
    r.online = s.online;
    r.session = s.session;
    r.frames_published = s.frames_published;
    r.frames_answered = s.frames_answered;
    r.frames_late = s.frames_late;
    r.last_answered_frame = s.last_answered_frame;
    r.last_latency_ms = s.last_latency_ms;
    r.commands_rejected = s.commands_rejected;
    r.commands_clamped = s.commands_clamped;
    r.watchdog_stopped = s.watchdog_stopped;
    r.left_rad_s = s.left_rad_s;
    r.right_rad_s = s.right_rad_s;
    r.commands_foreign = s.commands_foreign;
    r.presence_refused = s.presence_refused;
    r.frames_dropped = s.frames_dropped;
    r.injected_latency_ms = s.injected_latency_ms;
    robots_.push_back(r);
  }
  sample_ = picket_msg_WorldTruth{};
  sample_.frame = frame.frame;
  sample_.sim_time_ns = frame.sim_time_ns;
  sample_.wall_time_s = frame.wall_time_s;
  sample_.rtf = frame.rtf;
  static const std::string kNoName;
  sample_.scenario = wire::borrow(frame.scenario != nullptr ? *frame.scenario : kNoName);
  sample_.bodies = wire::borrow_seq(bodies_);
  sample_.views = wire::borrow_seq(views_);
  sample_.contacts = wire::borrow_seq(contacts_);
  sample_.robots = wire::borrow_seq(robots_);
  return sample_;
}

}  // namespace picket::sim
