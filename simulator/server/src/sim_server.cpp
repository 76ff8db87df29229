// the server loop: presence -> spawn / take-over / offline; commands -> admission -> watchdog -> wheels;
// sensors, truth and events out; lockstep waits for answers, realtime paces and spreads robots over the
// sensor period. What the loop decides is in pure units beside it (options, registry, presence desk,
// spawn planner, admission, answer ledger, lockstep barrier, start quorum, pacer, stall guard, contact
// onsets, sensor faults, run report); the wire is in wire_convert, fleet/robots in presence_intake, a
// robot's writers and held frames in robot_link, the truth frame in truth_assembly.
#include "picket/sim/sim_server.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "picket/sim/contact_onsets.hpp"
#include "picket/sim/fleet_registry.hpp"
#include "picket/sim/ode_handles.hpp"
#include "picket/sim/pacing.hpp"
#include "picket/sim/presence_desk.hpp"
#include "picket/sim/run_report.hpp"
#include "picket/sim/sensor_pool.hpp"
#include "picket/sim/spawn_planner.hpp"
#include "picket/sim/world.hpp"
#include "presence_intake.hpp"
#include "robot_link.hpp"
#include "truth_assembly.hpp"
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

}  // namespace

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
        report_period(kReportPeriod_s),
        progress_period(options.progress_period_s),
        faults(options.faults),
        fault_file(options.fault_file),
        waitset(participant),
        joining(participant),
        presence(participant),
        truth_writer(participant, std::string(wire::kSimTruthTopic), wire::Profile::kTruth),
        event_writer(participant, std::string(wire::kSimEventsTopic), wire::Profile::kEvent) {
    validate(options);
    presence.attach_to(waitset.handle());
    shutdown.attach(participant.handle(), waitset.handle());
    presence.attach_to(joining.handle());
    shutdown.attach(participant.handle(), joining.handle());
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
    start_wall = Clock::now();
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
  double wall_s() const { return seconds_since(start_wall); }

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
      if (s == 0) apply_overrides();
      for (std::uint32_t id : phases.due_at(all_link_ids(), s)) apply_command(id);
      send_frames(phases.due_at(registry.online_ids(), s));
      if (s == 0) publish_truth();
      world.step();
      busy_s += seconds_since(t0);
      pace();
    }
  }

  // ---- presence: spawn, take over, refuse (the desk decides); offline when a process's writer is gone
  void handle_presence() {
    for (const Announcement& a : presence.take()) on_announced(a);
    if (stall.in_grace(wall_s())) return;  // the silence was ours, not theirs
    for (std::uint32_t id : registry.on_live_writers(presence.live_writers())) {
      RobotLink& link = *links.at(id);
      link.watchdog.clear();
      world.set_wheel_speeds(id, 0.0, 0.0);
      link.applied_left = link.applied_right = 0.0;
      emit(picket_msg_EVENT_OFFLINE, id, registry.find(id)->session, robot_name(id), std::string(offline_text()));
    }
  }

  void on_announced(const Announcement& a) {
    const std::uint32_t id = a.info.robot_id;
    const PresenceStep step = on_announcement(registry, a);
    switch (step.action) {
      case PresenceAction::kSpawn: spawn(a); break;
      case PresenceAction::kTakeOver:
        links.at(id)->watchdog.clear();
        emit(picket_msg_EVENT_TAKEN_OVER, id, a.info.session, robot_name(id), step.detail);
        break;
      case PresenceAction::kRefuse:
        emit(picket_msg_EVENT_DUPLICATE_REFUSED, id, a.info.session, robot_name(id), step.detail);
        break;
      case PresenceAction::kNone: break;
    }
  }

  void spawn(const Announcement& a) {
    const std::uint32_t id = a.info.robot_id;
    const SpawnPlan plan = spawn_planner.plan(id, a.asked, [this](const scenario::Pose2& pose) {
      return world.is_pose_free(pose, scenario::kPioneerFootprintRadius_m);
    });
    if (!plan.pose) {
      registry.drop(id);
      emit(picket_msg_EVENT_SPAWN_FAILED, id, a.info.session, robot_name(id), plan.failure);
      return;
    }
    world.add_robot(id, *plan.pose);
    registry.set_body(id);
    links.emplace(id, std::make_unique<RobotLink>(participant, id, scenario.physics.watchdog_s));
    links.at(id)->wheels.attach_to(waitset.handle());
    emit(picket_msg_EVENT_SPAWNED, id, a.info.session, robot_name(id), spawn_text(plan, a.pid));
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
          if (a.issue) {
            const auto due = issues.count(id, *a.issue, wire::guid_text(sender), wall_s());
            if (due) report_issue(*due, QuotedCommand{c.left_rad_s, c.right_rad_s, c.answers_frame});
          }
          if (!a.apply) continue;
          link.watchdog.accept(a.gated.left_rad_s, a.gated.right_rad_s, now_s);
          link.ledger.on_answer(c.answers_frame, samples.info(i).source_timestamp);
        }
      }
    }
  }

  // one line (and event) per robot and issue: the first at once, then at most one per report period
  void report_issue(const CommandIssueLog::Report& r, const std::optional<QuotedCommand>& first) {
    const std::string detail = issue_detail(r, first, scenario.physics.max_wheel_speed_rad_s);
    const auto kind = event_kind_of(r.issue);
    if (!kind) {
      spdlog::debug("robot {}: {}", r.robot_id, detail);
      return;
    }
    const RobotRecord* owner = registry.find(r.robot_id);
    emit(*kind, r.robot_id, owner != nullptr ? owner->session : 0, robot_name(r.robot_id), detail);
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
      if (frame_withheld(scenario.seed, id, frame, faults.for_robot(id).drop_pct)) {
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
    const picket_msg_CameraIntrinsics intrinsics = view != nullptr ? to_intrinsics(camera.model())
                                                                   : picket_msg_CameraIntrinsics{};
    link.send_or_hold(s, intrinsics, view != nullptr ? &view->frame : nullptr, faults.for_robot(id).latency_ms);
  }

  // Sends the delayed frames that are due; returns the wall seconds until the next one (or `cap_s`).
  double send_due_frames(double cap_s) {
    const auto now = Clock::now();
    double next_s = cap_s;
    for (auto& [id, link] : links) {
      if (const auto next = link->send_due(now)) {
        next_s = std::min(next_s, std::chrono::duration<double>(*next - now).count());
      }
    }
    return next_s;
  }

  // ---- truth for frame k, and collision events for contacts that began
  void publish_truth() {
    TruthBodies bodies = truth_bodies(world.bodies(), moving_obstacles, frame);
    std::vector<BodyPair> recorded;
    for (const ContactEvent& c : world.take_contacts()) recorded.emplace_back(c.body_a_name, c.body_b_name);
    const ContactUpdate contacts = onsets.update(recorded);
    for (const BodyPair& p : contacts.onsets) {
      emit(picket_msg_EVENT_COLLISION, bodies.robot_in(p), 0, p.first + "," + p.second, p.first + " touched " + p.second);
    }
    TruthFrame t;
    t.bodies = std::move(bodies.carried);
    for (const auto& [id, link] : links) {
      t.robots.push_back(robot_status(*link, registry.find(id), issues.totals(id), faults.for_robot(id)));
    }
    t.frame = frame;
    t.sim_time_ns = to_ns(world.time_s());
    t.wall_time_s = wall_s();
    t.rtf = t.wall_time_s > 0.0 ? world.time_s() / t.wall_time_s : 0.0;
    t.scenario = &scenario.name;
    t.views = &views;
    t.contacts = &contacts.touching;
    truth_writer.write(truth_message.build(t));
    views.clear();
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
    if (!stall.beat(wall_s(), waited_s)) return;
    spdlog::warn("the sim itself stalled for {:.1f} s (paused or starved): robots are not declared offline for "
                 "its silence for {:.1f} s; realtime resumes from now", stall.last_stall_s(), kStallGrace_s);
    emit(picket_msg_EVENT_HEALTH, 0, 0, "stall",
         "the sim stalled for " + std::to_string(stall.last_stall_s()) + " s; realtime resumes from now");
  }

  // lockstep: until every online robot answered its newest frame (and got any delayed one), or the timeout
  void wait_for_answers() {
    barrier.open(wall_s());
    for (;;) {
      drain_commands();
      if (awaited().empty() || shutdown.requested()) return;
      const double left_s = barrier.remaining_s(wall_s());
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

  // the online robots that owe an answer, or are owed a held frame
  std::vector<std::uint32_t> awaited() const {
    std::vector<LockstepBarrier::Party> online;
    for (std::uint32_t id : registry.online_ids()) {
      const RobotLink& l = *links.at(id);
      online.push_back({id, &l.ledger, !l.delayed.empty()});
    }
    return LockstepBarrier::awaited(online);
  }

  // realtime: sleep (reading commands as they come) until the wall clock catches up with sim time
  void pace() {
    health_ledger.on_resync(pacer.resync(world.time_s(), wall_s()));
    for (;;) {
      const double ahead_s = pacer.wait_s(world.time_s(), wall_s());
      if (ahead_s <= 0.0 || shutdown.requested()) return;
      wait(ahead_s);
      drain_commands();
      if (stall.in_grace(wall_s())) pacer.resync(world.time_s(), wall_s());
    }
  }

  // ---- before the run: a monitor started beside the sim must not miss the first frames of its report;
  // in lockstep, the first frame waits for the robots the run was started with
  void wait_for_truth_readers() {
    const StartQuorum quorum(options.wait_truth_readers, options.wait_truth_readers_timeout_s);
    auto matched = [this] { return static_cast<int>(truth_writer.matched_readers()); };
    // presence is taken meanwhile: fleet/robots keeps one sample per robot id, so a presence left untaken
    // could be displaced by a later one from another participant (an outsider announcing the same id would
    // then own it); and an untaken sample would keep the wait spinning
    auto take_presence = [this] {
      joining.wait(DDS_MSECS(20));
      handle_presence();
    };
    if (wait_for_quorum(quorum, matched, take_presence)) return;
    spdlog::warn("only {} of {} truth readers after {:.0f} s; starting anyway", matched(), quorum.want(),
                 quorum.timeout_s());
  }

  void wait_for_robots() {
    // in either clock: a realtime run's duration is the fleet's, not the time its robots took to join
    if (options.wait_robots <= 0) return;
    spdlog::info("{}: waiting for {} robots to come online", lockstep() ? "lockstep" : "realtime", options.wait_robots);
    const StartQuorum quorum(options.wait_robots, options.wait_robots_timeout_s);
    auto linked = [this] {
      int n = 0;
      for (std::uint32_t id : registry.online_ids()) n += links.at(id)->linked() ? 1 : 0;
      return n;
    };
    auto take_presence = [this] {
      joining.wait(DDS_MSECS(50));  // not `waitset`: a joined robot's commands (taken from frame 0) would spin it
      handle_presence();
    };
    if (wait_for_quorum(quorum, linked, take_presence)) return;
    spdlog::warn("{}: only {} of {} robots online after {:.0f} s; starting anyway", lockstep() ? "lockstep" : "realtime",
                 registry.online_ids().size(), quorum.want(), quorum.timeout_s());
  }

  // Runs `pause` (which must block for a while) until `count()` meets `quorum` or a signal; false: gave up.
  template <class Count, class Pause>
  bool wait_for_quorum(const StartQuorum& quorum, Count count, Pause pause) {
    const auto t0 = Clock::now();
    while (!shutdown.requested()) {
      const StartQuorum::State state = quorum.check(count(), seconds_since(t0));
      if (state != StartQuorum::State::kWaiting) return state == StartQuorum::State::kMet;
      pause();
    }
    return true;
  }

  // ---- health and command issues: at most one line per kind per period, as warnings and sim/events
  void report(bool force) {
    if (!report_period.due(wall_s(), force)) return;
    for (const CommandIssueLog::Report& r : issues.due(wall_s())) report_issue(r, std::nullopt);
    const FaultFileWatch::Change change = fault_file.poll(faults);
    if (!change.error.empty()) spdlog::warn("fault file not applied: {}", change.error);
    if (change.faults) {
      faults = *change.faults;
      spdlog::warn("sensor faults now: {}", faults.describe());
      emit(picket_msg_EVENT_FAULT, 0, 0, "sensors", "injected: " + faults.describe());
    }
    health(HealthLedger::ode_messages(OdeLibrary::take_messages()));
    auto check_writes = [this](const auto& w) {
      health(health_ledger.failed_writes(w.topic_name(), w.failed_writes(), wire::return_code_name(w.last_error())));
    };
    check_writes(truth_writer);
    check_writes(event_writer);
    for (auto& [id, l] : links) {
      check_writes(l->sonar);
      check_writes(l->rgbd);
    }
    health(health_ledger.dropped_contacts(world.dropped_contacts()));
    health(health_ledger.take_resyncs());
  }

  void health(const std::optional<HealthNote>& note) {
    if (!note) return;
    spdlog::warn("health {}: {}", note->subject, note->detail);
    emit(picket_msg_EVENT_HEALTH, 0, 0, note->subject, note->detail, /*logged=*/true);
  }

  void progress(bool force) {
    if (!progress_period.due(wall_s(), force)) return;
    const double wall = wall_s();
    FrameCounts totals;
    for (const auto& [id, l] : links) {
      totals.sent += l->ledger.frames_published();
      totals.answered += l->ledger.frames_answered();
    }
    const FrameCounts d = progress_meter.since_last(totals);
    spdlog::info("t {:.1f} s sim, frame {}, rtf {:.2f}x, robots online {}/{}, answered {}/{} frames", world.time_s(),
                 frame, wall > 0 ? world.time_s() / wall : 0.0, registry.online_ids().size(), links.size(),
                 d.answered, d.sent);
  }

  RunStats finish() {
    progress(true);
    report(true);
    stats.sim_time_s = world.time_s();
    stats.wall_time_s = wall_s();
    stats.rtf = stats.wall_time_s > 0 ? stats.sim_time_s / stats.wall_time_s : 0.0;
    stats.mean_frame_cost_ms = stats.frames > 0 ? 1000.0 * busy_s / static_cast<double>(stats.frames) : 0.0;
    for (const auto& [id, l] : links) {
      const IssueTotals n = issues.totals(id);
      stats.rejected += n.rejected;
      stats.clamped += n.clamped;
      stats.foreign += n.foreign;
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
  Periodic report_period;
  Periodic progress_period;
  ProgressMeter progress_meter;
  HealthLedger health_ledger;
  ContactOnsets onsets;
  SensorFaults faults;
  FaultFileWatch fault_file;
  FleetRegistry registry;
  std::set<std::string> moving_obstacles;
  std::vector<ViewTruth> views;  // camera truth since the last truth frame
  TruthMessage truth_message;
  wire::Participant participant;
  wire::WaitSet waitset;
  wire::WaitSet joining;  // presence and shutdown only: what the wait for the fleet needs
  PresenceIntake presence;
  wire::Writer<picket_msg_WorldTruth> truth_writer;
  wire::Writer<picket_msg_SimEvent> event_writer;
  std::map<std::string, std::unique_ptr<wire::Reader<picket_msg_IntruderOverride>>> overrides;
  std::map<std::uint32_t, std::unique_ptr<RobotLink>> links;
  std::uint64_t frame{0};
  std::uint64_t event_seq{0};
  double busy_s{0.0};  // wall time spent in physics, sensors and publishing
  RunStats stats;
  Clock::time_point start_wall{Clock::now()};
};

SimServer::SimServer(scenario::Scenario scenario, ServerOptions options, wire::ShutdownSignal& shutdown)
    : impl_(std::make_unique<Impl>(std::move(scenario), std::move(options), shutdown)) {}
SimServer::~SimServer() = default;
RunStats SimServer::run() { return impl_->run(); }

}  // namespace picket::sim
