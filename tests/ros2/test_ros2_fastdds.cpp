// checked by code we did not write: a real picket-sim, picket-ros2-bridge --drive 1, and a Fast DDS
// participant (picket-ros2-fastdds-peer, the shipped loopback profile) that receives the bridge's colour
// and depth images and a sonar Range and drives robot 1 through cmd_vel; the robot moves in the sim's truth.
// And a late-joining ROS-side reader (tf2's static listener QoS) still gets /tf_static, the scenario's camera
// mount in it. And `picket up --ros2` / `picket down` start and stop the bridge with a fleet.
#include <catch2/catch.hpp>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "picket/ros2/types.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "process.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

constexpr const char* kWorld = R"(
name: ros2_test
arena: {size: [12, 8]}
camera: {mount_height_m: 0.41}
robots:
  - {id: 1, start: {x: 3.0, y: 4.0, yaw_deg: 0}}
intruders:
  - {name: blue, color: [20, 40, 230], start: {x: 9.0, y: 6.5, yaw_deg: 90}, motion: {kind: still}}
)";

// "key value key value ..." after "summary"
std::map<std::string, std::string> parse_summary(const std::string& out) {
  std::map<std::string, std::string> kv;
  const auto at = out.find("summary ");
  if (at == std::string::npos) return kv;
  std::istringstream in(out.substr(at + 8, out.find('\n', at) - at - 8));
  std::string k, v;
  while (in >> k >> v) kv[k] = v;
  return kv;
}

// a ROS domain of this test's own, never the fleet's (parallel runs pick different ones)
int ros_domain_for_test() {
  const int fleet = static_cast<int>(picket::wire::domain_from_env());
  int d = 100 + static_cast<int>(::getpid() % 100);
  if (d == fleet) ++d;
  return d;
}

}  // namespace

TEST_CASE("a Fast DDS participant receives the bridge's images and ranges and drives a robot through cmd_vel",
          "[ros2][integration]") {
  isolate_dds();
  const int ros_domain = ros_domain_for_test();
  SimProcess sim(kWorld, {"--duration", "60"});
  picket::wire::Participant participant;
  Observer obs(participant);
  REQUIRE(obs.wait_matched(20s));
  const std::string dir = sim.dir();
  ChildProcess bridge({bin_path("picket-ros2-bridge"), "--ros-domain", std::to_string(ros_domain), "--drive", "1",
                       "--scenario", dir + "/scenario.yaml"},
                      dir + "/bridge.log");
  auto spawned = obs.wait_event(picket_msg_EVENT_SPAWNED, 1, 20s);
  REQUIRE(spawned);
  const auto before = obs.wait_truth_time(spawned->sim_time_s + 0.3, 10s);
  REQUIRE(before);
  REQUIRE(before->bodies.count("robot_1") == 1);
  const auto start = before->bodies.at("robot_1");

  // forward at 0.2 m/s for 6 s of wall time, as a ROS teleop node would
  const std::string out_path = dir + "/peer.out";
  ChildProcess peer({bin_path("picket-ros2-fastdds-peer"), PICKET_FASTDDS_PROFILE, std::to_string(ros_domain), "1",
                     "6", "0.2", "0.0"},
                    out_path);
  const auto status = peer.wait(30s);
  const std::string out = read_file(out_path);
  INFO("peer output:\n" << out << "\nbridge log:\n" << read_file(dir + "/bridge.log"));
  REQUIRE(status);
  CHECK(*status == 0);
  const auto kv = parse_summary(out);
  REQUIRE(!kv.empty());
  // the colour image: rgb8, width * height * 3 bytes, step 3 * width
  REQUIRE(std::stoul(kv.at("images")) > 0);
  const unsigned long w = std::stoul(kv.at("width"));
  const unsigned long h = std::stoul(kv.at("height"));
  CHECK(w > 0);
  CHECK(h > 0);
  CHECK(kv.at("encoding") == "rgb8");
  CHECK(std::stoul(kv.at("image_bytes")) == w * h * 3);
  CHECK(std::stoul(kv.at("step")) == w * 3);
  // the depth image: 16UC1, two bytes a pixel
  CHECK(std::stoul(kv.at("depth")) > 0);
  CHECK(kv.at("depth_encoding") == "16UC1");
  CHECK(std::stoul(kv.at("depth_bytes")) == w * h * 2);
  // a sonar: robot 1's so3, REP 117 ranges within the sonar's reach (or +inf: nothing there)
  CHECK(std::stoul(kv.at("ranges")) > 0);
  CHECK(kv.at("frame") == "robot_1/so3");
  const double range = std::stod(kv.at("range"));
  const double max_range = std::stod(kv.at("max_range"));
  CHECK(max_range > 0.0);
  CHECK((std::isinf(range) || (range > 0.0 && range <= max_range)));

  // the robot moved forward (+x at yaw 0) in the sim's truth, driven only through cmd_vel
  const auto after = obs.wait_truth_time(0.0, 5s);
  REQUIRE(after);
  obs.poll();
  const auto& last = obs.truths().back().bodies.at("robot_1");
  const double moved = std::hypot(last[0] - start[0], last[1] - start[1]);
  INFO("robot_1 from (" << start[0] << ", " << start[1] << ") to (" << last[0] << ", " << last[1] << ")");
  CHECK(moved > 0.3);
  CHECK(last[0] - start[0] > 0.3);

  // /tf_static, read long after it was written (transient-local, as tf2's static listener asks): robot 1's
  // eight sonars and its camera chain, the camera at the scenario's mount height
  {
    const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(ros_domain),
                                                  "file://" PICKET_ROS2_CONFIG_PATH);
    REQUIRE(domain > 0);
    const dds_entity_t ros = dds_create_participant(static_cast<dds_domainid_t>(ros_domain), nullptr, nullptr);
    REQUIRE(ros > 0);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    const dds_entity_t topic = dds_create_topic(
        ros, picket::wire::TypeSupport<picket::ros2::TFMessage>::descriptor(), "rt/tf_static", q, nullptr);
    REQUIRE(topic > 0);
    const dds_entity_t reader = dds_create_reader(ros, topic, q, nullptr);
    dds_delete_qos(q);
    REQUIRE(reader > 0);
    std::map<std::string, std::pair<std::string, double>> got;  // child -> parent, z
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (got.empty() && std::chrono::steady_clock::now() < deadline) {
      void* ptr = nullptr;
      dds_sample_info_t info;
      if (dds_take(reader, &ptr, &info, 1, 1) == 1) {
        if (info.valid_data) {
          for (const auto& t : picket::wire::view(static_cast<const picket::ros2::TFMessage*>(ptr)->transforms)) {
            got[std::string(t.child_frame_id)] = {std::string(t.header.frame_id), t.transform.translation.z};
          }
        }
        (void)dds_return_loan(reader, &ptr, 1);
      } else {
        std::this_thread::sleep_for(20ms);
      }
    }
    CHECK(got.size() == 10);
    CHECK(got["robot_1/so0"].first == "robot_1/base_link");
    CHECK(got["robot_1/so7"].first == "robot_1/base_link");
    CHECK(got["robot_1/camera_link"].first == "robot_1/base_link");
    CHECK(got["robot_1/camera_link"].second == Approx(0.41));
    CHECK(got["robot_1/camera_optical_frame"].first == "robot_1/camera_link");
    (void)dds_delete(ros);
    (void)dds_delete(domain);
  }

  // the bridge stops cleanly on SIGTERM and says what it bridged and refused
  bridge.signal(SIGTERM);
  const auto bridge_status = bridge.wait(10s);
  REQUIRE(bridge_status);
  CHECK(*bridge_status == 0);
  const std::string log = read_file(dir + "/bridge.log");
  CHECK_THAT(log, Catch::Contains("final: cmd_vel for robot 1: accepted"));
}

TEST_CASE("the bridge refuses the fleet's own DDS domain as its ROS domain", "[ros2][integration]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-ros2-test");
  const int fleet = static_cast<int>(picket::wire::domain_from_env());
  ChildProcess bridge({bin_path("picket-ros2-bridge"), "--ros-domain", std::to_string(fleet)}, dir + "/bridge.log");
  const auto status = bridge.wait(10s);
  REQUIRE(status);
  CHECK(*status == 2);
  CHECK_THAT(read_file(dir + "/bridge.log"), Catch::Contains("the fleet's own DDS domain"));
}

namespace {
// `scripts/picket ARGS...` with runs under `runs_dir` and ROS_DOMAIN_ID set; exit status and output
std::pair<int, std::string> picket_cli(const std::string& runs_dir, int ros_domain, std::vector<std::string> args) {
  const std::string out = runs_dir + "/cli.out";
  std::vector<std::string> argv{"/usr/bin/env", "PICKET_RUNS_DIR=" + runs_dir,
                                "PICKET_BUILD_DIR=" + std::string(PICKET_BINARY_DIR),
                                "ROS_DOMAIN_ID=" + std::to_string(ros_domain), "bash",
                                std::string(PICKET_SOURCE_DIR) + "/scripts/picket"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, out);
  const auto st = p.wait(180s);
  return {st.value_or(-1), read_file(out)};
}
}  // namespace

TEST_CASE("picket up --ros2 starts the bridge beside the fleet, a ROS reader hears it, picket down stops it",
          "[ros2][integration]") {
  isolate_dds();
  const std::string runs = make_temp_dir("picket-ros2-cli");
  const std::string world = runs + "/ros2_cli.yaml";
  {
    std::ofstream(world) << kWorld;
  }
  const int fleet = static_cast<int>(picket::wire::domain_from_env());
  // the fleet's own domain is refused before anything starts, naming the variable to move
  {
    auto [st, out] = picket_cli(runs, fleet, {"up", "--scenario", world, "--robots", "1", "--duration", "0", "--ros2",
                                              "--no-video"});
    CHECK(st != 0);
    CHECK_THAT(out, Catch::Contains("is the fleet's own DDS domain"));
  }
  const int ros_domain = ros_domain_for_test();
  struct Down {
    std::string runs;
    int domain;
    ~Down() {
      try {
        picket_cli(runs, domain, {"down", "--force"});
      } catch (...) {
      }
    }
  } down{runs, ros_domain};
  {
    auto [st, out] = picket_cli(runs, ros_domain, {"up", "--scenario", world, "--robots", "1", "--duration", "0",
                                                   "--ros2", "--no-video"});
    REQUIRE(st == 0);
    CHECK_THAT(out, Catch::Contains("ROS 2 bridge in ROS_DOMAIN_ID " + std::to_string(ros_domain)));
  }
  {
    auto [st, out] = picket_cli(runs, ros_domain, {"status"});
    CHECK(st == 0);
    CHECK_THAT(out, Catch::Contains("ros2"));
  }
  // a ROS default subscriber (reliable, volatile) in that domain gets robot 1's front-left sonar
  {
    const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(ros_domain),
                                                  "file://" PICKET_ROS2_CONFIG_PATH);
    REQUIRE(domain > 0);
    const dds_entity_t ros = dds_create_participant(static_cast<dds_domainid_t>(ros_domain), nullptr, nullptr);
    REQUIRE(ros > 0);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    const dds_entity_t topic = dds_create_topic(ros, picket::wire::TypeSupport<picket::ros2::Range>::descriptor(),
                                                "rt/robot_1/sonar/so0", q, nullptr);
    REQUIRE(topic > 0);
    const dds_entity_t reader = dds_create_reader(ros, topic, q, nullptr);
    dds_delete_qos(q);
    REQUIRE(reader > 0);
    std::string frame;
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (frame.empty() && std::chrono::steady_clock::now() < deadline) {
      void* ptr = nullptr;
      dds_sample_info_t info;
      if (dds_take(reader, &ptr, &info, 1, 1) == 1) {
        if (info.valid_data) frame = static_cast<const picket::ros2::Range*>(ptr)->header.frame_id;
        (void)dds_return_loan(reader, &ptr, 1);
      } else {
        std::this_thread::sleep_for(20ms);
      }
    }
    CHECK(frame == "robot_1/so0");
    (void)dds_delete(ros);
    (void)dds_delete(domain);
  }
  {
    auto [st, out] = picket_cli(runs, ros_domain, {"down"});
    CHECK(st == 0);
  }
  // picket down stopped the bridge with the fleet: its final summary line is in its log
  std::string log;
  for (const auto& e : std::filesystem::directory_iterator(runs)) {
    if (std::filesystem::exists(e.path() / "logs" / "ros2.log")) log = read_file((e.path() / "logs" / "ros2.log").string());
  }
  CHECK_THAT(log, Catch::Contains("final: robots 1"));
}
