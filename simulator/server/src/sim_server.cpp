// the server loop: presence -> spawn / take-over / offline; commands -> admission -> watchdog -> wheels;
// sensors, truth and events out; lockstep waits for answers, realtime paces and spreads robots over the
// sensor period. The decisions are pure classes beside it (registry, spawn planner, admission, answer
// ledger, lockstep barrier, pacer, stall guard, contact onsets); the wire is in wire_convert.
#include "picket/sim/sim_server.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "picket/sim/contact_onsets.hpp"
#include "picket/sim/fleet_registry.hpp"
#include "picket/sim/ode_handles.hpp"
#include "picket/sim/pacing.hpp"
#include "picket/sim/random.hpp"
#include "picket/sim/sensor_pool.hpp"
#include "picket/sim/spawn_planner.hpp"
#include "picket/sim/world.hpp"
#include "robot_link.hpp"
#include "wire_convert.hpp"

namespace picket::sim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNsPerS = 1e9;
constexpr double kMaxRealtimeLag_s = 0.25;   // realtime: behind by more, the sim resumes from now
constexpr double kStallThreshold_s = 0.5;    // a gap this much longer than the loop waited is a stall
constexpr double kStallGrace_s = 2.5;        // after one: peers' silence is ours (1 s lease + rediscovery)
constexpr double kReportPeriod_s = 1.0;      // wall seconds between health and command-issue lines
constexpr dds_duration_t kExitAckTimeout = DDS_SECS(2);  // at exit: the last truth and events arrive

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
std::int64_t to_ns(double t_s) { return static_cast<std::int64_t>(std::llround(t_s * kNsPerS)); }
std::string robot_name(std::uint32_t id) { return "robot_" + std::to_string(id); }

std::string senders_text(const std::map<std::string, std::uint64_t>& senders) {
  std::string out;
  for (const auto& [who, n] : senders) out += (out.empty() ? "" : ", ") + who + " x" + std::to_string(n);
  return out;
}

}  // namespace

void validate(const ServerOptions& o) {
  auto finite_positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0) throw std::invalid_argument(std::string(name) + " must be a finite number > 0");
  };
  finite_positive(o.rtf, "--rtf");
  if (o.rtf > 1000.0) throw std::invalid_argument("--rtf must be at most 1000");
  if (!std::isfinite(o.duration_s) || o.duration_s < 0.0) {
    throw std::invalid_argument("--duration must be a finite number >= 0");
  }
  finite_positive(o.wait_robots_timeout_s, "--wait-robots-timeout");
  finite_positive(o.wait_truth_readers_timeout_s, "--wait-truth-readers-timeout");
  finite_positive(o.lockstep_timeout_s, "--lockstep-timeout");
  finite_positive(o.progress_period_s, "--progress-period");
  if (o.sensor_threads > 64) throw std::invalid_argument("--sensor-threads must be 0..64");
  if (o.wait_robots < 0 || o.wait_robots > 10'000) throw std::invalid_argument("--wait-robots must be 0..10000");
  if (o.wait_truth_readers < 0 || o.wait_truth_readers > 1'000) {
    throw std::invalid_argument("--wait-truth-readers must be 0..1000");
  }
}

struct SimServer::Impl {
  Impl(scenario::Scenario sc, ServerOptions opt, wire::ShutdownSignal& stop)
      : scenario(std::move(sc)),
        options(std::move(opt)),
        shutdown(stop),
        world(scenario),
        cameras_on(options.cameras && scenario.camera.enabled),
        camera(world),
        sensors(world, camera, options.sensor_threads),
        spawn_planner(scenario),
        steps_per_frame(std::max<long>(1, std::lround(scenario.sonar.period_s / scenario.physics.step_s))),
        camera_every(std::max<long>(1, std::lround(scenario.camera.period_s / scenario.sonar.period_s))),
        phases(options.clock == ClockMode::kRealtime ? steps_per_frame : 1),
        barrier(options.lockstep_timeout_s),
        pacer(options.rtf, kMaxRealtimeLag_s),
        stall(kStallThreshold_s, kStallGrace_s),
        issues(kReportPeriod_s),
        faults(options.faults),
        waitset(participant),
        presence(participant, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
        truth_writer(participant, std::string(wire::kSimTruthTopic), wire::Profile::kTruth),
        event_writer(participant, std::string(wire::kSimEventsTopic), wire::Profile::kEvent) {
    validate(options);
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

  // ---- the run: wait for the fleet, then one sensor frame per turn until the duration or a signal
  RunStats run() {
    emit(picket_msg_EVENT_SIM_STARTED, 0, 0, scenario.name,
         std::string("clock ") + (lockstep() ? "lockstep" : "realtime"));
    if (!faults.none()) emit(picket_msg_EVENT_FAULT, 0, 0, "sensors", "injected: " + faults.describe());
    handle_presence();
    wait_for_truth_readers();
    wait_for_robots();
    start_wall = last_progress = last_report = Clock::now();
    pacer.start(0.0, world.time_s());
    while (!shutdown.requested() && !duration_reached()) {
      handle_presence();
      drain_commands();
      if (lockstep()) {
        lockstep_frame();
      } else {
        realtime_frame();
      }
      ++frame;
      ++stats.frames;
      report(false);
      progress(false);
    }
    return finish();
  }

  bool lockstep() const { return options.clock == ClockMode::kLockstep; }
  bool duration_reached() const { return options.duration_s > 0.0 && world.time_s() >= options.duration_s - 1e-9; }

  // lockstep: sense every robot at the frame boundary, wait for their answers, apply them, step
  void lockstep_frame() {
    const auto t0 = Clock::now();
    send_frames(registry.online_ids());
    publish_truth();
    busy_s += seconds_since(t0);
    wait_for_answers();
    for (std::uint32_t id : all_link_ids()) apply_command(id);
    apply_overrides();
    const auto physics_start = Clock::now();
    for (long s = 0; s < steps_per_frame; ++s) world.step();
    busy_s += seconds_since(physics_start);
  }

  // realtime: each robot is sensed at its own step of the period (its standing command applied just
  // before), truth at the period's start; every step paced to the wall clock
  void realtime_frame() {
    for (long s = 0; s < steps_per_frame && !shutdown.requested(); ++s) {
      const auto t0 = Clock::now();
      std::vector<std::uint32_t> due;
      for (std::uint32_t id : all_link_ids()) {
        if (phases.phase_of(id) == s) due.push_back(id);
      }
      if (s == 0) apply_overrides();
      for (std::uint32_t id : due) apply_command(id);
      std::vector<std::uint32_t> sensed;
      for (std::uint32_t id : registry.online_ids()) {
        if (phases.phase_of(id) == s) sensed.push_back(id);
      }
      send_frames(sensed);
      if (s == 0) publish_truth();
      world.step();
      busy_s += seconds_since(t0);
      pace();
    }
  }

  // ---- presence: spawn, take over, refuse, offline
  void handle_presence() {
    struct Announced {
      PresenceRead read;
      PresenceInfo info;
    };
    std::vector<Announced> announced;
    for (;;) {
      auto samples = presence.take();
      if (samples.empty()) break;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!samples.info(i).valid_data) continue;
        const auto who = presence.publication_identity(samples.info(i).publication_handle);
        if (!who) continue;  // its writer is gone already
        const PresenceRead r = from_wire(samples[i]);
        announced.push_back({r, {r.robot_id, r.session, who->writer, who->participant}});
      }
    }
    // in id order, so robots announced together spawn in the same order every run (determinism)
    std::stable_sort(announced.begin(), announced.end(),
                     [](const Announced& a, const Announced& b) { return a.read.robot_id < b.read.robot_id; });
    for (const Announced& a : announced) on_presence(a.read, a.info);
    // liveliness: an owner whose presence writer is no longer matched is gone, unless the silence was ours
    if (stall.in_grace(seconds_since(start_wall))) return;
    std::vector<Guid> live;
    for (dds_instance_handle_t h : presence.matched_publications()) {
      if (auto who = presence.publication_identity(h)) live.push_back(who->writer);
    }
    for (std::uint32_t id : registry.on_live_writers(live)) {
      RobotLink& link = *links.at(id);
      link.watchdog.clear();
      world.set_wheel_speeds(id, 0.0, 0.0);
      link.applied_left = link.applied_right = 0.0;
      emit(picket_msg_EVENT_OFFLINE, id, registry.find(id)->session, robot_name(id),
           "process gone (liveliness lost); body stopped and left in place");
    }
  }

  void on_presence(const PresenceRead& p, const PresenceInfo& info) {
    switch (registry.on_presence(info)) {
      case PresenceVerdict::kNewRobot: spawn(p); break;
      case PresenceVerdict::kTakeOver:
        links.at(p.robot_id)->watchdog.clear();
        emit(picket_msg_EVENT_TAKEN_OVER, p.robot_id, p.session, robot_name(p.robot_id),
             "pid " + std::to_string(p.pid) + " took the body over");
        break;
      case PresenceVerdict::kDuplicateRefused:
        emit(picket_msg_EVENT_DUPLICATE_REFUSED, p.robot_id, p.session, robot_name(p.robot_id),
             "robot " + std::to_string(p.robot_id) + " is already driven by a live process (session " +
                 std::to_string(registry.find(p.robot_id)->session) + "); pid " + std::to_string(p.pid) +
                 " refused (writer " + wire::guid_text(info.writer) + ")");
        break;
      case PresenceVerdict::kRefreshed:
      case PresenceVerdict::kAlreadyRefused: break;
    }
  }

  void spawn(const PresenceRead& p) {
    const std::uint32_t id = p.robot_id;
    const SpawnPlan plan = spawn_planner.plan(id, p.asked, [this](const scenario::Pose2& pose) {
      return world.is_pose_free(pose, scenario::kPioneerFootprintRadius_m);
    });
    if (!plan.pose) {
      registry.drop(id);
      emit(picket_msg_EVENT_SPAWN_FAILED, id, p.session, robot_name(id), plan.failure);
      return;
    }
    world.add_robot(id, *plan.pose);
    registry.set_body(id);
    links.emplace(id, std::make_unique<RobotLink>(participant, id, scenario.physics.watchdog_s));
    links.at(id)->wheels.attach_to(waitset.handle());
    char buf[160];
    std::snprintf(buf, sizeof buf, "spawned at %s (%.2f, %.2f, %.0f deg) for pid %u",
                  std::string(spawn_source_text(plan.source)).c_str(), plan.pose->x_m, plan.pose->y_m,
                  plan.pose->yaw_rad * 180.0 / M_PI, p.pid);
    emit(picket_msg_EVENT_SPAWNED, id, p.session, robot_name(id), buf);
  }

  // ---- commands: admission by DDS identity, the gate, the watchdog, the answer ledger
  void drain_commands() {
    const double now_s = world.time_s();
    for (auto& [id, link_ptr] : links) {
      RobotLink& link = *link_ptr;
      const RobotRecord* owner = registry.find(id);
      for (;;) {
        auto samples = link.wheels.take();
        if (samples.empty()) break;
        for (std::size_t i = 0; i < samples.size(); ++i) {
          if (!samples.info(i).valid_data) continue;
          const picket_msg_WheelCommand& c = samples[i];
          const auto who = link.wheels.publication_identity(samples.info(i).publication_handle);
          const Guid sender = who ? who->participant : Guid{};
          const Admission a = admit_command(owner, sender, c.session, c.left_rad_s, c.right_rad_s,
                                            scenario.physics.max_wheel_speed_rad_s);
          if (a.issue) note_issue(id, *a.issue, sender, c);
          if (!a.apply) continue;
          link.watchdog.accept(a.gated.left_rad_s, a.gated.right_rad_s, now_s);
          link.ledger.on_answer(c.answers_frame, samples.info(i).source_timestamp);
        }
      }
    }
  }

  void note_issue(std::uint32_t id, CommandIssue issue, const Guid& sender, const picket_msg_WheelCommand& c) {
    const auto report = issues.count(id, issue, wire::guid_text(sender), seconds_since(start_wall));
    if (report) report_issue(*report, &c);
  }

  // one line (and event) per robot and issue: the first at once, then at most one per report period
  void report_issue(const CommandIssueLog::Report& r, const picket_msg_WheelCommand* first) {
    const RobotRecord* owner = registry.find(r.robot_id);
    const std::uint64_t session = owner != nullptr ? owner->session : 0;
    char buf[160];
    std::string detail;
    if (r.issue == CommandIssue::kNonFinite && first != nullptr) {
      std::snprintf(buf, sizeof buf, "non-finite command (%g, %g) for frame %llu rejected", first->left_rad_s,
                    first->right_rad_s, static_cast<unsigned long long>(first->answers_frame));
      detail = buf;
    } else if (r.issue == CommandIssue::kClamped && first != nullptr) {
      std::snprintf(buf, sizeof buf, "command (%g, %g) clamped to +-%g rad/s", first->left_rad_s, first->right_rad_s,
                    scenario.physics.max_wheel_speed_rad_s);
      detail = buf;
    } else {
      detail = std::to_string(r.count) + " command(s) " + std::string(command_issue_name(r.issue)) +
               (r.issue == CommandIssue::kClamped ? " (clamped)" : " (refused)");
    }
    detail += "; from " + senders_text(r.senders);
    switch (r.issue) {
      case CommandIssue::kNonFinite: emit(picket_msg_EVENT_COMMAND_REJECTED, r.robot_id, session, robot_name(r.robot_id), detail); break;
      case CommandIssue::kClamped: emit(picket_msg_EVENT_COMMAND_CLAMPED, r.robot_id, session, robot_name(r.robot_id), detail); break;
      case CommandIssue::kForeign:
      case CommandIssue::kWrongSession:
        emit(picket_msg_EVENT_COMMAND_FOREIGN, r.robot_id, session, robot_name(r.robot_id), detail);
        break;
      case CommandIssue::kNoOwner: spdlog::debug("robot {}: {}", r.robot_id, detail); break;
    }
  }

  // at the robot's frame: the command that stands (or zero, by the watchdog) goes to the wheels
  void apply_command(std::uint32_t id) {
    const double now_s = world.time_s();
    RobotLink& link = *links.at(id);
    const RobotRecord* rec = registry.find(id);
    const bool online = rec != nullptr && rec->online;
    double l = 0.0, r = 0.0;
    if (online) link.watchdog.speeds_at(now_s, l, r);
    const bool stopped = link.watchdog.expired(now_s);
    if (online && stopped != link.watchdog_stopped && link.ledger.answered_any()) {
      emit(stopped ? picket_msg_EVENT_WATCHDOG_STOP : picket_msg_EVENT_WATCHDOG_RESUME, id, rec->session,
           robot_name(id), stopped ? "no command for more than the watchdog; wheels stopped" : "commands resumed");
    }
    link.watchdog_stopped = stopped;
    world.set_wheel_speeds(id, l, r);
    link.applied_left = l;
    link.applied_right = r;
  }

  void apply_overrides() {
    for (auto& [name, reader] : overrides) {
      auto samples = reader->take();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const dds_sample_info_t& info = samples.info(i);
        const bool gone = info.instance_state != DDS_IST_ALIVE;
        const OverrideRead o = info.valid_data ? from_wire(samples[i]) : OverrideRead{};
        if (info.valid_data && o.active && !gone) {
          const GatedCommand g = gate_command(o.left_rad_s, o.right_rad_s, scenario.physics.max_wheel_speed_rad_s);
          if (g.outcome == GateOutcome::kRejected) continue;
          if (!world.intruder_overridden(name)) emit(picket_msg_EVENT_OVERRIDE, 0, 0, name, "a person drives it");
          world.set_intruder_override(name, g.left_rad_s, g.right_rad_s);
        } else if (world.intruder_overridden(name) && (gone || (info.valid_data && !o.active))) {
          world.clear_intruder_override(name);
          emit(picket_msg_EVENT_OVERRIDE, 0, 0, name, "back to its script");
        }
      }
    }
  }

  std::vector<std::uint32_t> all_link_ids() const {
    std::vector<std::uint32_t> ids;
    for (const auto& [id, l] : links) ids.push_back(id);
    return ids;
  }

  // ---- sensors: sense and send robot by robot (a robot decides while the next one's frame renders);
  // injected faults withhold or delay a frame
  void send_frames(const std::vector<std::uint32_t>& ids) {
    const bool camera_frame = cameras_on && frame % static_cast<std::uint64_t>(camera_every) == 0;
    const std::int64_t t_ns = to_ns(world.time_s());
    std::vector<std::uint32_t> sensed;
    for (const std::uint32_t id : ids) {
      RobotLink& link = *links.at(id);
      if (!link.linked()) continue;
      const double drop_pct = faults.for_robot(id).drop_pct;
      if (drop_pct > 0.0 && drops_frame(id, drop_pct)) {
        ++link.frames_dropped;
        continue;
      }
      sensed.push_back(id);
    }
    if (sensed.empty()) return;
    if (camera_frame) camera.update_scene();
    // robot i is sent while robot i+1 is read (on the pool's threads)
    sensors.sense_all(sensed, camera_frame, [&](const RobotSensing& r) { send_frame(r, t_ns); });
  }

  void send_frame(const RobotSensing& r, std::int64_t t_ns) {
    const std::uint32_t id = r.robot_id;
    RobotLink& link = *links.at(id);
    const picket_msg_SonarScan s = to_sonar_sample(id, frame, t_ns, r.sonar, world.robot_pose(id));
    const CameraView* view = r.camera;
    if (view != nullptr) {
      for (const auto& v : view->intruders) {
        if (v.pixels > 0) views.push_back({id, v.name, v.pixels, static_cast<float>(v.distance_m)});
      }
    }
    const double latency_ms = faults.for_robot(id).latency_ms;
    if (latency_ms > 0.0) {
      DelayedFrame d;
      d.due = Clock::now() +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(latency_ms));
      d.sonar = s;
      d.frame = frame;
      d.sim_time_ns = t_ns;
      if (view != nullptr) {
        d.has_rgbd = true;
        d.intrinsics = to_intrinsics(camera.model());
        d.rgb = view->frame.rgb;
        d.depth_mm = view->frame.depth_mm;
      }
      link.delayed.push_back(std::move(d));
      return;
    }
    if (view != nullptr) {
      link.rgbd.write(
          to_rgbd_sample(id, frame, t_ns, to_intrinsics(camera.model()), view->frame.rgb, view->frame.depth_mm));
    }
    send_sonar(link, s);
  }

  // the sonar goes last: robots decide on the sonar frame, so the image is already there; the clock is
  // read before the write, which returns only after local delivery (a robot may have answered by then)
  static void send_sonar(RobotLink& link, const picket_msg_SonarScan& s) {
    link.ledger.on_published(s.frame, dds_time());
    link.sonar.write(s);
  }

  // Sends the delayed frames that are due; returns the wall seconds until the next one (or `cap_s`).
  double send_due_frames(double cap_s) {
    const auto now = Clock::now();
    double next_s = cap_s;
    for (auto& [id, link_ptr] : links) {
      RobotLink& link = *link_ptr;
      while (!link.delayed.empty() && link.delayed.front().due <= now) {
        const DelayedFrame& d = link.delayed.front();
        if (d.has_rgbd) link.rgbd.write(to_rgbd_sample(id, d.frame, d.sim_time_ns, d.intrinsics, d.rgb, d.depth_mm));
        send_sonar(link, d.sonar);
        link.delayed.pop_front();
      }
      if (!link.delayed.empty()) {
        next_s = std::min(next_s, std::chrono::duration<double>(link.delayed.front().due - now).count());
      }
    }
    return next_s;
  }

  // deterministic from the scenario seed, the robot and the frame: the same frames drop in every run
  bool drops_frame(std::uint32_t id, double pct) const {
    const std::uint64_t z = derive_seed(derive_seed(scenario.seed, id), frame);
    return static_cast<double>(z >> 11) * 0x1.0p-53 * 100.0 < pct;
  }

  // ---- truth for frame k, and collision events for contacts that began
  void publish_truth() {
    TruthFrame t;
    std::map<std::string, std::uint32_t> robot_of;  // body name -> robot id, for collision events
    for (BodyState& b : world.bodies()) {
      if (b.kind == BodyKind::kRobot) robot_of[b.name] = b.robot_id;
      const bool moving = b.kind == BodyKind::kRobot || b.kind == BodyKind::kIntruder || moving_obstacles.count(b.name) != 0;
      if (moving || frame == 0) t.bodies.push_back(std::move(b));
    }
    std::vector<BodyPair> recorded;
    for (const ContactEvent& c : world.take_contacts()) recorded.emplace_back(c.body_a_name, c.body_b_name);
    const ContactUpdate contacts = onsets.update(recorded);
    for (const BodyPair& p : contacts.onsets) {
      const auto a = robot_of.find(p.first), b = robot_of.find(p.second);
      const std::uint32_t robot = a != robot_of.end() ? a->second : (b != robot_of.end() ? b->second : 0);
      emit(picket_msg_EVENT_COLLISION, robot, 0, p.first + "," + p.second, p.first + " touched " + p.second);
    }
    for (const auto& [id, link_ptr] : links) t.robots.push_back(status_of(id, *link_ptr));
    t.frame = frame;
    t.sim_time_ns = to_ns(world.time_s());
    t.wall_time_s = seconds_since(start_wall);
    t.rtf = t.wall_time_s > 0.0 ? world.time_s() / t.wall_time_s : 0.0;
    t.scenario = &scenario.name;
    t.views = &views;
    t.contacts = &contacts.touching;
    truth_writer.write(truth_message.build(t));
    views.clear();
  }

  RobotStatus status_of(std::uint32_t id, const RobotLink& l) const {
    const RobotRecord* rec = registry.find(id);
    RobotStatus r;
    r.robot_id = id;
    r.online = rec != nullptr && rec->online;
    r.session = rec != nullptr ? rec->session : 0;
    r.frames_published = l.ledger.frames_published();
    r.frames_answered = l.ledger.frames_answered();
    r.frames_late = l.ledger.frames_late();
    r.last_answered_frame = l.ledger.last_answered_frame();
    r.last_latency_ms = l.ledger.last_latency_ms();
    r.commands_rejected = static_cast<std::uint32_t>(issues.total(id, CommandIssue::kNonFinite));
    r.commands_clamped = static_cast<std::uint32_t>(issues.total(id, CommandIssue::kClamped));
    r.commands_foreign = static_cast<std::uint32_t>(issues.total(id, CommandIssue::kForeign) +
                                                    issues.total(id, CommandIssue::kWrongSession));
    r.presence_refused = rec != nullptr ? rec->presence_refused : 0;
    r.watchdog_stopped = l.watchdog_stopped;
    r.left_rad_s = l.applied_left;
    r.right_rad_s = l.applied_right;
    r.frames_dropped = l.frames_dropped;
    r.injected_latency_ms = static_cast<float>(faults.for_robot(id).latency_ms);
    return r;
  }

  // ---- waiting: every wait beats the stall guard and sends delayed frames on time
  void wait(double timeout_s) {
    const double until_next_s = send_due_frames(timeout_s);
    const double w = std::max(0.0, std::min(timeout_s, until_next_s));
    waitset.wait(static_cast<dds_duration_t>(w * kNsPerS));
    beat(w);
    send_due_frames(0.0);
  }

  void beat(double waited_s) {
    if (!stall.beat(seconds_since(start_wall), waited_s)) return;
    spdlog::warn("the sim itself stalled for {:.1f} s (paused or starved): robots are not declared offline for "
                 "its silence for {:.1f} s; realtime resumes from now", stall.last_stall_s(), kStallGrace_s);
    emit(picket_msg_EVENT_HEALTH, 0, 0, "stall",
         "the sim stalled for " + std::to_string(stall.last_stall_s()) + " s; realtime resumes from now");
  }

  // lockstep: until every online robot answered its newest frame (and got any delayed one), or the timeout
  void wait_for_answers() {
    barrier.open(seconds_since(start_wall));
    for (;;) {
      drain_commands();
      if (awaited().empty() || shutdown.requested()) return;
      const double left_s = barrier.remaining_s(seconds_since(start_wall));
      if (left_s <= 0.0) break;
      wait(left_s);
      handle_presence();
    }
    for (std::uint32_t id : awaited()) {
      links.at(id)->ledger.on_late();
      ++stats.late_frames;
      emit(picket_msg_EVENT_LATE, id, registry.find(id)->session, robot_name(id),
           "no answer to frame " + std::to_string(frame) + " within the lockstep timeout; last command stands");
    }
  }

  std::vector<std::uint32_t> awaited() const {
    std::vector<std::pair<std::uint32_t, const AnswerLedger*>> online;
    std::vector<std::uint32_t> held;
    for (std::uint32_t id : registry.online_ids()) {
      const RobotLink& l = *links.at(id);
      if (!l.delayed.empty()) held.push_back(id);
      else online.emplace_back(id, &l.ledger);
    }
    std::vector<std::uint32_t> ids = LockstepBarrier::missing(online);
    ids.insert(ids.end(), held.begin(), held.end());
    std::sort(ids.begin(), ids.end());
    return ids;
  }

  // realtime: sleep (reading commands as they come) until the wall clock catches up with sim time
  void pace() {
    const double behind_s = pacer.resync(world.time_s(), seconds_since(start_wall));
    if (behind_s > 0.0) {
      ++resyncs;
      dropped_wall_s += behind_s;
    }
    for (;;) {
      const double ahead_s = pacer.wait_s(world.time_s(), seconds_since(start_wall));
      if (ahead_s <= 0.0 || shutdown.requested()) return;
      wait(ahead_s);
      drain_commands();
      if (stall.in_grace(seconds_since(start_wall))) pacer.resync(world.time_s(), seconds_since(start_wall));
    }
  }

  // a monitor started beside the sim must not miss the first frames of its report
  void wait_for_truth_readers() {
    if (options.wait_truth_readers <= 0) return;
    const auto t0 = Clock::now();
    while (!shutdown.requested() &&
           truth_writer.matched_readers() < static_cast<std::uint32_t>(options.wait_truth_readers)) {
      if (seconds_since(t0) > options.wait_truth_readers_timeout_s) {
        spdlog::warn("only {} of {} truth readers after {:.0f} s; starting anyway", truth_writer.matched_readers(),
                     options.wait_truth_readers, options.wait_truth_readers_timeout_s);
        return;
      }
      waitset.wait(DDS_MSECS(20));
    }
  }

  void wait_for_robots() {
    if (!lockstep() || options.wait_robots <= 0) return;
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

  // ---- health and command issues: at most one line per kind per period, as warnings and sim/events
  void report(bool force) {
    if (!force && seconds_since(last_report) < kReportPeriod_s) return;
    last_report = Clock::now();
    for (const CommandIssueLog::Report& r : issues.due(seconds_since(start_wall))) report_issue(r, nullptr);
    reload_faults();
    const std::vector<std::string> ode = OdeLibrary::take_messages();
    if (!ode.empty()) health("ode", std::to_string(ode.size()) + " ODE message(s); last: " + ode.back());
    check_writes(truth_writer);
    check_writes(event_writer);
    for (auto& [id, l] : links) {
      check_writes(l->sonar);
      check_writes(l->rgbd);
    }
    if (world.dropped_contacts() > reported_dropped_contacts) {
      health("contacts", std::to_string(world.dropped_contacts() - reported_dropped_contacts) +
                             " contact record(s) dropped (nobody took them)");
      reported_dropped_contacts = world.dropped_contacts();
    }
    if (resyncs > 0) {
      health("realtime", "behind realtime " + std::to_string(resyncs) + " time(s), " +
                             std::to_string(dropped_wall_s) + " s not caught up (resumed from now)");
      resyncs = 0;
      dropped_wall_s = 0.0;
    }
  }

  template <class T>
  void check_writes(const wire::Writer<T>& w) {
    std::uint64_t& seen = reported_failed_writes[w.topic_name()];
    if (w.failed_writes() == seen) return;
    const std::uint64_t n = w.failed_writes() - seen;
    seen = w.failed_writes();
    health("writes:" + w.topic_name(), std::to_string(n) + " write(s) failed on " + w.topic_name() + " (last " +
                                           wire::return_code_name(w.last_error()) + ")");
  }

  void health(const std::string& subject, const std::string& detail) {
    spdlog::warn("health {}: {}", subject, detail);
    emit(picket_msg_EVENT_HEALTH, 0, 0, subject, detail, /*logged=*/true);
  }

  // the fault file replaces every injected fault when its contents change; a bad file keeps the old ones
  void reload_faults() {
    if (options.fault_file.empty()) return;
    std::error_code ec;
    const auto mtime = std::filesystem::last_write_time(options.fault_file, ec);
    if (ec || mtime == fault_file_mtime) return;
    fault_file_mtime = mtime;
    try {
      SensorFaults next = SensorFaults::parse_file(read_text(options.fault_file), options.fault_file);
      if (next == faults) return;
      faults = std::move(next);
      spdlog::warn("sensor faults now: {}", faults.describe());
      emit(picket_msg_EVENT_FAULT, 0, 0, "sensors", "injected: " + faults.describe());
    } catch (const std::exception& e) {
      spdlog::warn("fault file not applied: {}", e.what());
    }
  }

  static std::string read_text(const std::string& path);

  void progress(bool force) {
    if (!force && seconds_since(last_progress) < options.progress_period_s) return;
    last_progress = Clock::now();
    const double wall = seconds_since(start_wall);
    // frames sent and answered since the last progress line, over every robot
    std::uint64_t sent = 0, answered = 0;
    for (const auto& [id, l] : links) {
      sent += l->ledger.frames_published();
      answered += l->ledger.frames_answered();
    }
    const std::uint64_t d_sent = sent - progress_sent, d_answered = answered - progress_answered;
    progress_sent = sent;
    progress_answered = answered;
    spdlog::info("t {:.1f} s sim, frame {}, rtf {:.2f}x, robots online {}/{}, answered {}/{} frames", world.time_s(),
                 frame, wall > 0 ? world.time_s() / wall : 0.0, registry.online_ids().size(), links.size(),
                 d_answered, d_sent);
  }

  RunStats finish() {
    progress(true);
    report(true);
    stats.sim_time_s = world.time_s();
    stats.wall_time_s = seconds_since(start_wall);
    stats.rtf = stats.wall_time_s > 0 ? stats.sim_time_s / stats.wall_time_s : 0.0;
    stats.mean_frame_cost_ms = stats.frames > 0 ? 1000.0 * busy_s / static_cast<double>(stats.frames) : 0.0;
    for (const auto& [id, l] : links) {
      stats.rejected += issues.total(id, CommandIssue::kNonFinite);
      stats.clamped += issues.total(id, CommandIssue::kClamped);
      stats.foreign += issues.total(id, CommandIssue::kForeign) + issues.total(id, CommandIssue::kWrongSession);
    }
    emit(picket_msg_EVENT_SIM_STOPPING, 0, 0, scenario.name,
         shutdown.requested() ? "stopped by signal" : "duration reached");
    spdlog::info("done: {} frames, {:.1f} s sim in {:.1f} s wall, rtf {:.2f}x, {:.3f} ms per frame", stats.frames,
                 stats.sim_time_s, stats.wall_time_s, stats.rtf, stats.mean_frame_cost_ms);
    // reliable readers (monitor, tests) get the last samples before the participant goes
    if (!truth_writer.wait_for_acks(kExitAckTimeout) || !event_writer.wait_for_acks(kExitAckTimeout)) {
      spdlog::warn("not every truth or event reader acknowledged the last samples within {} s",
                   kExitAckTimeout / DDS_NSECS_IN_SEC);
    }
    return stats;
  }

  // ---- events
  void emit(picket_msg_EventKind kind, std::uint32_t robot_id, std::uint64_t session, const std::string& subject,
            const std::string& detail, bool logged = false) {
    const EventRecord e{event_seq++, to_ns(world.time_s()), frame, kind, robot_id, session, subject, detail};
    event_writer.write(to_wire(e));
    if (logged) return;
    const bool noisy = kind == picket_msg_EVENT_LATE || kind == picket_msg_EVENT_COMMAND_CLAMPED ||
                       kind == picket_msg_EVENT_COLLISION;
    const bool warning = kind == picket_msg_EVENT_COMMAND_FOREIGN || kind == picket_msg_EVENT_DUPLICATE_REFUSED;
    const auto level = noisy ? spdlog::level::debug : (warning ? spdlog::level::warn : spdlog::level::info);
    spdlog::log(level, "event {} robot {} {} {}", wire::event_kind_name(kind), robot_id, subject, detail);
  }

  scenario::Scenario scenario;
  ServerOptions options;
  wire::ShutdownSignal& shutdown;
  World world;
  bool cameras_on;
  CameraRig camera;
  SensorPool sensors;
  SpawnPlanner spawn_planner;
  long steps_per_frame;
  long camera_every;
  FramePhases phases;
  LockstepBarrier barrier;
  RealtimePacer pacer;
  StallGuard stall;
  CommandIssueLog issues;
  ContactOnsets onsets;
  SensorFaults faults;
  std::filesystem::file_time_type fault_file_mtime{};
  FleetRegistry registry;
  std::set<std::string> moving_obstacles;
  std::vector<ViewTruth> views;  // camera truth since the last truth frame
  TruthMessage truth_message;
  wire::Participant participant;
  wire::WaitSet waitset;
  wire::Reader<picket_msg_RobotPresence> presence;
  wire::Writer<picket_msg_WorldTruth> truth_writer;
  wire::Writer<picket_msg_SimEvent> event_writer;
  std::map<std::string, std::unique_ptr<wire::Reader<picket_msg_IntruderOverride>>> overrides;
  std::map<std::uint32_t, std::unique_ptr<RobotLink>> links;
  std::uint64_t frame{0};
  std::uint64_t event_seq{0};
  std::uint64_t progress_sent{0};      // frames published, at the last progress line
  std::uint64_t progress_answered{0};  // frames answered, at the last progress line
  std::map<std::string, std::uint64_t> reported_failed_writes;  // topic -> failed writes already reported
  std::uint64_t reported_dropped_contacts{0};
  std::uint64_t resyncs{0};       // realtime resyncs since the last report
  double dropped_wall_s{0.0};     // wall seconds they gave up
  double busy_s{0.0};             // wall time spent in physics, sensors and publishing
  RunStats stats;
  Clock::time_point start_wall{Clock::now()};
  Clock::time_point last_progress{Clock::now()};
  Clock::time_point last_report{Clock::now()};
};

std::string SimServer::Impl::read_text(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw std::invalid_argument(path + ": cannot be read");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  return text;
}

SimServer::SimServer(scenario::Scenario scenario, ServerOptions options, wire::ShutdownSignal& shutdown)
    : impl_(std::make_unique<Impl>(std::move(scenario), std::move(options), shutdown)) {}
SimServer::~SimServer() = default;
RunStats SimServer::run() { return impl_->run(); }

}  // namespace picket::sim
