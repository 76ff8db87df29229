// identity by writer for sensor frames, without DDS Security: a real picket-sim and a real picket-robot;
// a second participant forges the robot's RGB-D frames (all green, frame 2^62, the current sim time) and
// sonar scans (every echo at 5 cm).
// The robot takes frames only from the sim that announced its spawn: the forgery changes nothing it
// claims, is counted and logged at a bounded rate; a restarted sim (a new participant) is followed.
#include <signal.h>

#include <catch2/catch.hpp>
#include <regex>
#include <thread>
#include <vector>

#include "forger.hpp"
#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

// one robot facing west, the only intruder (blue) behind it: a green sighting can only be forged
const char* kWorld = R"(name: forged_frames
arena: {size: [16, 12]}
robots:
  - {id: 1, start: {x: 8.0, y: 6.0, yaw_deg: 180}}
intruders:
  - {name: blue, color: [20, 40, 230], start: {x: 14.5, y: 1.5, yaw_deg: 0}, motion: {kind: still}}
)";

// the newest truth row of robot `id` seen so far (frames answered), or -1
long answered(const Observer& obs, std::uint32_t id) {
  for (auto it = obs.truths().rbegin(); it != obs.truths().rend(); ++it) {
    auto r = it->robots.find(id);
    if (r != it->robots.end()) return static_cast<long>(r->second.frames_answered);
  }
  return -1;
}

// polls until robot `id` has answered at least `n` frames (of the newest sim's truth)
bool wait_answered(Observer& obs, std::uint32_t id, long n, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    obs.poll();
    if (answered(obs, id) >= n) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

struct ClaimWatch {
  explicit ClaimWatch(const picket::wire::Participant& p)
      : reader(p, std::string(picket::wire::kFleetTelemetryTopic), picket::wire::Profile::kClaim) {}
  void poll() {
    auto s = reader.take(256);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.info(i).valid_data || s[i].robot_id != 1) continue;
      ++claims;
      if (std::string(s[i].target) == "green") ++green;
      for (const auto& seen : picket::wire::view(s[i].sightings)) {
        if (picket::wire::view(seen.intruder) == "green") ++green;
      }
      newest_frame = std::max(newest_frame, s[i].frame);
    }
  }
  picket::wire::Reader<picket_msg_Claim> reader;
  long claims = 0, green = 0;
  std::uint64_t newest_frame = 0;
};

}  // namespace

TEST_CASE("robot: forged RGB-D frames from a second participant change nothing and are counted, a restarted sim is "
          "followed", "[security][robot][integration]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-forged-frames");
  picket::wire::Participant participant;
  Observer obs(participant);
  ClaimWatch claims(participant);
  auto sim = std::make_unique<SimProcess>(kWorld, std::vector<std::string>{"--duration", "120"});
  REQUIRE(obs.wait_matched(15s));
  ChildProcess robot({bin_path("picket-robot"), "--id", "1", "--policy", "thesis"}, dir + "/robot.log");
  INFO("robot log:\n" << read_file(dir + "/robot.log"));
  REQUIRE(wait_answered(obs, 1, 5, 20s));
  CHECK_THAT(read_file(dir + "/robot.log"), Catch::Contains("following the simulator participant"));

  // the forger: another participant (another process as far as DDS can tell) on robot 1's camera topic
  Forger forging;
  const picket::wire::Participant& forger_participant = forging.participant();
  picket::wire::Writer<picket_msg_RgbdFrame> forger(forger_participant, picket::wire::rgbd_topic(1),
                                                    picket::wire::Profile::kSensor);
  constexpr int kW = 160, kH = 120;
  std::vector<std::uint8_t> colour(static_cast<std::size_t>(kW * kH * 3));
  for (std::size_t i = 0; i < colour.size(); i += 3) {
    colour[i] = 20;
    colour[i + 1] = 210;
    colour[i + 2] = 40;
  }
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(kW * kH), 1500);
  picket_msg_RgbdFrame f{};
  f.robot_id = 1;
  f.frame = std::uint64_t{1} << 62;
  f.intrinsics = {kW, kH, 100.0F, 100.0F, 80.0F, 60.0F, 0.3F, 8.0F};
  f.color = picket::wire::borrow_seq(colour);
  f.depth_mm = picket::wire::borrow_seq(depth);
  // and its sonar: every echo at 5 cm (a robot that believed it would back away), the same frame number
  picket::wire::Writer<picket_msg_SonarScan> forged_sonar(forger_participant, picket::wire::sonar_topic(1),
                                                          picket::wire::Profile::kSensor);
  picket_msg_SonarScan scan{};
  scan.robot_id = 1;
  scan.frame = f.frame;
  for (float& r : scan.range_m) r = 0.05F;
  // what robot 1 answers: a command for the forged frame number would mean it acted on a forged scan
  picket::wire::Reader<picket_msg_WheelCommand> wheels(participant, picket::wire::wheels_topic(1),
                                                       picket::wire::Profile::kCommand);
  long forged_answers = 0;
  auto poll_wheels = [&] {
    auto w = wheels.take(64);
    for (std::size_t i = 0; i < w.size(); ++i) forged_answers += w.info(i).valid_data && w[i].answers_frame == f.frame;
  };
  // the robot's readers must know both writers first: under load discovery of a new writer takes seconds, and
  // a forgery the robot never received would prove nothing
  REQUIRE(forger.wait_for_readers(1, std::chrono::milliseconds(20000)));
  REQUIRE(forged_sonar.wait_for_readers(1, std::chrono::milliseconds(20000)));
  const long answered_before = answered(obs, 1);
  claims.poll();
  claims.green = 0;
  int written = 0;
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < until) {
    obs.poll();
    claims.poll();
    // stamped with the newest sim time, so the frame is fresh by every clock the robot keeps
    const double now_s = obs.truths().empty() ? 0.0 : obs.truths().back().sim_time_s;
    f.sim_time_ns = static_cast<std::int64_t>((now_s + 0.05) * 1e9);
    written += forger.write(f) ? 1 : 0;
    if (written % 4 == 0) {
      scan.sim_time_ns = f.sim_time_ns;
      forged_sonar.write(scan);
    }
    poll_wheels();
    std::this_thread::sleep_for(5ms);
  }
  REQUIRE(written > 500);
  std::this_thread::sleep_for(300ms);
  obs.poll();
  claims.poll();
  INFO("forged frames written " << written << ", claims of robot 1 during the forgery " << claims.claims);
  CHECK(claims.claims > 20);      // the robot kept deciding ...
  CHECK(claims.green == 0);       // ... and never saw the forged green
  poll_wheels();
  CHECK(forged_answers == 0);     // nor answered a forged scan
  CHECK(answered(obs, 1) > answered_before + 20);  // and kept answering the sim's frames
  const std::string log = read_file(dir + "/robot.log");
  CHECK_THAT(log, Catch::Contains("rgbd sample(s) (not_the_sim"));
  CHECK_THAT(log, Catch::Contains("sonar sample(s) (not_the_sim"));
  // bounded: hundreds of forged frames, a few lines
  std::size_t lines = 0;
  for (std::size_t at = log.find("refused"); at != std::string::npos; at = log.find("refused", at + 1)) ++lines;
  CHECK(lines <= 8);

  // the sim restarts (a new participant): the robot follows it and answers its frames
  sim->process().signal(SIGTERM);
  REQUIRE(sim->process().wait(10s).has_value());
  sim = std::make_unique<SimProcess>(kWorld, std::vector<std::string>{"--duration", "120"});
  const auto restart_deadline = std::chrono::steady_clock::now() + 20s;
  bool new_session = false;
  while (!new_session && std::chrono::steady_clock::now() < restart_deadline) {
    std::this_thread::sleep_for(100ms);
    new_session = read_file(dir + "/robot.log").find("a new simulator session") != std::string::npos;
  }
  CHECK(new_session);
  // the new sim's own truth: its frame counters start again, and the robot answers them
  obs.poll();
  const std::size_t from = obs.truths().size();
  bool answering = false;
  const auto answer_deadline = std::chrono::steady_clock::now() + 15s;
  while (!answering && std::chrono::steady_clock::now() < answer_deadline) {
    obs.poll();
    for (std::size_t i = from; i < obs.truths().size() && !answering; ++i) {
      auto r = obs.truths()[i].robots.find(1);
      answering = r != obs.truths()[i].robots.end() && r->second.frames_answered >= 10;
    }
    std::this_thread::sleep_for(20ms);
  }
  CHECK(answering);

  robot.signal(SIGTERM);
  CHECK(robot.wait(10s) == 0);
  const std::string end = read_file(dir + "/robot.log");
  std::smatch m;
  REQUIRE(std::regex_search(end, m, std::regex("samples refused by source: not_the_sim ([0-9]+)")));
  // the readers keep one sample per robot (keep-last-1): a forged frame is counted when it is the newest the
  // robot finds at a sonar frame, not for every write; it must have been counted at least once
  CHECK(std::stol(m[1].str()) >= 1);
}
