// the simulator's pure server logic: who owns which robot, and the command gate and watchdog
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include <map>
#include <set>

#include "picket/sim/answer_ledger.hpp"
#include "picket/sim/command_gate.hpp"
#include "picket/sim/contact_onsets.hpp"
#include "picket/sim/fleet_registry.hpp"
#include "picket/sim/pacing.hpp"
#include "picket/sim/sensor_faults.hpp"
#include "picket/sim/spawn_planner.hpp"

using namespace picket::sim;

namespace {
// a writer GUID of participant `participant`, entity `entity`
Guid guid(std::uint8_t participant, std::uint8_t entity = 2) {
  Guid g{};
  g[0] = participant;
  g[15] = entity;
  return g;
}
Guid participant_of(std::uint8_t participant) { return guid(participant, 0xc1); }
// presence of robot `id` with `session` from participant `p`'s presence writer
PresenceInfo presence(std::uint32_t id, std::uint64_t session, std::uint8_t p) {
  return {id, session, guid(p), participant_of(p)};
}
}  // namespace

TEST_CASE("a first announcement spawns; the same owner again is a refresh", "[server]") {
  FleetRegistry reg;
  CHECK(reg.on_presence(presence(3, 100, 1)) == PresenceVerdict::kNewRobot);
  reg.set_body(3);
  CHECK(reg.on_presence(presence(3, 100, 1)) == PresenceVerdict::kRefreshed);
  CHECK(reg.online_ids() == std::vector<std::uint32_t>{3});
}

TEST_CASE("a second live process with the same id is refused once, and changes nothing", "[server]") {
  FleetRegistry reg;
  reg.on_presence(presence(3, 100, 1));
  reg.set_body(3);
  CHECK(reg.on_presence(presence(3, 200, 2)) == PresenceVerdict::kDuplicateRefused);
  CHECK(reg.on_presence(presence(3, 200, 2)) == PresenceVerdict::kAlreadyRefused);
  REQUIRE(reg.find(3) != nullptr);
  CHECK(reg.find(3)->session == 100);
  // the duplicate's writer going away does not take the owner offline
  CHECK(reg.on_live_writers({guid(1)}).empty());
  CHECK(reg.find(3)->online);
}

TEST_CASE("an owner whose writer is gone goes offline once; a new process takes the body over", "[server]") {
  FleetRegistry reg;
  reg.on_presence(presence(1, 10, 11));
  reg.set_body(1);
  reg.on_presence(presence(2, 20, 22));
  reg.set_body(2);
  CHECK(reg.on_live_writers({guid(22)}) == std::vector<std::uint32_t>{1});
  CHECK(reg.on_live_writers({guid(22)}).empty());
  CHECK_FALSE(reg.find(1)->online);
  CHECK(reg.find(1)->has_body);
  CHECK(reg.online_ids() == std::vector<std::uint32_t>{2});
  CHECK(reg.on_presence(presence(1, 30, 33)) == PresenceVerdict::kTakeOver);
  CHECK(reg.find(1)->session == 30);
  CHECK(reg.online_ids() == std::vector<std::uint32_t>{1, 2});
}

TEST_CASE("a robot whose spawn failed may announce again", "[server]") {
  FleetRegistry reg;
  CHECK(reg.on_presence(presence(9, 1, 1)) == PresenceVerdict::kNewRobot);
  reg.drop(9);
  CHECK(reg.find(9) == nullptr);
  CHECK(reg.on_presence(presence(9, 2, 2)) == PresenceVerdict::kNewRobot);
}

TEST_CASE("the gate rejects non-finite commands and clamps beyond the limit", "[server]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(gate_command(nan, 1.0, 5.24).outcome == GateOutcome::kRejected);
  CHECK(gate_command(1.0, -inf, 5.24).outcome == GateOutcome::kRejected);
  auto ok = gate_command(2.0, -2.0, 5.24);
  CHECK(ok.outcome == GateOutcome::kAccepted);
  CHECK(ok.left_rad_s == 2.0);
  auto clamped = gate_command(9.0, -7.0, 5.24);
  CHECK(clamped.outcome == GateOutcome::kClamped);
  CHECK(clamped.left_rad_s == 5.24);
  CHECK(clamped.right_rad_s == -5.24);
  CHECK(gate_command(5.24, -5.24, 5.24).outcome == GateOutcome::kAccepted);
}

TEST_CASE("the watchdog stops wheels whose command is older than the timeout", "[server]") {
  WheelWatchdog wd(0.5);
  double l = 1, r = 1;
  wd.speeds_at(0.0, l, r);
  CHECK((l == 0.0 && r == 0.0));  // nothing received yet
  wd.accept(2.0, 3.0, 1.0);
  wd.speeds_at(1.4, l, r);
  CHECK((l == 2.0 && r == 3.0));
  CHECK_FALSE(wd.expired(1.5));
  CHECK(wd.expired(1.5001));
  wd.speeds_at(1.6, l, r);
  CHECK((l == 0.0 && r == 0.0));
  wd.accept(1.0, 1.0, 1.6);
  CHECK_FALSE(wd.expired(1.7));
  wd.clear();
  CHECK(wd.expired(1.7));
}

TEST_CASE("a second presence writer for a live id is refused even with the owner's session", "[server]") {
  FleetRegistry reg;
  reg.on_presence(presence(2, 500, 1));
  reg.set_body(2);
  // a forger copies session 500 from fleet/robots
  CHECK(reg.on_presence(presence(2, 500, 9)) == PresenceVerdict::kDuplicateRefused);
  CHECK(reg.on_presence(presence(2, 500, 9)) == PresenceVerdict::kAlreadyRefused);
  CHECK(reg.find(2)->owner_writer == guid(1));
  CHECK(reg.find(2)->presence_refused == 2);
  // the forger's writer going away changes nothing: the owner's writer is still there
  CHECK(reg.on_live_writers({guid(1)}).empty());
  CHECK(reg.find(2)->online);
}

TEST_CASE("commands count only from the owner's participant; others are refused, not clamped", "[server]") {
  FleetRegistry reg;
  reg.on_presence(presence(3, 77, 4));
  reg.set_body(3);
  const RobotRecord* owner = reg.find(3);
  const Admission own = admit_command(owner, participant_of(4), 77, 1.0, 2.0, 5.24);
  CHECK(own.apply);
  CHECK_FALSE(own.issue);
  // same session, same payload, another participant
  const Admission forged = admit_command(owner, participant_of(5), 77, 1.0, 2.0, 5.24);
  CHECK_FALSE(forged.apply);
  CHECK(forged.issue == CommandIssue::kForeign);
  const Admission huge = admit_command(owner, participant_of(5), 77, 100.0, 100.0, 5.24);
  CHECK_FALSE(huge.apply);
  CHECK(huge.issue == CommandIssue::kForeign);
  // the owner's out-of-limit command is clamped and counted
  const Admission clamped = admit_command(owner, participant_of(4), 77, 100.0, -100.0, 5.24);
  CHECK(clamped.apply);
  CHECK(clamped.issue == CommandIssue::kClamped);
  CHECK(clamped.gated.left_rad_s == 5.24);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(admit_command(owner, participant_of(4), 77, nan, 0.0, 5.24).issue == CommandIssue::kNonFinite);
  CHECK(admit_command(owner, participant_of(4), 78, 1.0, 1.0, 5.24).issue == CommandIssue::kWrongSession);
  CHECK(admit_command(nullptr, participant_of(4), 77, 1.0, 1.0, 5.24).issue == CommandIssue::kNoOwner);
  reg.on_live_writers({});
  CHECK(admit_command(reg.find(3), participant_of(4), 77, 1.0, 1.0, 5.24).issue == CommandIssue::kNoOwner);
}

TEST_CASE("command issues are counted per sender and reported at a bounded rate", "[server]") {
  CommandIssueLog log(1.0);
  // the first at once
  auto first = log.count(1, CommandIssue::kNonFinite, "a", 10.0);
  REQUIRE(first);
  CHECK(first->count == 1);
  // a flood within the period: no line each
  int lines = 0;
  for (int i = 0; i < 280; ++i) lines += log.count(1, CommandIssue::kNonFinite, i % 2 ? "a" : "b", 10.0 + i * 0.002) ? 1 : 0;
  CHECK(lines == 0);
  CHECK(log.due(10.5).empty());
  // then one summary of the rest, by sender
  const auto due = log.due(11.0);
  REQUIRE(due.size() == 1);
  CHECK(due[0].count == 280);
  CHECK(due[0].senders.at("a") == 140);
  CHECK(due[0].senders.at("b") == 140);
  CHECK(log.due(12.5).empty());
  CHECK(log.total(1, CommandIssue::kNonFinite) == 281);
  CHECK(log.total_from(1, CommandIssue::kNonFinite, "a") == 141);
  CHECK(log.total(2, CommandIssue::kNonFinite) == 0);
  // another robot or issue has its own rate
  CHECK(log.count(2, CommandIssue::kNonFinite, "a", 10.1));
  CHECK(log.count(1, CommandIssue::kForeign, "c", 10.1));
}

TEST_CASE("spawn: the scenario pose, else the asked pose, else the first free spawn point", "[server]") {
  picket::scenario::Scenario sc;
  sc.robots.push_back({});
  sc.robots[0].id = 1;
  sc.robots[0].start = {2.0, 2.0, 0.0};
  sc.spawn_points = {{6.0, 4.0, 0.0}, {7.0, 4.0, 0.0}};
  const SpawnPlanner planner(sc);
  std::set<double> taken_x;
  auto is_free = [&](const picket::scenario::Pose2& p) { return taken_x.count(p.x_m) == 0; };
  const picket::scenario::Pose2 asked{3.0, 3.0, 0.0};
  CHECK(planner.plan(1, asked, is_free).source == SpawnSource::kScenarioPose);
  taken_x.insert(2.0);
  const SpawnPlan a = planner.plan(1, asked, is_free);
  CHECK(a.source == SpawnSource::kAskedPose);
  CHECK(a.pose->x_m == 3.0);
  CHECK(planner.plan(5, std::nullopt, is_free).pose->x_m == 6.0);
  taken_x.insert(6.0);
  CHECK(planner.plan(5, std::nullopt, is_free).pose->x_m == 7.0);
  taken_x.insert(7.0);
  taken_x.insert(3.0);
  const SpawnPlan none = planner.plan(1, asked, is_free);
  CHECK_FALSE(none.pose);
  CHECK(none.failure ==
        "no free place: its scenario pose is taken, the pose it asked for is taken, and every spawn point is taken");
  CHECK(planner.plan(9, std::nullopt, is_free).failure == "no free place: no pose asked, and every spawn point is taken");
}

TEST_CASE("a contact that lasts is one collision; touching again later is another", "[server]") {
  ContactOnsets onsets;
  auto u = onsets.update({{"robot_1", "crate"}, {"crate", "robot_1"}, {"blue", "robot_2"}});
  CHECK(u.touching == std::vector<BodyPair>{{"blue", "robot_2"}, {"crate", "robot_1"}});
  CHECK(u.onsets == u.touching);
  u = onsets.update({{"crate", "robot_1"}});
  CHECK(u.onsets.empty());
  CHECK(u.touching.size() == 1);
  u = onsets.update({});
  CHECK(u.touching.empty());
  u = onsets.update({{"robot_1", "crate"}});
  CHECK(u.onsets == std::vector<BodyPair>{{"crate", "robot_1"}});
}

TEST_CASE("the answer ledger counts newer answers once and measures their latency", "[server]") {
  AnswerLedger l(4);
  CHECK_FALSE(l.awaiting());
  CHECK(std::isnan(l.last_latency_ms()));
  l.on_published(0, 1'000'000);
  CHECK(l.awaiting());
  CHECK(l.on_answer(0, 3'500'000));
  CHECK(l.last_latency_ms() == Approx(2.5));
  CHECK_FALSE(l.awaiting());
  CHECK_FALSE(l.on_answer(0, 9'000'000));  // a repeat does not count
  for (std::uint64_t f = 1; f <= 6; ++f) l.on_published(f, static_cast<std::int64_t>(f) * 10'000'000);
  // frame 1 is beyond the remembered history: counted, latency kept
  CHECK(l.on_answer(1, 99'000'000));
  CHECK(l.last_latency_ms() == Approx(2.5));
  CHECK(l.on_answer(6, 61'000'000));
  CHECK(l.last_latency_ms() == Approx(1.0));
  CHECK(l.frames_published() == 7);
  CHECK(l.frames_answered() == 3);
  CHECK(l.last_answered_frame() == 6);
  l.on_late();
  CHECK(l.frames_late() == 1);
}

TEST_CASE("an answer to a frame the sim never sent the robot does not count, and hides no real answer",
          "[server]") {
  // a restarted sim: the robot's failsafe zero names frame 1191 of the old sim and reaches the new one
  AnswerLedger l;
  CHECK_FALSE(l.on_answer(1191, 1));  // nothing published yet
  l.on_published(0, 10);
  l.on_published(1, 20);
  CHECK_FALSE(l.on_answer(1191, 30));  // beyond the newest frame published
  CHECK(l.answers_unpublished() == 2);
  CHECK(l.frames_answered() == 0);
  // the robot's real answers count at once (before: every one looked older than 1191 until frame 1192)
  CHECK(l.on_answer(1, 40));
  for (std::uint64_t f = 2; f <= 5; ++f) {
    l.on_published(f, static_cast<std::int64_t>(f) * 10);
    CHECK(l.on_answer(f, static_cast<std::int64_t>(f) * 10 + 5));
  }
  CHECK(l.frames_answered() == 5);
  CHECK(l.last_answered_frame() == 5);
  CHECK_FALSE(l.awaiting());
}

TEST_CASE("the lockstep barrier waits for robots whose newest frame is unanswered, up to its timeout", "[server]") {
  AnswerLedger answered, silent, unsent;
  answered.on_published(3, 0);
  answered.on_answer(3, 1);
  silent.on_published(3, 0);
  CHECK(LockstepBarrier::missing({{1, &answered}, {2, &silent}, {3, &unsent}}) == std::vector<std::uint32_t>{2});
  LockstepBarrier b(0.3);
  b.open(10.0);
  CHECK_FALSE(b.expired(10.29));
  CHECK(b.remaining_s(10.1) == Approx(0.2));
  CHECK(b.expired(10.3));
}

TEST_CASE("realtime pacing waits for the wall clock and resumes from now after a long lag", "[server]") {
  RealtimePacer p(2.0, 0.25);
  p.start(100.0, 0.0);
  CHECK(p.wait_s(1.0, 100.0) == Approx(0.5));  // 1 s of sim at 2x is due 0.5 s later
  CHECK(p.resync(1.0, 100.7) == 0.0);          // 0.2 s behind: caught up as it goes
  CHECK(p.wait_s(1.0, 100.7) == Approx(-0.2));
  // 3 s behind (the sim was stopped): not run at once, due now
  CHECK(p.resync(1.0, 103.5) == Approx(3.0));
  CHECK(p.wait_s(1.0, 103.5) == Approx(0.0));
  CHECK(p.wait_s(1.064, 103.5) == Approx(0.032));
}

TEST_CASE("the stall guard tells the sim's own pause from a long wait", "[server]") {
  StallGuard g(0.5, 2.5);
  CHECK_FALSE(g.beat(0.0, 0.0));
  CHECK_FALSE(g.beat(1.0, 1.0));  // waited a second, as asked
  CHECK_FALSE(g.in_grace(1.0));
  CHECK_FALSE(g.beat(1.4, 0.0));  // 0.4 s of work
  CHECK(g.beat(4.5, 0.004));      // SIGSTOP for 3 s
  CHECK(g.last_stall_s() == Approx(3.096));
  CHECK(g.in_grace(5.0));
  CHECK_FALSE(g.in_grace(7.1));
  CHECK(g.stalls() == 1);
}

TEST_CASE("the phased schedule gives every robot exactly one frame per period", "[server]") {
  for (long steps : {1L, 2L, 16L, 25L}) {
    const FramePhases phases(steps);
    for (std::uint32_t n : {1U, 4U, 16U, 64U}) {
      std::map<std::uint32_t, int> frames;
      std::set<long> used;
      // three periods, step by step, as the realtime loop walks them
      for (int period = 0; period < 3; ++period) {
        for (long s = 0; s < steps; ++s) {
          for (std::uint32_t id = 1; id <= n; ++id) {
            if (phases.phase_of(id) == s) {
              ++frames[id];
              used.insert(s);
            }
          }
        }
      }
      INFO(steps << " steps, " << n << " robots");
      REQUIRE(frames.size() == n);
      for (const auto& [id, count] : frames) CHECK(count == 3);
      // spread: as many distinct steps as robots allow
      CHECK(used.size() <= std::min<std::size_t>(n, static_cast<std::size_t>(steps)));
      CHECK(used.size() >= std::min<std::size_t>(n, static_cast<std::size_t>(steps)) / 2);
    }
  }
  // deterministic from the id, and the first robots far apart
  const FramePhases p16(16);
  CHECK(p16.phase_of(1) == FramePhases(16).phase_of(1));
  CHECK(p16.phase_of(1) != p16.phase_of(2));
  CHECK(std::abs(p16.phase_of(1) - p16.phase_of(2)) >= 3);
}

TEST_CASE("sensor fault specs: per robot or all, strict values", "[server]") {
  SensorFaults f;
  CHECK(f.none());
  f.set_latency("all:20,3:200", "--inject-latency-ms");
  f.set_drop("3:0,4:30", "--drop-frames-pct");
  CHECK(f.for_robot(1) == SensorFault{20.0, 0.0});
  CHECK(f.for_robot(3) == SensorFault{200.0, 0.0});
  CHECK(f.for_robot(4) == SensorFault{20.0, 30.0});
  CHECK(f.describe() == "latency all:20,3:200 ms, drop 3:0,4:30 %");
  SensorFaults bare;
  bare.set_drop("10", "x");
  CHECK(bare.for_robot(77).drop_pct == 10.0);
  for (const char* bad : {"nan", "inf", "-1", "101", "", "3:", ":5", "0:5", "-3:5", "x:5", "5ms", "1e999"}) {
    INFO(bad);
    CHECK_THROWS_WITH(SensorFaults().set_drop(bad, "--drop-frames-pct"), Catch::StartsWith("--drop-frames-pct"));
  }
  CHECK_THROWS_WITH(SensorFaults().set_latency("20000", "--inject-latency-ms"), Catch::Contains("outside 0..10000"));
  const SensorFaults file = SensorFaults::parse_file("# faults\nlatency_ms 2:50 # robot 2\n\ndrop_pct all:5\n", "f.txt");
  CHECK(file.for_robot(2) == SensorFault{50.0, 5.0});
  CHECK_THROWS_WITH(SensorFaults::parse_file("latency_ms 10\njitter 3\n", "f.txt"),
                    Catch::StartsWith("f.txt:2: unknown key 'jitter'"));
  CHECK_THROWS_WITH(SensorFaults::parse_file("drop_pct 10 20\n", "f.txt"), Catch::StartsWith("f.txt:1: drop_pct"));
  CHECK_THROWS_WITH(SensorFaults::parse_file("drop_pct nan\n", "f.txt"), Catch::StartsWith("f.txt:1: drop_pct"));
}
