// the server loop: presence -> spawn/take-over/offline; commands -> gate -> watchdog -> wheels at
// frame boundaries; sensors, truth and events out; lockstep waits for answers, realtime paces
#include "picket/sim/sim_server.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <thread>

#include "picket/sim/command_gate.hpp"
#include "picket/sim/fleet_registry.hpp"
#include "picket/sim/sensors.hpp"
#include "picket/sim/world.hpp"
#include "picket/wire/participant.hpp"

namespace picket::sim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kLatencyHistory = 256;  // frames whose publish time is remembered per robot
constexpr double kNsPerS = 1e9;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::int64_t to_ns(double t_s) { return static_cast<std::int64_t>(std::llround(t_s * kNsPerS)); }

picket_msg_BodyKind to_msg(BodyKind k) {
  switch (k) {
    case BodyKind::kRobot: return picket_msg_BODY_ROBOT;
    case BodyKind::kIntruder: return picket_msg_BODY_INTRUDER;
    case BodyKind::kObstacle: return picket_msg_BODY_OBSTACLE;
    case BodyKind::kWall: return picket_msg_BODY_WALL;
  }
  return picket_msg_BODY_OBSTACLE;
}


// one robot's link to the wire and its bookkeeping
struct RobotLink {
  RobotLink(const wire::Participant& p, std::uint32_t id, double watchdog_s)
      : sonar(p, wire::sonar_topic(id), wire::Profile::kSensor),
        rgbd(p, wire::rgbd_topic(id), wire::Profile::kSensor),
        wheels(p, wire::wheels_topic(id), wire::Profile::kCommand),
        watchdog(watchdog_s) {}
  // True once the robot's process is matched both ways (its sonar reader, its wheels writer): before
  // that a frame would be lost to discovery, and a lockstep run would wait a timeout for its answer.
  bool linked() {
    if (!linked_) linked_ = sonar.matched_readers() > 0 && !wheels.matched_publications().empty();
    return linked_;
  }
  wire::Writer<picket_msg_SonarScan> sonar;
  wire::Writer<picket_msg_RgbdFrame> rgbd;
  wire::Reader<picket_msg_WheelCommand> wheels;
  WheelWatchdog watchdog;
  bool linked_{false};
  // frame -> when it was sent (dds_time, the machine's clock, comparable to a sample's source timestamp)
  std::deque<std::pair<std::uint64_t, dds_time_t>> published;
  std::uint64_t frames_published{0};
  std::uint64_t frames_answered{0};
  std::uint64_t frames_late{0};
  std::uint64_t last_answered_frame{0};
  bool answered_any{false};
  float last_latency_ms{std::numeric_limits<float>::quiet_NaN()};
  std::uint32_t rejected{0};
  std::uint32_t clamped{0};
  bool watchdog_stopped{true};
  double applied_left{0.0};
  double applied_right{0.0};
};

}  // namespace

struct SimServer::Impl {
  Impl(scenario::Scenario sc, ServerOptions opt, wire::ShutdownSignal& stop)
      : scenario(std::move(sc)),
        options(opt),
        shutdown(stop),
        world(scenario),
        sonar(world),
        cameras_on(options.cameras && scenario.camera.enabled),
        camera(world),
        participant(),
        waitset(participant),
        presence(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
        truth_writer(participant, std::string(wire::kSimTruthTopic), wire::Profile::kTruth),
        event_writer(participant, std::string(wire::kSimEventsTopic), wire::Profile::kEvent) {
    if (options.rtf <= 0.0) throw std::invalid_argument("--rtf must be > 0");
    const double period = scenario.sonar.period_s;
    steps_per_frame = std::max<long>(1, std::lround(period / scenario.physics.step_s));
    camera_every = std::max<long>(1, std::lround(scenario.camera.period_s / period));
    presence.attach_to(waitset.handle());
    shutdown.attach(participant.handle(), waitset.handle());
    for (const std::string& name : world.intruder_names()) {
      overrides.emplace(name, std::make_unique<wire::Reader<picket_msg_IntruderOverride>>(
                                  participant, wire::intruder_wheels_topic(name), wire::Profile::kOverride));
    }
    for (const auto& o : scenario.obstacles) {
      if (!o.waypoints.empty()) moving_obstacles.insert(o.name);
    }
  }

  // ---- events
  void emit(picket_msg_EventKind kind, std::uint32_t robot_id, std::uint64_t session, const std::string& subject,
            const std::string& detail) {
    picket_msg_SimEvent e{};
    e.seq = event_seq++;
    e.sim_time_ns = to_ns(world.time_s());
    e.frame = frame;
    e.kind = kind;
    e.robot_id = robot_id;
    e.session = session;
    e.subject = const_cast<char*>(subject.c_str());
    e.detail = const_cast<char*>(detail.c_str());
    event_writer.write(e);
    const bool noisy = kind == picket_msg_EVENT_LATE || kind == picket_msg_EVENT_COMMAND_CLAMPED ||
                       kind == picket_msg_EVENT_COLLISION;
    if (noisy) {
      spdlog::debug("event {} robot {} {} {}", wire::event_kind_name(kind), robot_id, subject, detail);
    } else {
      spdlog::info("event {} robot {} {} {}", wire::event_kind_name(kind), robot_id, subject, detail);
    }
  }

  // ---- presence: spawn, take over, refuse, offline
  void handle_presence() {
    auto samples = presence.take();
    // in id order, so robots announced together spawn in the same order every run (determinism)
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples.info(i).valid_data) order.push_back(i);
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return samples[a].robot_id < samples[b].robot_id; });
    for (std::size_t i : order) {
      const dds_sample_info_t& info = samples.info(i);
      const picket_msg_RobotPresence& p = samples[i];
      const PresenceVerdict v = registry.on_presence({p.robot_id, p.session, info.publication_handle});
      switch (v) {
        case PresenceVerdict::kNewRobot: spawn(p); break;
        case PresenceVerdict::kTakeOver:
          links.at(p.robot_id)->watchdog.clear();
          emit(picket_msg_EVENT_TAKEN_OVER, p.robot_id, p.session, "robot_" + std::to_string(p.robot_id),
               "pid " + std::to_string(p.pid) + " took the body over");
          break;
        case PresenceVerdict::kDuplicateRefused:
          emit(picket_msg_EVENT_DUPLICATE_REFUSED, p.robot_id, p.session, "robot_" + std::to_string(p.robot_id),
               "robot " + std::to_string(p.robot_id) + " is already driven by a live process (session " +
                   std::to_string(registry.find(p.robot_id)->session) + "); pid " + std::to_string(p.pid) +
                   " refused");
          break;
        case PresenceVerdict::kRefreshed:
        case PresenceVerdict::kAlreadyRefused: break;
      }
    }
    // liveliness: an owner whose presence writer is no longer matched is gone
    const std::vector<dds_instance_handle_t> live = presence.matched_publications();
    const std::vector<std::uint64_t> handles(live.begin(), live.end());
    for (std::uint32_t id : registry.on_live_writers(handles)) {
      RobotLink& link = *links.at(id);
      link.watchdog.clear();
      world.set_wheel_speeds(id, 0.0, 0.0);
      link.applied_left = link.applied_right = 0.0;
      emit(picket_msg_EVENT_OFFLINE, id, registry.find(id)->session, "robot_" + std::to_string(id),
           "process gone (liveliness lost); body stopped and left in place");
    }
  }

  void spawn(const picket_msg_RobotPresence& p) {
    const std::uint32_t id = p.robot_id;
    std::optional<scenario::Pose2> pose;
    std::string where;
    if (auto spec = scenario::find_robot(scenario, id);
        spec && world.is_pose_free(spec->start, scenario::kPioneerFootprintRadius_m)) {
      pose = spec->start;
      where = "its scenario pose";
    } else if (p.has_pose) {
      const scenario::Pose2 asked{p.x_m, p.y_m, p.yaw_rad};
      if (world.is_pose_free(asked, scenario::kPioneerFootprintRadius_m)) {
        pose = asked;
        where = "the pose it asked for";
      }
    }
    if (!pose) {
      pose = world.free_spawn_point();
      where = "a free spawn point";
    }
    if (!pose) {
      registry.drop(id);
      emit(picket_msg_EVENT_SPAWN_FAILED, id, p.session, "robot_" + std::to_string(id),
           std::string("no free place: ") + (scenario::find_robot(scenario, id) ? "its scenario pose is taken, " : "") +
               (p.has_pose ? "the pose it asked for is taken, " : "no pose asked, ") + "and every spawn point is taken");
      return;
    }
    world.add_robot(id, *pose);
    registry.set_body(id);
    links.emplace(id, std::make_unique<RobotLink>(participant, id, scenario.physics.watchdog_s));
    links.at(id)->wheels.attach_to(waitset.handle());
    char buf[160];
    std::snprintf(buf, sizeof buf, "spawned at %s (%.2f, %.2f, %.0f deg) for pid %u", where.c_str(), pose->x_m,
                  pose->y_m, pose->yaw_rad * 180.0 / M_PI, p.pid);
    emit(picket_msg_EVENT_SPAWNED, id, p.session, "robot_" + std::to_string(id), buf);
  }

  // ---- commands: gate, watchdog, latency
  void drain_commands() {
    const double now_s = world.time_s();
    for (auto& [id, link_ptr] : links) {
      RobotLink& link = *link_ptr;
      auto samples = link.wheels.take();
      const RobotRecord* rec = registry.find(id);
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!samples.info(i).valid_data) continue;
        const picket_msg_WheelCommand& c = samples[i];
        const dds_time_t sent_at = samples.info(i).source_timestamp;
        // only the owning process steers the body
        if (rec == nullptr || !rec->online || c.session != rec->session) continue;
        const GatedCommand g = gate_command(c.left_rad_s, c.right_rad_s, scenario.physics.max_wheel_speed_rad_s);
        if (g.outcome == GateOutcome::kRejected) {
          ++link.rejected;
          ++stats.rejected;
          char buf[128];
          std::snprintf(buf, sizeof buf, "non-finite command (%g, %g) for frame %llu rejected", c.left_rad_s,
                        c.right_rad_s, static_cast<unsigned long long>(c.answers_frame));
          emit(picket_msg_EVENT_COMMAND_REJECTED, id, c.session, "robot_" + std::to_string(id), buf);
          continue;
        }
        if (g.outcome == GateOutcome::kClamped) {
          ++link.clamped;
          ++stats.clamped;
          char buf[128];
          std::snprintf(buf, sizeof buf, "command (%g, %g) clamped to +-%g rad/s", c.left_rad_s, c.right_rad_s,
                        scenario.physics.max_wheel_speed_rad_s);
          emit(picket_msg_EVENT_COMMAND_CLAMPED, id, c.session, "robot_" + std::to_string(id), buf);
        }
        link.watchdog.accept(g.left_rad_s, g.right_rad_s, now_s);
        if (!link.answered_any || c.answers_frame > link.last_answered_frame) {
          link.last_answered_frame = c.answers_frame;
          link.answered_any = true;
          ++link.frames_answered;
          // sensor-to-command: our publish time to the robot's write time (one machine, one clock), so
          // the figure is the robot's and the wire's, not how long this loop took to look
          for (const auto& [f, t] : link.published) {
            if (f == c.answers_frame) {
              link.last_latency_ms = static_cast<float>(static_cast<double>(sent_at - t) / 1e6);
              break;
            }
          }
        }
      }
    }
  }

  // ---- at a frame boundary: apply the commands that stand
  void apply_commands() {
    const double now_s = world.time_s();
    for (auto& [id, link_ptr] : links) {
      RobotLink& link = *link_ptr;
      const RobotRecord* rec = registry.find(id);
      double l = 0.0, r = 0.0;
      if (rec != nullptr && rec->online) link.watchdog.speeds_at(now_s, l, r);
      const bool stopped = link.watchdog.expired(now_s);
      if (rec != nullptr && rec->online && stopped != link.watchdog_stopped && link.answered_any) {
        emit(stopped ? picket_msg_EVENT_WATCHDOG_STOP : picket_msg_EVENT_WATCHDOG_RESUME, id, rec->session,
             "robot_" + std::to_string(id),
             stopped ? "no command for more than the watchdog; wheels stopped" : "commands resumed");
      }
      link.watchdog_stopped = stopped;
      world.set_wheel_speeds(id, l, r);
      link.applied_left = l;
      link.applied_right = r;
    }
    for (auto& [name, reader] : overrides) {
      auto samples = reader->take();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const dds_sample_info_t& info = samples.info(i);
        const bool gone = info.instance_state != DDS_IST_ALIVE;
        if (info.valid_data && samples[i].active && !gone) {
          const GatedCommand g =
              gate_command(samples[i].left_rad_s, samples[i].right_rad_s, scenario.physics.max_wheel_speed_rad_s);
          if (g.outcome == GateOutcome::kRejected) continue;
          if (!world.intruder_overridden(name)) emit(picket_msg_EVENT_OVERRIDE, 0, 0, name, "a person drives it");
          world.set_intruder_override(name, g.left_rad_s, g.right_rad_s);
        } else if (world.intruder_overridden(name) && (gone || (info.valid_data && !samples[i].active))) {
          world.clear_intruder_override(name);
          emit(picket_msg_EVENT_OVERRIDE, 0, 0, name, "back to its script");
        }
      }
    }
  }

  // ---- sensors for frame k
  // sense and publish robot by robot: a robot decides while the next one's frame renders, which spreads
  // the robots' wake-ups over the frame (measured: publishing all frames in one burst doubled p99 latency)
  void publish_sensors() {
    const std::vector<std::uint32_t> online = registry.online_ids();
    const bool camera_frame = cameras_on && frame % static_cast<std::uint64_t>(camera_every) == 0;
    const std::int64_t t_ns = to_ns(world.time_s());
    views.clear();
    if (cameras_on) camera.update_scene();
    const render::CameraModel& m = camera.model();
    const picket_msg_CameraIntrinsics intrinsics{
        static_cast<uint16_t>(m.width_px), static_cast<uint16_t>(m.height_px), static_cast<float>(m.fx()),
        static_cast<float>(m.fy()), static_cast<float>(m.cx()), static_cast<float>(m.cy()),
        static_cast<float>(m.min_range_m), static_cast<float>(m.max_range_m)};
    for (const std::uint32_t id : online) {
      RobotLink& link = *links.at(id);
      if (!link.linked()) continue;
      const SonarScan ranges = sonar.scan(id);
      if (camera_frame) {
        const CameraView& view = camera.render(id);
        for (const auto& v : view.intruders) {
          if (v.pixels > 0) views.push_back({id, v.name, v.pixels, static_cast<float>(v.distance_m)});
        }
        picket_msg_RgbdFrame f{};
        f.robot_id = id;
        f.frame = frame;
        f.sim_time_ns = t_ns;
        f.intrinsics = intrinsics;
        f.color_encoding = picket_msg_COLOR_RGB8;
        f.depth_encoding = picket_msg_DEPTH_MM_U16;
        // the C struct only borrows the buffers (_release false); dds_write copies them out
        f.color._buffer = const_cast<std::uint8_t*>(view.frame.rgb.data());
        f.color._length = f.color._maximum = static_cast<uint32_t>(view.frame.rgb.size());
        f.depth_mm._buffer = const_cast<std::uint16_t*>(view.frame.depth_mm.data());
        f.depth_mm._length = f.depth_mm._maximum = static_cast<uint32_t>(view.frame.depth_mm.size());
        f.color._release = f.depth_mm._release = false;
        link.rgbd.write(f);
      }
      picket_msg_SonarScan s{};
      s.robot_id = id;
      s.frame = frame;
      s.sim_time_ns = t_ns;
      for (std::size_t i = 0; i < ranges.size(); ++i) s.range_m[i] = static_cast<float>(ranges[i]);
      if (const auto pose = world.robot_pose(id)) {
        s.has_odom = true;
        s.odom_x_m = pose->x_m;
        s.odom_y_m = pose->y_m;
        s.odom_yaw_rad = pose->yaw_rad;
      }
      // the sonar goes last: robots decide on the sonar frame, so the image is already there; the clock is
      // read before the write, which returns only after local delivery (a robot may have answered by then)
      link.published.emplace_back(frame, dds_time());
      link.sonar.write(s);
      if (link.published.size() > kLatencyHistory) link.published.pop_front();
      ++link.frames_published;
    }
  }

  // ---- truth for frame k, and collision events for contacts that began
  void publish_truth() {
    std::vector<BodyState> all = world.bodies();
    std::vector<picket_msg_BodyTruth> bodies;
    bodies.reserve(all.size());
    for (const BodyState& b : all) {
      const bool moving = b.kind == BodyKind::kRobot || b.kind == BodyKind::kIntruder ||
                          moving_obstacles.count(b.name) != 0;
      if (!moving && frame != 0) continue;
      picket_msg_BodyTruth t{};
      t.name = const_cast<char*>(b.name.c_str());
      t.kind = to_msg(b.kind);
      t.robot_id = b.robot_id;
      t.x_m = b.x_m;
      t.y_m = b.y_m;
      t.yaw_rad = b.yaw_rad;
      t.vx_m_s = b.vx_m_s;
      t.vy_m_s = b.vy_m_s;
      t.yaw_rate_rad_s = b.yaw_rate_rad_s;
      bodies.push_back(t);
    }
    // contacts since the last truth, one per pair; a pair that was not touching before is a collision
    const std::vector<ContactEvent> contacts = world.take_contacts();
    std::set<std::pair<std::string, std::string>> pairs;
    for (const ContactEvent& c : contacts) {
      auto key = std::minmax(c.body_a_name, c.body_b_name);
      pairs.insert({key.first, key.second});
    }
    std::vector<picket_msg_ContactTruth> contact_msgs;
    for (const auto& pr : pairs) {
      contact_msgs.push_back({const_cast<char*>(pr.first.c_str()), const_cast<char*>(pr.second.c_str())});
      if (touching.count(pr) == 0) {
        emit(picket_msg_EVENT_COLLISION, robot_of(pr.first) ? robot_of(pr.first) : robot_of(pr.second), 0,
             pr.first + "," + pr.second, pr.first + " touched " + pr.second);
      }
    }
    touching = std::move(pairs);
    std::vector<picket_msg_CameraTruth> view_msgs;
    for (const auto& v : views) {
      view_msgs.push_back({v.robot_id, const_cast<char*>(v.intruder.c_str()), v.pixels, v.distance_m});
    }
    std::vector<picket_msg_RobotTruth> robots;
    for (const auto& [id, link_ptr] : links) {
      const RobotLink& l = *link_ptr;
      const RobotRecord* rec = registry.find(id);
      picket_msg_RobotTruth r{};
      r.robot_id = id;
      r.online = rec != nullptr && rec->online;
      r.session = rec != nullptr ? rec->session : 0;
      r.frames_published = l.frames_published;
      r.frames_answered = l.frames_answered;
      r.frames_late = l.frames_late;
      r.last_answered_frame = l.last_answered_frame;
      r.last_latency_ms = l.last_latency_ms;
      r.commands_rejected = l.rejected;
      r.commands_clamped = l.clamped;
      r.watchdog_stopped = l.watchdog_stopped;
      r.left_rad_s = l.applied_left;
      r.right_rad_s = l.applied_right;
      robots.push_back(r);
    }
    picket_msg_WorldTruth t{};
    t.frame = frame;
    t.sim_time_ns = to_ns(world.time_s());
    t.wall_time_s = seconds_since(start_wall);
    t.rtf = t.wall_time_s > 0.0 ? world.time_s() / t.wall_time_s : 0.0;
    t.scenario = const_cast<char*>(scenario.name.c_str());
    t.bodies = {static_cast<uint32_t>(bodies.size()), static_cast<uint32_t>(bodies.size()), bodies.data(), false};
    t.views = {static_cast<uint32_t>(view_msgs.size()), static_cast<uint32_t>(view_msgs.size()), view_msgs.data(),
               false};
    t.contacts = {static_cast<uint32_t>(contact_msgs.size()), static_cast<uint32_t>(contact_msgs.size()),
                  contact_msgs.data(), false};
    t.robots = {static_cast<uint32_t>(robots.size()), static_cast<uint32_t>(robots.size()), robots.data(), false};
    truth_writer.write(t);
  }

  static std::uint32_t robot_of(const std::string& name) {
    constexpr std::string_view kPrefix = "robot_";
    if (name.rfind(kPrefix, 0) != 0) return 0;
    return static_cast<std::uint32_t>(std::strtoul(name.c_str() + kPrefix.size(), nullptr, 10));
  }

  // ---- lockstep: wait until every online robot answered this frame, or the wall timeout
  void wait_for_answers() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.lockstep_timeout_s));
    for (;;) {
      drain_commands();
      bool all = true;
      for (std::uint32_t id : registry.online_ids()) {
        const RobotLink& l = *links.at(id);
        if (l.frames_published == 0) continue;
        if (!l.answered_any || l.last_answered_frame < frame) all = false;
      }
      if (all || shutdown.requested()) return;
      const auto now = Clock::now();
      if (now >= deadline) break;
      waitset.wait(std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now).count());
      handle_presence();
    }
    for (std::uint32_t id : registry.online_ids()) {
      RobotLink& l = *links.at(id);
      if (!l.answered_any || l.last_answered_frame < frame) {
        ++l.frames_late;
        ++stats.late_frames;
        emit(picket_msg_EVENT_LATE, id, registry.find(id)->session, "robot_" + std::to_string(id),
             "no answer to frame " + std::to_string(frame) + " within the lockstep timeout; last command stands");
      }
    }
  }

  // a monitor started beside the sim must not miss the first frames of its report
  void wait_for_truth_readers() {
    if (options.wait_truth_readers <= 0) return;
    const auto t0 = Clock::now();
    while (!shutdown.requested() &&
           truth_writer.matched_readers() < static_cast<std::uint32_t>(options.wait_truth_readers)) {
      if (seconds_since(t0) > options.wait_robots_timeout_s) {
        spdlog::warn("only {} of {} truth readers after {:.0f} s; starting anyway", truth_writer.matched_readers(),
                     options.wait_truth_readers, options.wait_robots_timeout_s);
        return;
      }
      waitset.wait(DDS_MSECS(20));
    }
  }

  void wait_for_robots() {
    if (options.clock != ClockMode::kLockstep || options.wait_robots <= 0) return;
    const auto t0 = Clock::now();
    spdlog::info("lockstep: waiting for {} robots to come online", options.wait_robots);
    auto ready = [this] {
      int n = 0;
      for (std::uint32_t id : registry.online_ids()) n += links.at(id)->linked() ? 1 : 0;
      return n;
    };
    while (!shutdown.requested() && ready() < options.wait_robots) {
      if (seconds_since(t0) > options.wait_robots_timeout_s) {
        spdlog::warn("lockstep: only {} of {} robots online after {:.0f} s; starting anyway",
                     registry.online_ids().size(), options.wait_robots, options.wait_robots_timeout_s);
        return;
      }
      waitset.wait(DDS_MSECS(50));
      handle_presence();
    }
  }

  void progress(bool force) {
    if (!force && seconds_since(last_progress) < options.progress_period_s) return;
    last_progress = Clock::now();
    const double wall = seconds_since(start_wall);
    // frames sent and answered since the last progress line, over every robot
    std::uint64_t sent = 0, answered = 0;
    for (const auto& [id, l] : links) {
      sent += l->frames_published;
      answered += l->frames_answered;
    }
    const std::uint64_t d_sent = sent - progress_sent, d_answered = answered - progress_answered;
    progress_sent = sent;
    progress_answered = answered;
    spdlog::info("t {:.1f} s sim, frame {}, rtf {:.2f}x, robots online {}/{}, answered {}/{} frames", world.time_s(),
                 frame, wall > 0 ? world.time_s() / wall : 0.0, registry.online_ids().size(), links.size(),
                 d_answered, d_sent);
  }

  RunStats run() {
    emit(picket_msg_EVENT_SIM_STARTED, 0, 0, scenario.name,
         std::string("clock ") + (options.clock == ClockMode::kLockstep ? "lockstep" : "realtime"));
    handle_presence();
    wait_for_truth_readers();
    wait_for_robots();
    start_wall = Clock::now();
    last_progress = start_wall;
    double busy_s = 0.0;
    const double step_s = world.step_s();
    while (!shutdown.requested()) {
      if (options.duration_s > 0.0 && world.time_s() >= options.duration_s - 1e-9) break;
      const auto frame_start = Clock::now();
      handle_presence();
      drain_commands();
      const bool lockstep = options.clock == ClockMode::kLockstep;
      // realtime applies what arrived during the last frame; lockstep applies the answers to this one
      if (!lockstep) apply_commands();
      publish_sensors();
      publish_truth();
      busy_s += seconds_since(frame_start);
      if (lockstep) {
        wait_for_answers();
        apply_commands();
      }
      const auto physics_start = Clock::now();
      for (long s = 0; s < steps_per_frame; ++s) {
        world.step();
        if (options.clock == ClockMode::kRealtime) {
          busy_s += seconds_since(physics_start) / static_cast<double>(steps_per_frame);
          pace(step_s);
        }
      }
      if (options.clock == ClockMode::kLockstep) busy_s += seconds_since(physics_start);
      ++frame;
      ++stats.frames;
      progress(false);
    }
    progress(true);
    stats.sim_time_s = world.time_s();
    stats.wall_time_s = seconds_since(start_wall);
    stats.rtf = stats.wall_time_s > 0 ? stats.sim_time_s / stats.wall_time_s : 0.0;
    stats.mean_frame_cost_ms = stats.frames > 0 ? 1000.0 * busy_s / static_cast<double>(stats.frames) : 0.0;
    emit(picket_msg_EVENT_SIM_STOPPING, 0, 0, scenario.name,
         shutdown.requested() ? "stopped by signal" : "duration reached");
    spdlog::info("done: {} frames, {:.1f} s sim in {:.1f} s wall, rtf {:.2f}x, {:.3f} ms per frame", stats.frames,
                 stats.sim_time_s, stats.wall_time_s, stats.rtf, stats.mean_frame_cost_ms);
    // let reliable readers (monitor, tests) get the last samples before the participant goes
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    return stats;
  }

  // realtime: sleep (reading commands as they come) until the wall clock catches up with sim time
  void pace(double) {
    const double target_wall_s = world.time_s() / options.rtf;
    for (;;) {
      const double ahead_s = target_wall_s - seconds_since(start_wall);
      if (ahead_s <= 0.0 || shutdown.requested()) return;
      waitset.wait(static_cast<dds_duration_t>(ahead_s * kNsPerS));
      drain_commands();
    }
  }

  scenario::Scenario scenario;
  ServerOptions options;
  wire::ShutdownSignal& shutdown;
  World world;
  SonarArray sonar;
  bool cameras_on;
  CameraRig camera;
  wire::Participant participant;
  wire::WaitSet waitset;
  wire::Reader<picket_msg_RobotPresence> presence;
  wire::Writer<picket_msg_WorldTruth> truth_writer;
  wire::Writer<picket_msg_SimEvent> event_writer;
  std::map<std::string, std::unique_ptr<wire::Reader<picket_msg_IntruderOverride>>> overrides;
  std::map<std::uint32_t, std::unique_ptr<RobotLink>> links;
  FleetRegistry registry;
  std::set<std::string> moving_obstacles;
  std::set<std::pair<std::string, std::string>> touching;
  struct ViewTruth {
    std::uint32_t robot_id;
    std::string intruder;
    std::uint32_t pixels;
    float distance_m;
  };
  std::vector<ViewTruth> views;
  long steps_per_frame{16};
  long camera_every{1};
  std::uint64_t frame{0};
  std::uint64_t event_seq{0};
  std::uint64_t progress_sent{0};      // frames published, at the last progress line
  std::uint64_t progress_answered{0};  // frames answered, at the last progress line
  RunStats stats;
  Clock::time_point start_wall{Clock::now()};
  Clock::time_point last_progress{Clock::now()};
};

SimServer::SimServer(scenario::Scenario scenario, ServerOptions options, wire::ShutdownSignal& shutdown)
    : impl_(std::make_unique<Impl>(std::move(scenario), options, shutdown)) {}
SimServer::~SimServer() = default;
RunStats SimServer::run() { return impl_->run(); }

}  // namespace picket::sim
