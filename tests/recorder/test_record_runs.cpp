// picket-record on real runs (real sim, real robots, real DDS on loopback): a recorded lockstep run and
// its replay (picket-monitor --replay) give the same metrics; the file is read, every message decoded, by
// an MCAP reader we did not write (@mcap/core, vendored, run by node); a recorder killed with SIGKILL
// leaves a file readable up to its last complete chunk
#include <signal.h>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "json_file.hpp"
#include "picket/recorder/mcap_reader.hpp"
#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string two_robots() {
  return "name: record_test\nduration_s: 60\narena:\n  size: [16, 12]\nrobots:\n"
         "  - {id: 1, start: {x: 3.0, y: 6.0, yaw_deg: 0}}\n  - {id: 2, start: {x: 3.0, y: 3.0, yaw_deg: 20}}\n"
         "intruders:\n  - name: blue\n    color: [20, 40, 230]\n    start: {x: 9.0, y: 6.0, yaw_deg: 180}\n"
         "    motion: {kind: waypoints, speed_m_s: 0.3, loop: true, waypoints: [[9, 6], [12, 9], [9, 9]]}\n";
}

// Runs `cmd` through /bin/sh with its output in `log`; the exit status.
int shell(const std::string& cmd, const std::string& log) {
  ChildProcess p({"/bin/sh", "-c", cmd}, log);
  const auto st = p.wait(300s);  // two decoders over every message: minutes on a loaded machine
  return st ? *st : -1;
}

// what the upstream reader said about `file` (mcap_check.cjs's JSON); fails the test when the reader
// cannot be installed or loaded: never a skip
json upstream_check(const std::string& dir, const std::string& file, bool ros2 = false) {
  const std::string src = PICKET_SOURCE_DIR;
  const std::string mods = dir + "/npm";
  INFO(read_file(dir + "/npm-install.log"));
  REQUIRE(shell("'" + src + "/tests/third_party/npm/install_offline.sh' '" + mods + "'", dir + "/npm-install.log") == 0);
  const std::string out = dir + "/upstream.json";
  std::string ros2_idl;
  if (ros2) {
    // the ROS 2 types' IDL in dependency order, without the preprocessor lines (the omgidl parser has none)
    ros2_idl = dir + "/ros2.idl";
    std::ofstream idl(ros2_idl);
    for (const char* f :
         {"builtin_interfaces", "std_msgs", "geometry_msgs", "sensor_msgs", "nav_msgs", "tf2_msgs", "rosgraph_msgs"}) {
      std::istringstream in(read_file(src + "/idl/ros2/" + f + ".idl"));
      for (std::string line; std::getline(in, line);) {
        if (!line.starts_with("#")) idl << line << "\n";
      }
    }
    REQUIRE(idl.good());
    ros2_idl = "--ros2-idl '" + ros2_idl + "' ";
  }
  const int st = shell("node '" + src + "/tests/recorder/mcap_check.cjs' " + ros2_idl + "'" + mods + "/node_modules' '" + file + "' > '" +
                           out + "'",
                       dir + "/upstream.log");
  INFO("node: " << read_file(dir + "/upstream.log") << read_file(out));
  CHECK(st == 0);
  const json j = read_json(out);
  REQUIRE_FALSE(j.empty());
  return j;
}

}  // namespace

TEST_CASE("a recorded lockstep run replays to the same metrics and an upstream MCAP reader decodes all of it",
          "[record][integration]") {
  isolate_dds();
  SimProcess sim(two_robots(), {"--clock", "lockstep", "--duration", "12", "--wait-robots", "2",
                                "--wait-truth-readers", "2", "--lockstep-timeout", "30"});
  const std::string dir = sim.dir();
  const std::string mcap = dir + "/run.mcap";
  ChildProcess recorder(
      {bin_path("picket-record"), "--out", mcap, "--robots", "1,2", "--ros2", "--meta", "scenario=record_test",
       "--scenario", dir + "/scenario.yaml"},
      dir + "/record.log");
  ChildProcess monitor({bin_path("picket-monitor"), "--scenario", dir + "/scenario.yaml", "--out", dir + "/live",
                        "--no-plots", "--idle-timeout", "60"},
                       dir + "/monitor.log");
  ChildProcess r1({bin_path("picket-robot"), "--id", "1"}, dir + "/robot-1.log");
  ChildProcess r2({bin_path("picket-robot"), "--id", "2"}, dir + "/robot-2.log");
  INFO("monitor:\n" << read_file(dir + "/monitor.log") << "\nrecorder:\n" << read_file(dir + "/record.log")
                    << "\nsim:\n" << sim.log());
  // an intruder override (as picket-teleop sends): a topic the recorder finds by discovery alone
  picket::wire::Participant participant;
  picket::wire::Writer<picket_msg_IntruderOverride> override_writer(participant, "intruder/blue/wheels",
                                                                    picket::wire::Profile::kOverride);
  CHECK(override_writer.wait_for_readers(2, 20s));  // the sim and the recorder
  std::string blue = "blue";
  for (int i = 0; i < 3; ++i) {
    picket_msg_IntruderOverride o{};
    picket::wire::assign(o.name, blue);
    o.active = false;  // hands it back to its script: the run is unchanged
    CHECK(override_writer.write(o));
    std::this_thread::sleep_for(50ms);
  }
  const auto mst = monitor.wait(300s);
  REQUIRE(mst.has_value());
  CHECK(*mst == 0);
  r1.signal(SIGTERM);
  r2.signal(SIGTERM);
  recorder.signal(SIGTERM);
  const auto rst = recorder.wait(60s);
  REQUIRE(rst.has_value());
  CHECK(*rst == 0);
  // a closed file, rosbag2's metadata.yaml beside it
  const std::string yaml = read_file(dir + "/metadata.yaml");
  CHECK(yaml.find("storage_identifier: mcap") != std::string::npos);
  CHECK(yaml.find("name: /sim/truth") != std::string::npos);

  // our reader: complete, every CRC checked, every picket topic there, one channel per writer with its GUIDs
  std::map<std::string, std::uint64_t> per_topic;
  const auto r = picket::recorder::read_mcap(mcap, [&](const auto& c, const auto&) { ++per_topic[c.topic]; });
  INFO(r.truncation);
  REQUIRE(r.complete);
  CHECK(r.data_crc_checked);
  CHECK(r.summary_crc_checked);
  CHECK(r.chunk_crcs_checked == r.chunks);
  for (const char* t : {"sim/truth", "sim/events", "fleet/robots", "fleet/claims", "fleet/telemetry", "robot/1/sonar",
                        "robot/1/rgbd", "robot/1/wheels", "robot/2/sonar", "robot/2/rgbd", "robot/2/wheels", "intruder/blue/wheels"}) {
    CHECK(per_topic[t] > 0);
  }
  for (const auto& [id, c] : r.channels) {
    CHECK(c.message_encoding == "cdr");
    if (c.topic.starts_with("/")) {  // --ros2: converted from a picket channel
      CHECK(r.schemas.at(c.schema_id).encoding == "ros2msg");
      CHECK(c.metadata.contains("converted_from"));
      continue;
    }
    CHECK(r.schemas.at(c.schema_id).encoding == "omgidl");
    CHECK(c.metadata.at("dds_writer_guid").size() == 32);
  }
  // the ROS-typed channels: one message per picket sample they come from (one Range per transducer)
  for (int id : {1, 2}) {
    const std::string n = std::to_string(id);
    CHECK(per_topic["/robot_" + n + "/camera/image_raw"] == per_topic["robot/" + n + "/rgbd"]);
    CHECK(per_topic["/robot_" + n + "/camera/camera_info"] == per_topic["robot/" + n + "/rgbd"]);
    CHECK(per_topic["/robot_" + n + "/camera/depth/image_raw"] == per_topic["robot/" + n + "/rgbd"]);
    CHECK(per_topic["/robot_" + n + "/camera/depth/camera_info"] == per_topic["robot/" + n + "/rgbd"]);
    CHECK(per_topic["/robot_" + n + "/odom"] == per_topic["sim/truth"]);
    for (int k = 0; k < 8; ++k) {
      CHECK(per_topic["/robot_" + n + "/sonar/so" + std::to_string(k)] == per_topic["robot/" + n + "/sonar"]);
    }
  }
  CHECK(per_topic["/tf"] == per_topic["sim/truth"]);
  CHECK(per_topic["/clock"] == per_topic["sim/truth"]);
  // one latched static message per robot first seen (both are in the first truth frame: one)
  CHECK(per_topic["/tf_static"] >= 1);
  CHECK(per_topic["/tf_static"] <= 2);
  // the scenario's text is in the file
  const auto meta = std::find(r.metadata_names.begin(), r.metadata_names.end(), "picket_scenario");
  REQUIRE(meta != r.metadata_names.end());
  CHECK(r.metadata[static_cast<std::size_t>(meta - r.metadata_names.begin())].at("yaml") == read_file(dir + "/scenario.yaml"));
  CHECK(yaml.find("name: /robot_1/camera/image_raw\n        type: sensor_msgs/msg/Image") != std::string::npos);

  // the replay, with the scenario stored in the file (no --scenario): the same numbers as the live monitor
  ChildProcess replay({bin_path("picket-monitor"), "--out", dir + "/replay", "--replay", mcap, "--no-plots"},
                      dir + "/replay.log");
  INFO("replay:\n" << read_file(dir + "/replay.log"));
  const auto pst = replay.wait(120s);
  REQUIRE(pst.has_value());
  CHECK(*pst == 0);
  const json live = read_json(dir + "/live/metrics.json");
  const json again = read_json(dir + "/replay/metrics.json");
  REQUIRE_FALSE(live.empty());
  REQUIRE_FALSE(again.empty());
  CHECK(live["frames"].get<int>() > 150);
  CHECK(again["frames"] == live["frames"]);
  CHECK(again["collisions"] == live["collisions"]);
  CHECK(again["coverage"] == live["coverage"]);
  CHECK(again["claims"] == live["claims"]);
  CHECK(again["claims"]["received"].get<int>() > 300);
  // every lockstep frame made it into the file: truth, and each robot's sensors
  CHECK(per_topic["sim/truth"] == live["frames"].get<std::uint64_t>());
  CHECK(per_topic["robot/1/rgbd"] == per_topic["sim/truth"]);

  // code we did not write: every message read (stream and index) and decoded by its embedded schema
  const json up = upstream_check(dir, mcap, true);
  CHECK(up["ok"] == true);
  CHECK(up["messages"] == r.messages);
  CHECK(up["messages_indexed"] == r.messages);
  CHECK(up["decoded"] == r.messages);
  CHECK(up["topics"]["sim/truth"]["messages"] == per_topic["sim/truth"]);
  // what the decoder read is what the sim sent: the first truth frame is frame 0 of scenario record_test
  CHECK(up["topics"]["sim/truth"]["sample"]["scenario"] == "record_test");
  CHECK(up["topics"]["robot/1/rgbd"]["sample"]["color.length"].get<int>() > 0);
  // every ROS-typed message decoded by its ros2msg schema text (Foxglove's rosmsg parser and ROS 2 CDR
  // reader), and again by the omgidl decoder against the ROS 2 IDL, with the same result
  std::uint64_t ros_typed = 0;
  for (const auto& [topic, n] : per_topic) ros_typed += topic.starts_with("/") ? n : 0;
  CHECK(ros_typed > 0);
  CHECK(up["decoded_ros2_by_schema"] == ros_typed);
  CHECK(up["decoded_ros2_by_idl"] == ros_typed);
  CHECK(up["topics"]["/robot_1/camera/image_raw"]["sample"]["encoding"] == "rgb8");
  CHECK(up["topics"]["/robot_1/camera/image_raw"]["sample"]["header.frame_id"] == "robot_1/camera_optical_frame");
  CHECK(up["topics"]["/robot_1/camera/image_raw"]["sample"]["data.length"] ==
        up["topics"]["robot/1/rgbd"]["sample"]["color.length"]);
  CHECK(up["topics"]["/robot_2/odom"]["sample"]["child_frame_id"] == "robot_2/base_link");
  CHECK(up["topics"]["/tf"]["sample"]["transforms.length"].get<int>() >= 3);  // 2 robots and blue
  CHECK(up["topics"]["/robot_1/camera/depth/image_raw"]["sample"]["encoding"] == "16UC1");
  CHECK(up["topics"]["/robot_1/camera/depth/image_raw"]["sample"]["data.length"].get<int>() * 3 ==
        up["topics"]["/robot_1/camera/image_raw"]["sample"]["data.length"].get<int>() * 2);
  CHECK(up["topics"]["/robot_1/camera/camera_info"]["sample"]["distortion_model"] == "plumb_bob");
  CHECK(up["topics"]["/robot_1/camera/camera_info"]["sample"]["k.length"] == 9);
  CHECK(up["topics"]["/clock"]["messages"] == per_topic["sim/truth"]);
  // 10 static transforms per robot (8 sonars, camera_link, its optical frame)
  CHECK(up["topics"]["/tf_static"]["sample"]["transforms.length"].get<int>() >= 10);
  CHECK(up["topics"]["/tf_static"]["sample"]["transforms.length"].get<int>() % 10 == 0);
}

TEST_CASE("a recorder whose disk fills up stops with the reason and leaves a readable file", "[record][integration]") {
  isolate_dds();
  SimProcess sim(two_robots(), {"--clock", "lockstep", "--duration", "120", "--wait-robots", "1",
                                "--wait-truth-readers", "1", "--lockstep-timeout", "30"});
  const std::string dir = sim.dir();
  const std::string mcap = dir + "/run.mcap";
  // the file may not grow past 400 kB (ulimit -f, in kB): the write that would is refused as a full disk's is
  ChildProcess recorder({"/bin/bash", "-c", "ulimit -f 400; exec '" + bin_path("picket-record") + "' --out '" + mcap +
                                                "' --robots 1 --flush 0.2"},
                        dir + "/record.log");
  ChildProcess robot({bin_path("picket-robot"), "--id", "1"}, dir + "/robot-1.log");
  INFO("recorder:\n" << read_file(dir + "/record.log") << "\nsim:\n" << sim.log());
  const auto st = recorder.wait(180s);
  REQUIRE(st.has_value());
  CHECK(*st == 1);
  CHECK(read_file(dir + "/record.log").find("File too large") != std::string::npos);
  CHECK(fs::file_size(mcap) <= 400 * 1024);
  std::uint64_t truth = 0;
  const auto r = picket::recorder::read_mcap(mcap, [&](const auto& c, const auto&) { truth += c.topic == "sim/truth"; });
  CHECK_FALSE(r.complete);
  CHECK(r.chunks >= 1);
  CHECK(r.chunk_crcs_checked == r.chunks);
  CHECK(truth > 5);
  CHECK_FALSE(fs::exists(dir + "/metadata.yaml"));
}

TEST_CASE("a recorder killed with SIGKILL leaves a file readable up to its last complete chunk", "[record][integration]") {
  isolate_dds();
  SimProcess sim(two_robots(), {"--clock", "lockstep", "--duration", "120", "--wait-robots", "1",
                                "--wait-truth-readers", "1", "--lockstep-timeout", "30"});
  const std::string dir = sim.dir();
  const std::string mcap = dir + "/run.mcap";
  ChildProcess recorder({bin_path("picket-record"), "--out", mcap, "--robots", "1", "--flush", "0.2"},
                        dir + "/record.log");
  ChildProcess robot({bin_path("picket-robot"), "--id", "1"}, dir + "/robot-1.log");
  INFO("recorder:\n" << read_file(dir + "/record.log") << "\nsim:\n" << sim.log());
  // a few seconds of recording: chunks on disk
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < deadline && (!fs::exists(mcap) || fs::file_size(mcap) < 200000)) {
    std::this_thread::sleep_for(100ms);
  }
  REQUIRE(fs::exists(mcap));
  REQUIRE(fs::file_size(mcap) >= 200000);
  recorder.signal(SIGKILL);
  REQUIRE(recorder.wait(10s).has_value());
  std::uint64_t truth = 0;
  const auto r = picket::recorder::read_mcap(mcap, [&](const auto& c, const auto&) { truth += c.topic == "sim/truth"; });
  CHECK_FALSE(r.complete);
  CHECK(r.truncation.find("Data End") != std::string::npos);
  CHECK(r.chunks >= 1);
  CHECK(r.chunk_crcs_checked == r.chunks);
  CHECK(truth > 10);
  // and the monitor replays what is there
  ChildProcess replay({bin_path("picket-monitor"), "--scenario", dir + "/scenario.yaml", "--out", dir + "/replay",
                       "--replay", mcap, "--no-plots"},
                      dir + "/replay.log");
  INFO("replay:\n" << read_file(dir + "/replay.log"));
  const auto pst = replay.wait(60s);
  REQUIRE(pst.has_value());
  CHECK(*pst == 0);
  CHECK(read_json(dir + "/replay/metrics.json")["frames"].get<std::uint64_t>() == truth);
  // recorded without --scenario: a replay without one says so and fails
  ChildProcess bare({bin_path("picket-monitor"), "--out", dir + "/bare", "--replay", mcap, "--no-plots"},
                    dir + "/bare.log");
  const auto bst = bare.wait(60s);
  REQUIRE(bst.has_value());
  CHECK(*bst != 0);
  CHECK(read_file(dir + "/bare.log").find("carries no scenario") != std::string::npos);
}

namespace {

// runs `scripts/picket ARGS...` with runs under `runs_dir`; exit status and output
std::pair<int, std::string> picket_cli(const std::string& runs_dir, std::vector<std::string> args) {
  const std::string out = runs_dir + "/cli.out";
  std::vector<std::string> argv{"/usr/bin/env", "PICKET_RUNS_DIR=" + runs_dir,
                                "PICKET_BUILD_DIR=" + std::string(PICKET_BINARY_DIR), "bash",
                                std::string(PICKET_SOURCE_DIR) + "/scripts/picket"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, out);
  const auto st = p.wait(180s);
  return {st.value_or(-1), read_file(out)};
}

struct FleetDown {
  std::string runs_dir;
  ~FleetDown() {
    try {
      picket_cli(runs_dir, {"down", "--force"});
    } catch (...) {
    }
  }
};

std::uint64_t truth_in(const std::string& file, bool& complete) {
  std::uint64_t n = 0;
  const auto r = picket::recorder::read_mcap(file, [&](const auto& c, const auto&) { n += c.topic == "sim/truth"; });
  complete = r.complete && r.data_crc_checked && r.summary_crc_checked;
  return n;
}

}  // namespace

TEST_CASE("picket up --record and picket record write run.mcap, and picket down closes it", "[record][integration]") {
  const std::string runs = make_temp_dir("picket-record-cli");
  FleetDown guard{runs};
  const std::string scenario = std::string(PICKET_SOURCE_DIR) + "/scenarios/open_field.yaml";
  {
    auto [st, out] = picket_cli(runs, {"up", "--scenario", scenario, "--robots", "1", "--duration", "0", "--record",
                                       "--no-video"});
    INFO(out);
    REQUIRE(st == 0);
    CHECK(out.find("recording ") != std::string::npos);
  }
  const std::string run = fs::canonical(runs + "/current").string();
  {
    // one recorder per fleet
    auto [st, out] = picket_cli(runs, {"record"});
    INFO(out);
    CHECK(st == 1);
    CHECK(out.find("already being recorded") != std::string::npos);
  }
  std::this_thread::sleep_for(3s);
  {
    auto [st, out] = picket_cli(runs, {"down"});
    INFO(out);
    CHECK(st == 0);
    CHECK(out.find("run.mcap closed (footer written") != std::string::npos);
  }
  bool complete = false;
  CHECK(truth_in(run + "/run.mcap", complete) > 10);
  CHECK(complete);
  CHECK(fs::exists(run + "/metadata.yaml"));

  // a fleet up without --record has no recording until `picket record`
  {
    auto [st, out] = picket_cli(runs, {"up", "--scenario", scenario, "--robots", "1", "--duration", "0", "--no-video"});
    INFO(out);
    REQUIRE(st == 0);
  }
  const std::string run2 = fs::canonical(runs + "/current").string();
  CHECK_FALSE(fs::exists(run2 + "/run.mcap"));
  {
    auto [st, out] = picket_cli(runs, {"record"});
    INFO(out);
    CHECK(st == 0);
    CHECK(out.find("recording the fleet to " + run2 + "/run.mcap") != std::string::npos);
  }
  std::this_thread::sleep_for(3s);
  {
    auto [st, out] = picket_cli(runs, {"down"});
    INFO(out);
    CHECK(st == 0);
    CHECK(out.find("closed (footer written") != std::string::npos);
  }
  CHECK(truth_in(run2 + "/run.mcap", complete) > 10);
  CHECK(complete);
}

TEST_CASE("a replay believes whom the live monitor believed: a stranger's truth refused, a restarted sim a new segment",
          "[record][integration]") {
  // realtime, no robots: sim 1 runs ~3 s while a stranger forges truth, is stopped by a signal, sim 2 runs 3 s
  isolate_dds();
  const std::string scenario = two_robots();
  auto sim1 = std::make_unique<SimProcess>(scenario, std::vector<std::string>{"--wait-truth-readers", "2"});
  const std::string dir = sim1->dir();
  const std::string mcap = dir + "/run.mcap";
  ChildProcess recorder({bin_path("picket-record"), "--out", mcap}, dir + "/record.log");
  ChildProcess monitor({bin_path("picket-monitor"), "--scenario", dir + "/scenario.yaml", "--out", dir + "/live",
                        "--no-plots", "--idle-timeout", "20"},
                       dir + "/monitor.log");
  INFO("monitor:\n" << read_file(dir + "/monitor.log") << "\nrecorder:\n" << read_file(dir + "/record.log")
                    << "\nsim 1:\n" << sim1->log());
  auto frames_so_far = [&] {
    const json st = read_json(dir + "/live/status.json");
    return st.value("frames", 0);
  };
  auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline && frames_so_far() < 20) std::this_thread::sleep_for(100ms);
  REQUIRE(frames_so_far() >= 20);
  {
    picket::wire::Participant stranger;
    picket::wire::Writer<picket_msg_WorldTruth> forged(stranger, std::string(picket::wire::kSimTruthTopic),
                                                       picket::wire::Profile::kTruth);
    REQUIRE(forged.wait_for_readers(2, 10s));  // the monitor and the recorder
    std::string name = "record_test";
    for (int i = 0; i < 30; ++i) {
      picket_msg_WorldTruth t{};
      t.frame = (1ULL << 62) + static_cast<std::uint64_t>(i);
      t.sim_time_ns = static_cast<std::int64_t>(1e12);
      t.scenario = picket::wire::borrow(name);
      forged.write(t);
      std::this_thread::sleep_for(20ms);
    }
    REQUIRE(forged.wait_for_acks(DDS_SECS(5)));
  }
  while (std::chrono::steady_clock::now() < deadline && frames_so_far() < 50) std::this_thread::sleep_for(100ms);
  sim1->process().signal(SIGTERM);
  REQUIRE(sim1->process().wait(20s).has_value());
  std::this_thread::sleep_for(2500ms);  // the old sim is gone and silent: a restart, not a stranger
  SimProcess sim2(scenario, {"--wait-truth-readers", "2", "--duration", "3"});
  const auto st = monitor.wait(120s);
  REQUIRE(st.has_value());
  CHECK(*st == 0);
  recorder.signal(SIGTERM);
  REQUIRE(recorder.wait(60s).has_value());

  ChildProcess replay({bin_path("picket-monitor"), "--scenario", dir + "/scenario.yaml", "--out", dir + "/replay",
                       "--replay", mcap, "--no-plots"},
                      dir + "/replay.log");
  INFO("replay:\n" << read_file(dir + "/replay.log"));
  REQUIRE(replay.wait(120s).has_value());
  const json live = read_json(dir + "/live/metrics.json");
  const json again = read_json(dir + "/replay/metrics.json");
  REQUIRE_FALSE(live.empty());
  REQUIRE_FALSE(again.empty());
  REQUIRE(live["segments"].size() == 2);
  CHECK(again["segments"].size() == 2);
  CHECK(live["truth_refused"].get<int>() > 0);
  CHECK(again["truth_refused"] == live["truth_refused"]);
  CHECK(again["frames"] == live["frames"]);
  CHECK(again["collisions"] == live["collisions"]);
  CHECK(again["sim_time_s"]["last_s"].get<double>() == Approx(live["sim_time_s"]["last_s"].get<double>()));
  CHECK(again["sim_time_s"]["last_s"].get<double>() < 100.0);  // the forged far-future time is not in it
}
