// picket-monitor on real runs: every claim of a lockstep run with video is counted; a monitor killed
// mid-run leaves a partial report and a playable video; in the dark nothing is detected although the
// renderer draws the intruder; two intruders of one colour are credited to the right bodies; a robot
// driven into a wall shows in stuck
#include <signal.h>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>
#include <cmath>
#include <thread>

#include "json_file.hpp"
#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

// one robot facing a still blue intruder 6 m ahead (the shipped open_field), `extra` appended
std::string open_field(const std::string& extra = "", const std::string& robots = "  - {id: 1, start: {x: 3.0, y: 6.0, yaw_deg: 0}}\n") {
  return "name: monitor_test\nduration_s: 60\narena:\n  size: [16, 12]\nrobots:\n" + robots +
         "spawn_points:\n  - {x: 1.5, y: 4.5, yaw_deg: 0}\n  - {x: 1.5, y: 7.5, yaw_deg: 0}\n"
         "intruders:\n  - name: blue\n    color: [20, 40, 230]\n    start: {x: 9.0, y: 6.0, yaw_deg: 180}\n"
         "    motion: {kind: still}\n" +
         extra;
}

// a run: the sim in lockstep, the monitor, and robots (real ones, or the responder's)
struct Run {
  std::string out;
  std::unique_ptr<SimProcess> sim;
  std::unique_ptr<ChildProcess> monitor;
  std::vector<std::unique_ptr<ChildProcess>> robots;

  Run(const std::string& scenario, int robot_count, double duration_s, bool video) {
    isolate_dds();
    sim = std::make_unique<SimProcess>(
        scenario, std::vector<std::string>{"--clock", "lockstep", "--duration", std::to_string(duration_s),
                                           "--wait-robots", std::to_string(robot_count), "--wait-truth-readers", "1",
                                           "--lockstep-timeout", "30"});
    out = sim->dir() + "/run";
    std::vector<std::string> argv{bin_path("picket-monitor"), "--scenario", sim->dir() + "/scenario.yaml", "--out", out,
                                  "--no-plots", "--idle-timeout", "60"};
    if (video) argv.push_back("--video");
    monitor = std::make_unique<ChildProcess>(argv, sim->dir() + "/monitor.log");
  }
  void add_robot(std::uint32_t id) {
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{bin_path("picket-robot"), "--id", std::to_string(id)},
        sim->dir() + "/robot-" + std::to_string(id) + ".log"));
  }
  void add_responder(double left, double right) {
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{bin_path("picket-responder"), "--robots", "1", "--left", std::to_string(left),
                                 "--right", std::to_string(right)},
        sim->dir() + "/responder.log"));
  }
  // Waits for the monitor to finish; its metrics.json.
  json finish() {
    const auto st = monitor->wait(600s);
    INFO(read_file(sim->dir() + "/monitor.log"));
    REQUIRE(st.has_value());
    CHECK(*st == 0);
    return read_json(out + "/metrics.json");
  }
  std::string logs() const {
    return "monitor:\n" + read_file(sim->dir() + "/monitor.log") + "\nsim:\n" + sim->log();
  }
};

}  // namespace

TEST_CASE("a lockstep run with video receives every claim its robots publish", "[monitor][integration]") {
  Run run(open_field("", "  - {id: 1, start: {x: 3.0, y: 6.0, yaw_deg: 0}}\n  - {id: 2, start: {x: 3.0, y: 3.0, yaw_deg: 20}}\n"),
          2, 20.0, true);
  run.add_robot(1);
  run.add_robot(2);
  const json m = run.finish();
  INFO(run.logs());
  REQUIRE_FALSE(m.empty());
  CHECK(m["partial"] == false);
  const json& c = m["claims"];
  // 20 s at 64 ms is 312 frames per robot: most of them answered with a claim
  CHECK(c["published"].get<int>() > 400);
  CHECK(c["received"] == c["published"]);
  CHECK(c["missed"] == 0);
  CHECK(c["robots"]["1"]["missed"] == 0);
  CHECK(c["robots"]["2"]["missed"] == 0);
  CHECK(c["refused"]["total"] == 0);
  // the report's first table has no warning
  const std::string report = read_file(run.out + "/report.md");
  CHECK(report.find("claims missed") == std::string::npos);
  CHECK(report.find("Partial report") == std::string::npos);
}

TEST_CASE("a monitor killed mid-run leaves a partial report and a playable video", "[monitor][integration]") {
  Run run(open_field(), 1, 120.0, true);
  run.add_robot(1);
  // wait for a partial metrics.json covering some sim time
  const auto deadline = std::chrono::steady_clock::now() + 300s;
  json partial;
  while (std::chrono::steady_clock::now() < deadline) {
    partial = read_json(run.out + "/metrics.json");
    if (partial.contains("sim_time_s") && partial["sim_time_s"].value("last_s", 0.0) >= 10.0) break;
    std::this_thread::sleep_for(200ms);
  }
  INFO(run.logs());
  REQUIRE_FALSE(partial.empty());
  run.monitor->signal(SIGKILL);
  REQUIRE(run.monitor->wait(10s).has_value());
  const json m = read_json(run.out + "/metrics.json");
  REQUIRE_FALSE(m.empty());
  CHECK(m["partial"] == true);
  CHECK(m["frames"].get<int>() > 100);
  CHECK(m["claims"]["published"].get<int>() > 0);
  const std::string report = read_file(run.out + "/report.md");
  CHECK(report.find("**Partial report**") != std::string::npos);
  // ffmpeg sees its input close and ends the fragmented MP4; ffprobe must decode frames from it
  int frames = 0;
  for (int attempt = 0; attempt < 50 && frames == 0; ++attempt) {
    std::this_thread::sleep_for(200ms);
    const std::string probe = run.sim->dir() + "/probe.txt";
    ChildProcess ffprobe({"/usr/bin/ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames", "-of", "default=nokey=1:noprint_wrappers=1",
                          run.out + "/topdown.mp4"},
                         probe);
    const auto st = ffprobe.wait(60s);
    if (st && *st == 0) frames = std::atoi(read_file(probe).c_str());
  }
  CHECK(frames > 50);
}

TEST_CASE("in the dark no robot detects the intruder the renderer draws", "[monitor][integration]") {
  // no light at all: the camera image is black, while the truth still counts the intruder's pixels
  Run dark(open_field("lighting: {ambient: 0.0, directional_intensity: 0.0}\n"), 1, 8.0, false);
  dark.add_robot(1);
  const json m = dark.finish();
  INFO(dark.logs());
  REQUIRE_FALSE(m.empty());
  const json& blue = m["coverage"]["per_intruder"]["blue"];
  // the robot searches (turns) in the dark: blue is in view for a part of the run only
  CHECK(blue["in_view"].get<double>() > 0.05);
  CHECK(blue["detected"].get<double>() == 0.0);
  CHECK(blue["followed"].get<double>() == 0.0);
  CHECK_FALSE(m["first_detection_s"].contains("blue"));

  // the same world lit: detected (the test can tell the two apart)
  Run lit(open_field(), 1, 8.0, false);
  lit.add_robot(1);
  const json l = lit.finish();
  INFO(lit.logs());
  CHECK(l["coverage"]["per_intruder"]["blue"]["detected"].get<double>() > 0.5);
  CHECK(l["first_detection_s"].contains("blue"));
}

TEST_CASE("two intruders of one colour are credited to the right bodies", "[monitor][integration]") {
  // blue_2 is nearer: the robot follows it, and sees both as "blue"
  const std::string world =
      "name: monitor_two_blue\nduration_s: 60\narena:\n  size: [16, 12]\nrobots:\n"
      "  - {id: 1, start: {x: 3.0, y: 6.0, yaw_deg: 0}}\n"
      "spawn_points:\n  - {x: 1.5, y: 4.5, yaw_deg: 0}\n"
      "intruders:\n"
      "  - name: blue\n    color: [20, 40, 230]\n    start: {x: 11.0, y: 7.6, yaw_deg: 180}\n    motion: {kind: still}\n"
      "  - name: blue_2\n    color: [20, 40, 230]\n    start: {x: 7.0, y: 5.2, yaw_deg: 180}\n    motion: {kind: still}\n";
  Run run(world, 1, 15.0, false);
  run.add_robot(1);
  const json m = run.finish();
  INFO(run.logs());
  REQUIRE_FALSE(m.empty());
  const json& per = m["coverage"]["per_intruder"];
  INFO(per.dump(2));
  CHECK(per["blue_2"]["followed"].get<double>() > 0.5);
  CHECK(per["blue"]["followed"].get<double>() < 0.1);
  CHECK(per["blue_2"]["detected"].get<double>() > 0.5);
  // the follow distance is measured to the body followed: about the standoff, not 4+ m to "blue"
  CHECK(m["follow"]["1"]["by_target"].contains("blue_2"));
  CHECK(m["follow"]["1"]["mean_gap_m"].get<double>() < 3.0);
}

TEST_CASE("a robot driven into a wall for 20 s shows in stuck", "[monitor][integration]") {
  // robot 1 faces the west wall 1.5 m away and is driven forward without pause by the responder
  Run run(open_field("", "  - {id: 1, start: {x: 1.5, y: 3.0, yaw_deg: 180}}\n"), 1, 25.0, false);
  run.add_responder(4.0, 4.0);
  const json m = run.finish();
  INFO(run.logs());
  REQUIRE_FALSE(m.empty());
  CHECK(m["stuck"]["wedged_robots"] == 1);
  CHECK(m["stuck"]["robots"]["1"]["wedged_s"].get<double>() >= 15.0);
  CHECK(m["collisions"]["contact_s"]["robot_wall"].get<double>() >= 15.0);
  CHECK(m["collisions"]["robot_wall"].get<int>() >= 1);
}

TEST_CASE("a restarted sim is a new segment of the same run, nothing dropped or merged silently",
          "[monitor][integration]") {
  // realtime, one responder robot: the first sim runs ~4 s, is stopped by a signal, a second one starts
  isolate_dds();
  const std::string scenario = open_field();
  auto sim1 = std::make_unique<SimProcess>(scenario, std::vector<std::string>{"--wait-truth-readers", "1"});
  const std::string out = sim1->dir() + "/run";
  ChildProcess monitor({bin_path("picket-monitor"), "--scenario", sim1->dir() + "/scenario.yaml", "--out", out,
                        "--no-plots", "--idle-timeout", "20"},
                       sim1->dir() + "/monitor.log");
  auto frames_so_far = [&out] {
    const json st = read_json(out + "/status.json");
    return st.value("frames", 0);
  };
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline && frames_so_far() < 40) std::this_thread::sleep_for(100ms);
  INFO("monitor:\n" << read_file(sim1->dir() + "/monitor.log") << "\nsim 1:\n" << sim1->log());
  REQUIRE(frames_so_far() >= 40);
  sim1->process().signal(SIGTERM);
  REQUIRE(sim1->process().wait(20s).has_value());
  std::this_thread::sleep_for(2500ms);  // the old sim's participant is gone and silent: a restart, not a stranger
  REQUIRE(monitor.running());           // a sim stopped by a signal does not end the run
  SimProcess sim2(scenario, {"--wait-truth-readers", "1", "--duration", "3"});
  const auto st = monitor.wait(120s);
  INFO("sim 2:\n" << sim2.log());
  REQUIRE(st.has_value());
  CHECK(*st == 0);
  const json m = read_json(out + "/metrics.json");
  REQUIRE_FALSE(m.empty());
  REQUIRE(m["segments"].size() == 2);
  const double second_start = m["segments"][1]["start_s"].get<double>();
  CHECK(second_start >= 40 * 0.064 - 1e-6);  // after everything of the first sim
  CHECK(m["segments"][1]["first_frame"].get<int>() >= 40);
  // the second sim's 3 s of frames are counted (none dropped as "older" than the first sim's)
  CHECK(m["frames"].get<int>() >= 40 + static_cast<int>(2.5 / 0.064));
  CHECK(m["sim_time_s"]["last_s"].get<double>() == Approx(second_start + 3.0).margin(0.2));
  CHECK(m["truth_refused"] == 0);
  CHECK(read_file(out + "/report.md").find("simulator restarted") != std::string::npos);
}

TEST_CASE("truth from a stranger on the sim's topic is refused and counted, the run's numbers untouched",
          "[monitor][integration]") {
  Run run(open_field(), 1, 60.0, false);
  run.add_robot(1);
  // a second participant on the fleet's tag publishes "truth": a far-future frame with a robot in contact
  picket::wire::Participant stranger;
  picket::wire::Writer<picket_msg_WorldTruth> forged(stranger, std::string(picket::wire::kSimTruthTopic),
                                                     picket::wire::Profile::kTruth);
  const std::string scenario = "monitor_test";
  std::vector<std::string> names{"robot_1", "wall_n"};
  std::vector<picket_msg_ContactTruth> contacts(1);
  contacts[0].a = picket::wire::borrow(names[0]);
  contacts[0].b = picket::wire::borrow(names[1]);
  // wait until the monitor believes the real sim (it has frames), then forge for 2 s
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < deadline) {
    const json st = read_json(run.out + "/status.json");
    if (st.value("frames", 0) > 20) break;
    std::this_thread::sleep_for(100ms);
  }
  // the monitor's truth reader (discovery under a loaded CI machine has taken longer than 10 s)
  REQUIRE(forged.wait_for_readers(1, std::chrono::seconds(60)));
  int sent = 0;
  for (int i = 0; i < 100; ++i, ++sent) {
    picket_msg_WorldTruth t{};
    t.frame = (1ull << 62) + static_cast<std::uint64_t>(i);
    t.sim_time_ns = static_cast<std::int64_t>(1e12);
    t.scenario = picket::wire::borrow(scenario);
    t.contacts = picket::wire::borrow_seq(contacts);
    forged.write(t);
    std::this_thread::sleep_for(20ms);
  }
  const json m = run.finish();
  INFO(run.logs());
  REQUIRE_FALSE(m.empty());
  CHECK(m["truth_refused"].get<int>() > 0);
  CHECK(m["truth_refused"].get<int>() <= sent);
  CHECK(m["segments"].size() == 1);
  CHECK(m["collisions"]["total"] == 0);                      // the forged contact is not counted
  CHECK(m["sim_time_s"]["last_s"].get<double>() < 61.0);     // nor its far-future time
  CHECK(read_file(run.out + "/report.md").find("truth refused") != std::string::npos);
}
