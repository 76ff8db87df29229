// real picket-robot processes against a real picket-sim in lockstep: the thesis's behaviours end to end
#include <signal.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

std::string scenario_path(const std::string& name) { return std::string(PICKET_SOURCE_DIR) + "/scenarios/" + name; }

// every claim of every robot, by (robot, frame)
struct ClaimLog {
  explicit ClaimLog(const picket::wire::Participant& p)
      : reader(p, std::string(picket::wire::kFleetTelemetryTopic), picket::wire::Profile::kClaim) {}
  void poll() {
    auto s = reader.take(256);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.info(i).valid_data) continue;
      Entry e{s[i].frame, picket::wire::claim_mode_name(s[i].mode), s[i].target, s[i].target_distance_m, {},
              s[i].x_m, s[i].y_m, static_cast<double>(s[i].sim_time_ns) * 1e-9};
      for (const auto& seen : picket::wire::view(s[i].sightings)) e.seen[seen.intruder] = seen.distance_m;
      claims[s[i].robot_id][s[i].frame] = e;
    }
  }
  struct Entry {
    std::uint64_t frame;
    std::string mode;
    std::string target;
    float target_distance_m;
    std::map<std::string, float> seen;
    double x_m;
    double y_m;
    double t_s;
  };
  picket::wire::Reader<picket_msg_Claim> reader;
  std::map<std::uint32_t, std::map<std::uint64_t, Entry>> claims;
};

// a lockstep sim on a shipped scenario, its robots as real processes, polled until the sim ends
// the sim time at which each robot (by id) claims to follow `intruder` (pursue or stop), by frame
std::map<std::uint64_t, std::set<std::uint32_t>> followers_by_frame(const ClaimLog& log, const std::string& intruder) {
  std::map<std::uint64_t, std::set<std::uint32_t>> out;
  for (const auto& [id, frames] : log.claims) {
    for (const auto& [f, c] : frames) {
      if (c.target == intruder && (c.mode == "pursue" || c.mode == "stop")) out[f].insert(id);
    }
  }
  return out;
}

// the longest run of consecutive truth samples (in sim seconds) in which `body` touches anything
double longest_contact_s(const Observer& obs, const std::string& body) {
  double longest = 0.0;
  double since = -1.0;
  for (const SeenTruth& t : obs.truths()) {
    bool touching = false;
    for (const auto& [a, b] : t.contacts) touching = touching || a == body || b == body;
    if (touching && since < 0.0) since = t.sim_time_s;
    if (!touching) since = -1.0;
    if (since >= 0.0) longest = std::max(longest, t.sim_time_s - since);
  }
  return longest;
}

struct LockstepRun {
  LockstepRun(const std::string& scenario, std::vector<std::uint32_t> ids, double duration_s,
              const std::string& policy = "thesis")
      : tag(isolate_dds()), dir(make_temp_dir("picket-robot-test")), observer(participant), claims(participant) {
    const std::string path = scenario.find('/') == std::string::npos ? scenario_path(scenario) : scenario;
    sim = std::make_unique<ChildProcess>(
        std::vector<std::string>{bin_path("picket-sim"), "--scenario", path, "--clock",
                                 "lockstep", "--wait-robots", std::to_string(ids.size()), "--duration",
                                 std::to_string(duration_s)},
        dir + "/sim.log");
    REQUIRE(observer.wait_matched(10s));
    for (std::uint32_t id : ids) {
      robots.push_back(std::make_unique<ChildProcess>(
          std::vector<std::string>{bin_path("picket-robot"), "--id", std::to_string(id), "--policy", policy},
          dir + "/robot" + std::to_string(id) + ".log"));
    }
  }
  // polls truth and claims once
  void poll() {
    observer.poll();
    claims.poll();
  }
  // polls truth and claims while the sim runs; true when it finished by itself
  bool run_to_end(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      observer.poll();
      claims.poll();
      if (auto st = sim->wait(5ms)) {
        std::this_thread::sleep_for(200ms);
        observer.poll();
        claims.poll();
        return *st == 0;
      }
    }
    return false;
  }
  std::string tag;
  std::string dir;
  picket::wire::Participant participant;
  Observer observer;
  ClaimLog claims;
  std::unique_ptr<ChildProcess> sim;
  std::vector<std::unique_ptr<ChildProcess>> robots;
};

bool touches(const Observer& obs, const std::string& body) {
  for (const SeenEvent& e : obs.events()) {
    if (e.kind == picket_msg_EVENT_COLLISION && e.subject.find(body) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("corridor: the robot keeps to the centre line and never touches a wall", "[robot][integration]") {
  LockstepRun run("corridor.yaml", {1}, 45.0);
  REQUIRE(run.run_to_end(120s));
  const auto& truths = run.observer.truths();
  REQUIRE(truths.size() > 600);
  // the corridor's inner faces are at y = 2.0 and y = 4.0: its centre line is y = 3.0
  double worst = 0.0;
  int inside = 0;
  double max_x = 0.0;
  for (const SeenTruth& t : truths) {
    const auto& p = t.bodies.at("robot_1");
    max_x = std::max(max_x, p[0]);
    if (p[0] < 5.0 || p[0] > 13.5) continue;  // settled, and not yet out of the far end
    ++inside;
    worst = std::max(worst, std::abs(p[1] - 3.0));
  }
  INFO("samples inside " << inside << ", furthest x " << max_x << ", worst offset " << worst << " m");
  CHECK(inside > 100);
  CHECK(worst < 0.1);
  CHECK_FALSE(touches(run.observer, "robot_1"));
}

TEST_CASE("open field: the robot finds the intruder, approaches it and stops at the standoff",
          "[robot][integration]") {
  LockstepRun run("open_field.yaml", {1}, 50.0);
  REQUIRE(run.run_to_end(120s));
  const auto& claims = run.claims.claims[1];
  REQUIRE(!claims.empty());
  bool followed = false;
  for (const auto& [f, c] : claims) followed = followed || c.target == "blue";
  CHECK(followed);
  const SeenTruth& last = run.observer.truths().back();
  const auto& r = last.bodies.at("robot_1");
  const auto& b = last.bodies.at("blue");
  const double gap = std::hypot(r[0] - b[0], r[1] - b[1]);
  // the thesis holds 1.79-1.84 m (Table 4, centre to centre); its stop rule, scaled, gives ours
  INFO("final distance robot -> intruder " << gap << " m, robot speed " << std::hypot(r[3], r[4]));
  CHECK(gap > 1.2);
  CHECK(gap < 2.4);
  CHECK(std::hypot(r[3], r[4]) < 0.02);
  CHECK_FALSE(touches(run.observer, "robot_1"));
}

TEST_CASE("thesis world: 4 robots cross the passage without a collision and choose the nearer intruder",
          "[robot][integration]") {
  LockstepRun run("thesis.yaml", {1, 2, 3, 4}, 66.0);
  REQUIRE(run.run_to_end(300s));
  for (std::uint32_t id = 1; id <= 4; ++id) {
    const std::string name = "robot_" + std::to_string(id);
    INFO(name);
    CHECK_FALSE(touches(run.observer, name));
    // out of the passage (it ends at x = 15)
    CHECK(run.observer.truths().back().bodies.at(name)[0] > 15.0);
  }
  // every choice made while both intruders were in view picks the one the truth says is nearer
  int compared = 0, agreed = 0;
  std::map<std::uint64_t, const SeenTruth*> by_frame;
  for (const SeenTruth& t : run.observer.truths()) by_frame[t.frame] = &t;
  for (auto& [id, frames] : run.claims.claims) {
    for (const auto& [f, c] : frames) {
      if (c.target.empty() || c.seen.size() < 2 || by_frame.count(f) == 0) continue;
      const SeenTruth& t = *by_frame[f];
      const auto& r = t.bodies.at("robot_" + std::to_string(id));
      auto dist = [&](const std::string& n) {
        const auto& b = t.bodies.at(n);
        return std::hypot(r[0] - b[0], r[1] - b[1]);
      };
      const double db = dist("blue"), dg = dist("green");
      if (std::abs(db - dg) < 0.3) continue;  // too close to call from a depth image
      ++compared;
      if (c.target == (db < dg ? "blue" : "green")) ++agreed;
    }
  }
  INFO("compared " << compared << " agreed " << agreed);
  CHECK(compared > 20);
  CHECK(agreed >= compared * 95 / 100);
}

TEST_CASE("robot process: a duplicate id exits non-zero, a lost sim is waited for, SIGTERM stops at zero",
          "[robot][integration]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-robot-life");
  picket::wire::Participant participant;
  Observer obs(participant);
  picket::wire::Reader<picket_msg_WheelCommand> wheels(participant, picket::wire::wheels_topic(1),
                                                       picket::wire::Profile::kCommand);
  const std::vector<std::string> sim_argv{bin_path("picket-sim"), "--scenario", scenario_path("open_field.yaml")};
  auto sim = std::make_unique<ChildProcess>(sim_argv, dir + "/sim1.log");
  ChildProcess robot({bin_path("picket-robot"), "--id", "1", "--policy", "thesis"}, dir + "/robot.log");
  REQUIRE(obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 10s));

  ChildProcess second({bin_path("picket-robot"), "--id", "1", "--policy", "thesis"}, dir + "/second.log");
  CHECK(second.wait(10s) == 3);
  CHECK_THAT(read_file(dir + "/second.log"), Catch::Contains("already live"));
  CHECK(robot.running());

  // the simulator dies: the robot stops, says so once, and waits
  sim->signal(SIGKILL);
  sim->wait(5s);
  std::this_thread::sleep_for(1500ms);
  CHECK(robot.running());
  CHECK_THAT(read_file(dir + "/robot.log"), Catch::Contains("no sensor frame"));
  // a new simulator: the robot's presence (transient-local) reaches it and the robot drives again
  sim = std::make_unique<ChildProcess>(sim_argv, dir + "/sim2.log");
  const auto respawn_deadline = std::chrono::steady_clock::now() + 15s;
  bool resumed = false;
  while (!resumed && std::chrono::steady_clock::now() < respawn_deadline) {
    std::this_thread::sleep_for(100ms);
    resumed = read_file(dir + "/robot.log").find("frames are back") != std::string::npos;
  }
  CHECK(resumed);

  // SIGTERM: a zero command, then exit 0
  robot.signal(SIGTERM);
  CHECK(robot.wait(5s) == 0);
  CHECK_THAT(read_file(dir + "/robot.log"), Catch::Contains("sent a zero command"));
  bool zero = false;
  for (int i = 0; i < 50 && !zero; ++i) {
    auto s = wheels.take();
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (s.info(k).valid_data) zero = s[k].left_rad_s == 0.0 && s[k].right_rad_s == 0.0;
    }
    std::this_thread::sleep_for(20ms);
  }
  CHECK(zero);
}

TEST_CASE("picket: in the thesis world both intruders are followed at once within 30 s of leaving the passage, "
          "without a collision", "[robot][integration][picket]") {
  LockstepRun run("thesis.yaml", {1, 2, 3, 4}, 85.0, "picket");
  REQUIRE(run.run_to_end(900s));
  const auto& truths = run.observer.truths();
  REQUIRE(!truths.empty());
  // the first sim time a robot is out of the passage (x > 15)
  double exit_s = -1.0;
  std::map<std::uint64_t, double> time_of;
  for (const SeenTruth& t : truths) {
    time_of[t.frame] = t.sim_time_s;
    for (std::uint32_t id = 1; id <= 4 && exit_s < 0.0; ++id) {
      const auto it = t.bodies.find("robot_" + std::to_string(id));
      if (it != t.bodies.end() && it->second[0] > 15.0) exit_s = t.sim_time_s;
    }
  }
  REQUIRE(exit_s > 0.0);
  const auto blue = followers_by_frame(run.claims, "blue");
  const auto green = followers_by_frame(run.claims, "green");
  double both_s = -1.0;
  std::size_t frames_after = 0;
  std::size_t frames_both = 0;
  for (const auto& [f, t] : time_of) {
    const bool b = blue.count(f) != 0;
    const bool g = green.count(f) != 0;
    if (b && g && both_s < 0.0) both_s = t;
    if (both_s >= 0.0) {
      ++frames_after;
      if (b && g) ++frames_both;
    }
  }
  std::string heard;
  for (const auto& [id, frames] : run.claims.claims) heard += " robot " + std::to_string(id) + ": " + std::to_string(frames.size());
  INFO("claims heard per robot, of " << time_of.size() << " truth frames:" << heard);
  INFO("first robot out of the passage at " << exit_s << " s; both followed from " << both_s << " s; both followed in "
                                            << frames_both << " of " << frames_after << " frames since");
  REQUIRE(both_s > 0.0);
  CHECK(both_s - exit_s < 30.0);
  CHECK(frames_both >= frames_after * 8 / 10);
  for (std::uint32_t id = 1; id <= 4; ++id) {
    const std::string name = "robot_" + std::to_string(id);
    INFO(name);
    CHECK(longest_contact_s(run.observer, name) < 1.0);
  }
}

TEST_CASE("picket: kill the only follower of one intruder and another robot takes it over", "[robot][integration][picket]") {
  LockstepRun run("thesis.yaml", {1, 2, 3}, 110.0, "picket");
  // wait until both intruders are followed, one of them by a single robot, the other backed up, for 3 s
  const auto deadline = std::chrono::steady_clock::now() + 900s;
  std::string lonely;
  std::uint32_t victim = 0;
  double since_s = -1.0;
  while (victim == 0 && std::chrono::steady_clock::now() < deadline && !run.sim->wait(5ms)) {
    run.poll();
    if (run.observer.truths().empty()) continue;
    // the newest frame every robot has claimed
    std::uint64_t frame = UINT64_MAX;
    for (std::uint32_t id = 1; id <= 3; ++id) {
      const auto& c = run.claims.claims[id];
      frame = std::min<std::uint64_t>(frame, c.empty() ? 0 : c.rbegin()->first);
    }
    if (frame == 0) continue;
    std::map<std::string, std::vector<std::uint32_t>> followers;
    for (std::uint32_t id = 1; id <= 3; ++id) {
      const auto it = run.claims.claims[id].find(frame);
      if (it == run.claims.claims[id].end()) continue;
      if (it->second.mode == "pursue" || it->second.mode == "stop") followers[it->second.target].push_back(id);
    }
    const double now_s = run.observer.truths().back().sim_time_s;
    // the fleet in place: one intruder with its follower alone, the other with its follower and the
    // spare backing it up (holding at its watch place, mode stop); a kill while the spare is still on
    // its way out of the passage measures a drive, not the takeover rule
    std::string candidate;
    for (const std::string name : {"blue", "green"}) {
      if (followers[name].size() == 1 && followers[name == "blue" ? "green" : "blue"].size() >= 2) candidate = name;
    }
    if (candidate.empty() || candidate != lonely) {
      lonely = candidate;
      since_s = now_s;
    } else if (now_s - since_s > 3.0) {
      victim = followers[lonely][0];
    }
  }
  INFO("intruder " << lonely << ", its only follower robot " << victim);
  REQUIRE(victim != 0);
  const double killed_s = run.observer.truths().back().sim_time_s;
  run.robots[victim - 1]->signal(SIGKILL);
  // another robot claims to follow it again
  double again_s = -1.0;
  const auto take_deadline = std::chrono::steady_clock::now() + 300s;
  while (again_s < 0.0 && std::chrono::steady_clock::now() < take_deadline && !run.sim->wait(5ms)) {
    run.poll();
    for (const auto& [id, frames] : run.claims.claims) {
      if (id == victim) continue;
      for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
        if (it->second.target == lonely && (it->second.mode == "pursue" || it->second.mode == "stop")) {
          for (const SeenTruth& t : run.observer.truths()) {
            if (t.frame == it->first && t.sim_time_s > killed_s) again_s = t.sim_time_s;
          }
        }
        break;
      }
    }
    if (run.observer.truths().back().sim_time_s > killed_s + 30.0) break;
  }
  INFO("killed at " << killed_s << " s, followed again at " << again_s << " s");
  {
    // the claims of every robot around the kill, for the record (why a takeover took as long as it did)
    std::ofstream dump(run.dir + "/claims.tsv");
    for (const auto& [id, frames] : run.claims.claims) {
      for (const auto& [f, c] : frames) {
        if (c.t_s < killed_s - 5.0 || c.t_s > killed_s + 30.0) continue;
        dump << id << '\t' << c.t_s << '\t' << c.mode << '\t' << c.target << '\t' << c.x_m << '\t' << c.y_m;
        for (const auto& [name, d] : c.seen) dump << '\t' << name << ':' << d;
        dump << '\n';
      }
    }
  }
  INFO("claims around the kill in " << run.dir << "/claims.tsv");
  REQUIRE(again_s > 0.0);
  // the goal: followed again within 2 s of sim time (the dead claim's 0.4 s expiry included), plus
  // 0.25 s because killed_s is the newest truth this test had polled when it sent SIGKILL, which may
  // trail the sim by a few 64 ms frames
  CHECK(again_s - killed_s <= 2.0 + 0.25);
}

TEST_CASE("picket: a robot facing a wall backs away and never pushes it for a second", "[robot][integration][picket]") {
  const std::string dir = make_temp_dir("picket-wall");
  const std::string scenario = dir + "/wall.yaml";
  {
    std::ofstream out(scenario);
    // a 6 x 4 m room; the robot 0.45 m from the east wall's inner face, facing it, nothing else
    out << "name: wall_ahead\nduration_s: 15\narena:\n  size: [6, 4]\n"
           "robots:\n  - {id: 1, start: {x: 5.35, y: 2.0, yaw_deg: 0}}\n";
  }
  LockstepRun run(scenario, {1}, 15.0, "picket");
  REQUIRE(run.run_to_end(300s));
  const auto& truths = run.observer.truths();
  REQUIRE(truths.size() > 100);
  double min_x = 1e9;
  for (const SeenTruth& t : truths) min_x = std::min(min_x, t.bodies.at("robot_1")[0]);
  const double contact = longest_contact_s(run.observer, "robot_1");
  INFO("longest contact " << contact << " s, robot x from 5.35 down to " << min_x);
  CHECK(contact < 1.0);
  // it turned away and drove off: it is well clear of the wall (x < 4.8) at some point
  CHECK(min_x < 4.8);
}

TEST_CASE("picket-robot refuses absurd command-line values with exit 2 and says why", "[robot][integration]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-robot-cli");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--id", "0"}, "--id"},
      {{"--id", "-3"}, "--id"},
      {{"--id", "4294967296"}, "--id"},
      {{"--id", "1", "--frame-timeout", "nan"}, "--frame-timeout"},
      {{"--id", "1", "--frame-timeout", "-1"}, "--frame-timeout"},
      {{"--id", "1", "--frame-timeout", "inf"}, "--frame-timeout"},
      {{"--id", "1", "--stale-limit", "0"}, "--stale-limit"},
      {{"--id", "1", "--policy", "nope"}, "--policy"},
      {{"--id", "1", "--pose", "nan,1,0"}, "--pose"},
      {{"--id", "1", "--pose", "1,2"}, "--pose"},
      {{"--id", "1", "--config", "/nonexistent/robot.yaml"}, "--config"},
      // a picket parameter out of range: refused before anything starts, at its file, line and key
      {{"--id", "1", "--config", dir + "/bad_picket.yaml"}, "bad_picket.yaml:3: key 'picket.watch.half_view_rad'"},
      {{"--id", "1", "--config", dir + "/unknown_picket.yaml"}, "unknown_picket.yaml:2: key 'picket.standoff_m'"},
  };
  {
    std::ofstream(dir + "/bad_picket.yaml") << "picket:\n  watch:\n    half_view_rad: 9\n";
    std::ofstream(dir + "/unknown_picket.yaml") << "picket:\n  standoff_m: 2\n";
  }
  int k = 0;
  for (const auto& [args, key] : cases) {
    std::vector<std::string> argv{bin_path("picket-robot")};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string log = dir + "/case" + std::to_string(k++) + ".log";
    ChildProcess robot(argv, log);
    INFO(args.back() << " -> " << read_file(log));
    CHECK(robot.wait(10s) == 2);
    CHECK_THAT(read_file(log), Catch::Contains(key));
  }
}
