// picket-sim as a real process: spawn, duplicate refusal, offline and take-over, watchdog, command
// gate, lockstep timeout, determinism
#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

constexpr const char* kWorld = R"(
name: sim_test
arena: {size: [12, 8]}
robots:
  - {id: 1, start: {x: 2.0, y: 2.0, yaw_deg: 0}}
  - {id: 2, start: {x: 2.0, y: 6.0, yaw_deg: 0}}
spawn_points:
  - {x: 6.0, y: 4.0, yaw_deg: 90}
intruders:
  - {name: blue, color: [20, 40, 230], start: {x: 9.0, y: 4.0, yaw_deg: 90},
     motion: {kind: straight, heading_deg: 90, speed_m_s: 0.11, start_time_s: 0.5}}
)";

double speed(const SeenTruth& t, const std::string& body) {
  const auto& v = t.bodies.at(body);
  return std::hypot(v[3], v[4]);
}

}  // namespace

TEST_CASE("a robot that announces itself is spawned at its scenario pose", "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  Observer obs(participant);
  FakeRobot robot(participant, 1, 1001);
  robot.announce();
  auto spawned = obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 10s);
  REQUIRE(spawned);
  CHECK(spawned->session == 1001);
  CHECK_THAT(spawned->detail, Catch::Contains("scenario pose"));
  auto t = obs.wait_truth_time(spawned->sim_time_s + 0.2, 5s);
  REQUIRE(t);
  REQUIRE(t->bodies.count("robot_1") == 1);
  CHECK(t->bodies.at("robot_1")[0] == Approx(2.0).margin(0.02));
  CHECK(t->bodies.at("robot_1")[1] == Approx(2.0).margin(0.02));
  // a robot the scenario does not name goes to the free spawn point
  FakeRobot extra(participant, 7, 1007);
  extra.announce();
  auto spawned7 = obs.wait_event(picket_msg_EVENT_SPAWNED, 7, 10s);
  REQUIRE(spawned7);
  CHECK_THAT(spawned7->detail, Catch::Contains("spawn point"));
  // and with the only spawn point taken, the next one is refused with the reason
  FakeRobot third(participant, 8, 1008);
  third.announce();
  auto failed = obs.wait_event(picket_msg_EVENT_SPAWN_FAILED, 8, 10s);
  REQUIRE(failed);
  CHECK_THAT(failed->detail, Catch::Contains("spawn point"));
}

TEST_CASE("a second live process claiming an id in use is refused", "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  picket::wire::Participant intruder_participant;  // a second process's writer, as far as DDS can tell
  Observer obs(participant);
  FakeRobot owner(participant, 1, 2001);
  owner.announce();
  REQUIRE(obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 10s));
  FakeRobot duplicate(intruder_participant, 1, 2002);
  duplicate.announce();
  auto refused = obs.wait_event(picket_msg_EVENT_DUPLICATE_REFUSED, 1, 10s);
  REQUIRE(refused);
  CHECK(refused->session == 2002);
  CHECK_THAT(refused->detail, Catch::Contains("already driven"));
  // the duplicate's commands never move the body
  for (int i = 0; i < 20; ++i) {
    duplicate.command(0, 5.0, 5.0);
    std::this_thread::sleep_for(20ms);
  }
  auto t = obs.wait_truth_time(refused->sim_time_s + 0.5, 5s);
  REQUIRE(t);
  CHECK(speed(*t, "robot_1") < 0.02);
}

TEST_CASE("a killed robot goes offline, its body stays, a new process takes it over", "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  Observer obs(participant);
  {
    ChildProcess responder({bin_path("picket-responder"), "--first", "2", "--robots", "1", "--left", "2.0",
                            "--right", "2.0"});
    auto spawned = obs.wait_event(picket_msg_EVENT_SPAWNED, 2, 10s);
    REQUIRE(spawned);
    auto moving = obs.wait_truth_time(spawned->sim_time_s + 1.5, 10s);
    REQUIRE(moving);
    CHECK(speed(*moving, "robot_2") > 0.1);
    const auto killed_at = std::chrono::steady_clock::now();
    responder.signal(SIGKILL);
    auto offline = obs.wait_event(picket_msg_EVENT_OFFLINE, 2, 10s);
    REQUIRE(offline);
    const double noticed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
    CHECK(noticed_s < 2.5);
  }
  // the body stops and stays where it is
  auto before = obs.wait_truth_time(obs.truths().back().sim_time_s + 1.0, 10s);
  REQUIRE(before);
  CHECK(speed(*before, "robot_2") < 0.02);
  auto later = obs.wait_truth_time(before->sim_time_s + 1.0, 10s);
  REQUIRE(later);
  CHECK(later->bodies.at("robot_2")[0] == Approx(before->bodies.at("robot_2")[0]).margin(0.005));
  ChildProcess again({bin_path("picket-responder"), "--first", "2", "--robots", "1", "--left", "-1.0",
                      "--right", "-1.0"});
  auto taken = obs.wait_event(picket_msg_EVENT_TAKEN_OVER, 2, 10s);
  REQUIRE(taken);
  auto driven = obs.wait_truth_time(taken->sim_time_s + 1.0, 10s);
  REQUIRE(driven);
  CHECK(speed(*driven, "robot_2") > 0.05);
}

TEST_CASE("the watchdog stops a robot whose commands stop; NaN rejected and clamp counted", "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  Observer obs(participant);
  FakeRobot robot(participant, 1, 3001);
  robot.announce();
  auto spawned = obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 10s);
  REQUIRE(spawned);
  // drive for a second of commands, then go silent
  const auto until = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < until) {
    robot.command(robot.newest_frame().value_or(0), 3.0, 3.0);
    std::this_thread::sleep_for(30ms);
  }
  auto moving = obs.wait_truth_time(0.0, 1s);
  REQUIRE(moving);
  CHECK(speed(*moving, "robot_1") > 0.2);
  auto stop = obs.wait_event(picket_msg_EVENT_WATCHDOG_STOP, 1, 5s);
  REQUIRE(stop);
  auto stopped = obs.wait_truth_time(stop->sim_time_s + 0.5, 5s);
  REQUIRE(stopped);
  CHECK(speed(*stopped, "robot_1") < 0.02);
  CHECK(stopped->robots.at(1).watchdog_stopped);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  robot.command(robot.newest_frame().value_or(0), nan, 1.0);
  auto rejected = obs.wait_event(picket_msg_EVENT_COMMAND_REJECTED, 1, 5s);
  REQUIRE(rejected);
  robot.command(robot.newest_frame().value_or(0), 100.0, -100.0);
  auto clamped = obs.wait_event(picket_msg_EVENT_COMMAND_CLAMPED, 1, 5s);
  REQUIRE(clamped);
  auto counted = obs.wait_truth_time(clamped->sim_time_s + 0.2, 5s);
  REQUIRE(counted);
  CHECK(counted->robots.at(1).commands_rejected == 1);
  CHECK(counted->robots.at(1).commands_clamped == 1);
  CHECK(counted->robots.at(1).left_rad_s == Approx(5.24));
  CHECK(counted->robots.at(1).right_rad_s == Approx(-5.24));
}

TEST_CASE("lockstep waits for a silent robot only up to its timeout, then steps and says late",
          "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras", "--clock", "lockstep", "--lockstep-timeout", "0.3", "--wait-robots",
                          "1"});
  picket::wire::Participant participant;
  Observer obs(participant);
  FakeRobot robot(participant, 1, 4001);
  robot.announce();
  REQUIRE(obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 10s));
  const auto t0 = std::chrono::steady_clock::now();
  auto late = obs.wait_event(picket_msg_EVENT_LATE, 1, 5s);
  REQUIRE(late);
  REQUIRE(obs.wait_truth_time(0.064 * 4, 10s));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // four frames each waited ~0.3 s for the answer that never came
  CHECK(wall > 0.9);
  CHECK(obs.truths().back().robots.at(1).frames_late >= 4);
}

TEST_CASE("two lockstep runs of the same scenario and robots give identical truth", "[sim][integration]") {
  auto run_once = []() {
    isolate_dds();
    SimProcess sim(kWorld, {"--no-cameras", "--clock", "lockstep", "--wait-robots", "2", "--duration", "6"});
    picket::wire::Participant participant;
    Observer obs(participant);
    REQUIRE(obs.wait_matched(10s));
    ChildProcess responder({bin_path("picket-responder"), "--first", "1", "--robots", "2", "--left", "2.5",
                            "--right", "3.0"});
    REQUIRE(sim.process().wait(60s) == 0);
    std::this_thread::sleep_for(200ms);
    obs.poll();
    return std::pair{obs.truth_hash(), obs.truths().size()};
  };
  const auto a = run_once();
  const auto b = run_once();
  const std::size_t frames = static_cast<std::size_t>(std::lround(6.0 / 0.064));
  CHECK(a.second >= frames);
  CHECK(a.second == b.second);
  CHECK(a.first == b.first);
}

TEST_CASE("a person drives an intruder through picket-teleop, then hands it back to its script",
          "[sim][integration]") {
  isolate_dds();
  constexpr const char* kStill = R"(
name: teleop_test
arena: {size: [12, 8]}
intruders:
  - {name: blue, color: [20, 40, 230], start: {x: 6.0, y: 4.0, yaw_deg: 0}, motion: {kind: still}}
)";
  SimProcess sim(kStill, {"--no-cameras"});
  picket::wire::Participant participant;
  Observer obs(participant);
  REQUIRE(obs.wait_matched(10s));
  // keys from a pipe: forward for 2 s, then q
  ChildProcess driver({"/bin/sh", "-c",
                       "(sleep 1; printf w; sleep 2; printf q) | " + bin_path("picket-teleop") + " --intruder blue"},
                      sim.dir() + "/teleop.log");
  auto taken = obs.wait_event(picket_msg_EVENT_OVERRIDE, 0, 10s);
  REQUIRE(taken);
  CHECK_THAT(taken->detail, Catch::Contains("person"));
  auto driven = obs.wait_truth_time(taken->sim_time_s + 1.0, 10s);
  REQUIRE(driven);
  CHECK(speed(*driven, "blue") > 0.2);  // 3 rad/s on 0.0975 m wheels: 0.29 m/s
  CHECK(driver.wait(10s) == 0);
  std::optional<SeenEvent> released;
  for (int i = 0; i < 500 && !released; ++i) {
    obs.poll();
    for (const SeenEvent& e : obs.events()) {
      if (e.kind == picket_msg_EVENT_OVERRIDE && e.detail.find("script") != std::string::npos) released = e;
    }
    std::this_thread::sleep_for(10ms);
  }
  REQUIRE(released);
  auto still = obs.wait_truth_time(released->sim_time_s + 1.0, 10s);
  REQUIRE(still);
  CHECK(speed(*still, "blue") < 0.02);  // its script says still
}

TEST_CASE("absurd command-line values are refused with a reason and exit 2", "[sim][integration]") {
  isolate_dds();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--rtf", "nan"}, "--rtf"},
      {{"--rtf", "-1"}, "--rtf"},
      {{"--rtf", "inf"}, "--rtf"},
      {{"--rtf", "1e9"}, "--rtf"},
      {{"--duration", "nan"}, "--duration"},
      {{"--duration", "-5"}, "--duration"},
      {{"--lockstep-timeout", "0"}, "--lockstep-timeout"},
      {{"--wait-robots-timeout", "nan"}, "--wait-robots-timeout"},
      {{"--wait-truth-readers-timeout", "-1"}, "--wait-truth-readers-timeout"},
      {{"--progress-period", "nan"}, "--progress-period"},
      {{"--wait-robots", "-3"}, "--wait-robots"},
      {{"--inject-latency-ms", "nan"}, "--inject-latency-ms"},
      {{"--drop-frames-pct", "3:150"}, "--drop-frames-pct"},
      {{"--at", "nan", "--snapshot", "1", "--out", "/tmp"}, "--at"},
  };
  for (const auto& [args, named] : cases) {
    std::vector<std::string> all{"--no-cameras"};
    all.insert(all.end(), args.begin(), args.end());
    SimProcess sim(kWorld, all);
    INFO(args[0] << " " << args[1]);
    REQUIRE(sim.process().wait(20s) == 2);
    CHECK_THAT(sim.log(), Catch::Contains(named));
  }
}

TEST_CASE("forged wheel commands with a copied session change nothing and are counted; forged presence refused",
          "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  picket::wire::Participant forger_participant;  // another process as far as DDS can tell
  Observer obs(participant);
  FakeRobot owner(participant, 1, 5001);
  owner.announce();
  auto spawned = obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 10s);
  REQUIRE(spawned);
  // the forger copies the owner's session (it is public on fleet/robots) and floods the wheels
  FakeRobot forger(forger_participant, 1, 5001);
  forger.announce();
  auto refused = obs.wait_event(picket_msg_EVENT_DUPLICATE_REFUSED, 1, 10s);
  REQUIRE(refused);
  const auto until = std::chrono::steady_clock::now() + 1500ms;
  int forged = 0;
  while (std::chrono::steady_clock::now() < until) {
    owner.command(owner.newest_frame().value_or(0), 0.0, 0.0);
    for (int i = 0; i < 5; ++i, ++forged) forger.command(owner.newest_frame().value_or(0), i % 2 ? 5.0 : 100.0, 5.0);
    std::this_thread::sleep_for(10ms);
  }
  auto t = obs.wait_truth_time(obs.truths().back().sim_time_s + 0.3, 5s);
  REQUIRE(t);
  CHECK(speed(*t, "robot_1") < 0.02);
  const picket_msg_RobotTruth& r = t->robots.at(1);
  CHECK(r.online);
  CHECK(r.session == 5001);
  CHECK(r.commands_foreign >= static_cast<std::uint32_t>(forged / 2));
  CHECK(r.commands_clamped == 0);  // the forger's huge values were refused, not clamped
  CHECK(r.presence_refused >= 1);
  CHECK(r.left_rad_s == 0.0);
  auto foreign = obs.wait_event(picket_msg_EVENT_COMMAND_FOREIGN, 1, 5s);
  REQUIRE(foreign);
  // logged at a bounded rate: hundreds of forged commands, a few lines
  std::size_t lines = 0;
  for (std::size_t p = sim.log().find("command_foreign"); p != std::string::npos;
       p = sim.log().find("command_foreign", p + 1)) {
    ++lines;
  }
  CHECK(lines >= 1);
  CHECK(lines <= 5);
  // the owner still drives
  const auto drive_until = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < drive_until) {
    owner.command(owner.newest_frame().value_or(0), 3.0, 3.0);
    std::this_thread::sleep_for(30ms);
  }
  auto driven = obs.wait_truth_time(0.0, 1s);
  REQUIRE(driven);
  CHECK(speed(*driven, "robot_1") > 0.1);
}

TEST_CASE("realtime: each robot's frames at its own phase, exactly one per period", "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  Observer obs(participant);
  REQUIRE(obs.wait_matched(10s));
  ChildProcess responder({bin_path("picket-responder"), "--first", "1", "--robots", "3"}, sim.dir() + "/resp.log");
  for (std::uint32_t id = 1; id <= 3; ++id) REQUIRE(obs.wait_event(picket_msg_EVENT_SPAWNED, id, 10s));
  auto start = obs.wait_truth_time(obs.truths().back().sim_time_s + 0.5, 10s);
  REQUIRE(start);
  REQUIRE(obs.wait_truth_time(start->sim_time_s + 2.0, 10s));
  // from truth frame to truth frame, every linked robot was sent exactly one more frame
  std::size_t pairs = 0;
  for (std::size_t i = 1; i < obs.truths().size(); ++i) {
    const SeenTruth& a = obs.truths()[i - 1];
    const SeenTruth& b = obs.truths()[i];
    if (a.sim_time_s < start->sim_time_s || b.frame != a.frame + 1) continue;
    for (std::uint32_t id = 1; id <= 3; ++id) {
      INFO("robot " << id << " frame " << b.frame);
      CHECK(b.robots.at(id).frames_published == a.robots.at(id).frames_published + 1);
    }
    ++pairs;
  }
  CHECK(pairs >= 25);
  // and the robots' frames are sensed at different steps of the period: their answered frames are
  // all current, so the latency stays that of one frame
  const SeenTruth& last = obs.truths().back();
  for (std::uint32_t id = 1; id <= 3; ++id) CHECK(last.robots.at(id).frames_answered > 20);
}

TEST_CASE("a stall of the sim itself is not a robot fault, and its missed time is not run at once",
          "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras"});
  picket::wire::Participant participant;
  Observer obs(participant);
  REQUIRE(obs.wait_matched(10s));
  ChildProcess responder({bin_path("picket-responder"), "--first", "1", "--robots", "2", "--left", "1.0", "--right",
                          "1.0"},
                         sim.dir() + "/resp.log");
  REQUIRE(obs.wait_event(picket_msg_EVENT_SPAWNED, 2, 10s));
  auto before = obs.wait_truth_time(obs.truths().back().sim_time_s + 0.5, 10s);
  REQUIRE(before);
  sim.process().signal(SIGSTOP);
  std::this_thread::sleep_for(3s);
  sim.process().signal(SIGCONT);
  const auto resumed = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(500ms);
  obs.poll();
  const double sim_after_half_s = obs.truths().back().sim_time_s;
  const double wall_since_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - resumed).count();
  // realtime resumes from now: half a second later, not 3.5 s of sim time
  CHECK(sim_after_half_s - before->sim_time_s < 0.3 + 0.5 + wall_since_s);
  REQUIRE(obs.wait_truth_time(sim_after_half_s + 3.0, 10s));
  for (const SeenEvent& e : obs.events()) {
    INFO("event " << picket::wire::event_kind_name(e.kind) << " robot " << e.robot_id << ": " << e.detail);
    CHECK(e.kind != picket_msg_EVENT_OFFLINE);
    CHECK(e.kind != picket_msg_EVENT_TAKEN_OVER);
  }
  bool stall_seen = false;
  for (const SeenEvent& e : obs.events()) stall_seen |= e.kind == picket_msg_EVENT_HEALTH && e.subject == "stall";
  CHECK(stall_seen);
  CHECK(obs.truths().back().robots.at(1).online);
  CHECK(obs.truths().back().robots.at(2).online);
}

TEST_CASE("frame drops and latency injected by the sim on request", "[sim][integration]") {
  isolate_dds();
  SimProcess sim(kWorld, {"--no-cameras", "--clock", "lockstep", "--wait-robots", "2", "--duration", "4",
                          "--drop-frames-pct", "1:50", "--inject-latency-ms", "2:30"});
  picket::wire::Participant participant;
  Observer obs(participant);
  REQUIRE(obs.wait_matched(10s));
  ChildProcess responder({bin_path("picket-responder"), "--first", "1", "--robots", "2"}, sim.dir() + "/resp.log");
  REQUIRE(sim.process().wait(60s) == 0);
  obs.poll();
  REQUIRE_FALSE(obs.truths().empty());
  const SeenTruth& last = obs.truths().back();
  const auto& r1 = last.robots.at(1);
  const auto& r2 = last.robots.at(2);
  // robot 1: about half its frames withheld, and none of those is waited for
  CHECK(r1.frames_dropped > last.frame / 4);
  CHECK(r1.frames_dropped < last.frame * 3 / 4);
  CHECK(r1.frames_published + r1.frames_dropped == last.frame + 1);
  CHECK(r1.frames_late == 0);
  // robot 2: every frame, each sent 30 ms late (the lockstep waits for it)
  CHECK(r2.frames_dropped == 0);
  CHECK(r2.injected_latency_ms == Approx(30.0));
  CHECK(r2.frames_late == 0);
  CHECK(r2.frames_answered + 1 >= last.frame);
  bool announced = false;
  for (const SeenEvent& e : obs.events()) announced |= e.kind == picket_msg_EVENT_FAULT;
  CHECK(announced);
}

namespace {
// user + system CPU seconds the process has used so far (/proc/PID/stat fields 14 and 15)
double cpu_seconds(pid_t pid) {
  const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
  REQUIRE(!stat.empty());
  std::istringstream rest(stat.substr(stat.rfind(')') + 2));
  std::string field;
  for (int i = 3; i < 14; ++i) rest >> field;
  double utime = 0, stime = 0;
  rest >> utime >> stime;
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}
}  // namespace

TEST_CASE("a sim waiting for its fleet sleeps: no core spent while robots join or the monitor is late",
          "[sim][integration]") {
  // a joined robot's commands (and its presence while truth readers are awaited) once left the sim's
  // waitset triggered: the wait spun a core, just when the joining robots needed it (measured 4.9 s of
  // CPU in 5 s). A spinning sim uses ~2 s of CPU here; a sleeping one some tens of milliseconds.
  isolate_dds();
  const bool truth_readers = GENERATE(false, true);
  INFO((truth_readers ? "waiting for a truth reader" : "waiting for a second robot"));
  std::vector<std::string> args{"--no-cameras", "--clock", "lockstep", "--duration", "2"};
  if (truth_readers) {
    args.insert(args.end(), {"--wait-truth-readers", "1", "--wait-truth-readers-timeout", "30"});
  } else {
    args.insert(args.end(), {"--wait-robots", "2", "--wait-robots-timeout", "30"});
  }
  SimProcess sim(kWorld, args);
  picket::wire::Participant participant;
  FakeRobot robot(participant, 1, 1001);
  robot.announce();
  std::this_thread::sleep_for(500ms);  // joined (or at least announced)
  const double before = cpu_seconds(sim.process().pid());
  for (int i = 0; i < 100; ++i) {  // 2 s of a robot commanding zero while it waits, as a real one does
    robot.command(0, 0.0, 0.0);
    std::this_thread::sleep_for(20ms);
  }
  const double used = cpu_seconds(sim.process().pid()) - before;
  INFO("sim log:\n" << sim.log());
  CHECK(used < 0.5);
  ::kill(sim.process().pid(), SIGTERM);
  CHECK(sim.process().wait(10s).has_value());
}
