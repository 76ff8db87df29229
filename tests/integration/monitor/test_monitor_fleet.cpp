// The monitor at fleet size: a real picket-sim in lockstep with 64 robots and a real picket-monitor with its
// video on; the 64 robots are played by this test process (one participant: 64 presences, 64 wheel writers
// answering every sonar frame, 64 claim writers publishing one claim per frame, as picket-robot does). Robot
// 64 skips a claim number every 10 claims (as if those claims were lost on the way). The monitor must count
// every claim of robots 1-63, exactly the skipped ones of robot 64 as missed, say so in bold in the report's
// first table, and miss no truth frame.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <sstream>
#include <thread>

#include "json_file.hpp"
#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

constexpr std::uint32_t kRobots = 64;
constexpr std::uint32_t kSkipper = 64;     // the robot whose claim numbers skip
constexpr std::uint64_t kSkipEvery = 10;   // one number skipped after every 10 claims
constexpr double kDuration_s = 8.0;        // 125 frames of 64 ms

// 64 robots on a grid 2.5 m apart (sonar only: the camera costs the sim, not the monitor, and the
// monitor reads no cameras of a fleet too large for its strip), two still intruders at the edge
std::string fleet_world() {
  std::ostringstream o;
  o << "name: monitor_fleet_64\narena: {size: [24.0, 24.0]}\ncamera: {enabled: false}\nrobots:\n";
  for (std::uint32_t i = 0; i < kRobots; ++i) {
    o << "  - {id: " << i + 1 << ", start: {x: " << 2.5 + 2.5 * (i % 8) << ", y: " << 2.5 + 2.5 * (i / 8)
      << ", yaw_deg: " << (i * 37) % 360 << "}}\n";
  }
  o << "intruders:\n"
       "  - {name: blue, color: [20, 40, 230], start: {x: 22.5, y: 12.0, yaw_deg: 0}, motion: {kind: still}}\n"
       "  - {name: green, color: [20, 210, 40], start: {x: 12.0, y: 22.5, yaw_deg: 90}, motion: {kind: still}}\n";
  return o.str();
}

// one robot played by the test: answers every sonar frame and publishes a claim for it
struct ClaimingRobot {
  ClaimingRobot(const picket::wire::Participant& p, std::uint32_t id)
      : robot(p, id, 0x7e570000ULL + id),
        claims(p, std::string(picket::wire::kFleetTelemetryTopic), picket::wire::Profile::kClaim) {}
  FakeRobot robot;
  picket::wire::Writer<picket_msg_Claim> claims;
  std::optional<std::uint64_t> answered;
  std::uint64_t seq{0};
  std::uint64_t written{0};
  std::uint64_t skipped{0};
  std::uint64_t failed{0};
};

}  // namespace

TEST_CASE("at 64 robots in lockstep with video the monitor counts every claim and exactly the missed ones",
          "[monitor][integration][fleet]") {
  isolate_dds();
  SimProcess sim(fleet_world(), {"--clock", "lockstep", "--duration", std::to_string(kDuration_s), "--wait-robots",
                                 std::to_string(kRobots), "--wait-truth-readers", "1", "--lockstep-timeout", "30"});
  const std::string out = sim.dir() + "/run";
  ChildProcess monitor({bin_path("picket-monitor"), "--scenario", sim.dir() + "/scenario.yaml", "--out", out,
                        "--no-plots", "--video", "--idle-timeout", "60"},
                       sim.dir() + "/monitor.log");
  picket::wire::Participant participant;
  std::vector<std::unique_ptr<ClaimingRobot>> robots;
  for (std::uint32_t id = 1; id <= kRobots; ++id) robots.push_back(std::make_unique<ClaimingRobot>(participant, id));
  for (auto& r : robots) r->robot.announce();
  // claims only once the monitor's claim reader is there (what a robot publishes before is not the monitor's
  // to count; the unit test covers a monitor that joined late)
  for (auto& r : robots) REQUIRE(r->claims.wait_for_readers(1, 30s));

  picket_msg_Claim c{};
  c.mode = picket_msg_MODE_NAVIGATE;
  c.target_distance_m = NAN;
  c.target_bearing_rad = NAN;
  const auto deadline = std::chrono::steady_clock::now() + 240s;
  while (monitor.running() && std::chrono::steady_clock::now() < deadline) {
    bool any = false;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      ClaimingRobot& r = *robots[i];
      const auto frame = r.robot.newest_frame();
      if (!frame || (r.answered && *frame <= *r.answered)) continue;
      any = true;
      r.answered = frame;
      r.robot.command(*frame, 0.0, 0.0);
      if (i + 1 == kSkipper && r.written > 0 && r.written % kSkipEvery == 0) {
        ++r.seq;  // this number is never published: the monitor must count it missed
        ++r.skipped;
      }
      c.robot_id = static_cast<std::uint32_t>(i + 1);
      c.session = r.robot.session();
      c.seq = r.seq++;
      c.frame = *frame;
      c.sim_time_ns = static_cast<std::int64_t>(*frame) * 64'000'000;
      if (r.claims.write(c)) ++r.written;
      else ++r.failed;
    }
    if (!any) std::this_thread::sleep_for(1ms);
  }
  const auto st = monitor.wait(120s);
  INFO("monitor:\n" << read_file(sim.dir() + "/monitor.log") << "\nsim:\n" << sim.log());
  REQUIRE(st.has_value());
  CHECK(*st == 0);
  const json m = read_json(out + "/metrics.json");
  REQUIRE_FALSE(m.empty());
  CHECK(m["partial"] == false);
  // every truth frame of the run reached the monitor
  CHECK(m["frames"].get<int>() >= static_cast<int>(kDuration_s / 0.064) - 2);
  CHECK(m["frames_missed"] == 0);
  const json& claims = m["claims"];
  std::uint64_t written = 0;
  for (const auto& r : robots) {
    written += r->written;
    CHECK(r->failed == 0);
  }
  const std::uint64_t skipped = robots[kSkipper - 1]->skipped;
  INFO("claims written " << written << ", numbers skipped by robot " << kSkipper << ": " << skipped);
  REQUIRE(skipped >= 5);
  CHECK(claims["refused"]["total"] == 0);
  // what the monitor heard of: every claim it received; none lost but the skipped numbers
  CHECK(claims["received"].get<std::uint64_t>() + skipped == claims["published"].get<std::uint64_t>());
  CHECK(claims["missed"].get<std::uint64_t>() == skipped);
  // and it heard of (nearly) all that was written: the last frames' claims may come after it stopped reading
  CHECK(claims["received"].get<std::uint64_t>() + 2 * kRobots >= written);
  for (std::uint32_t id = 1; id <= kRobots; ++id) {
    INFO("robot " << id);
    const json& r = claims["robots"][std::to_string(id)];
    REQUIRE(r.is_object());
    CHECK(r["missed"] == (id == kSkipper ? skipped : 0));
    CHECK(r["received"].get<std::uint64_t>() > 100);
  }
  // the report's first table says so in bold
  const std::string report = read_file(out + "/report.md");
  const auto table_end = report.find("\n\n", report.find("| | |\n|---|---|\n"));
  const std::string first_table = report.substr(0, table_end);
  CHECK(first_table.find("| **claims missed** | **" + std::to_string(skipped) + " of " +
                         std::to_string(claims["published"].get<std::uint64_t>())) != std::string::npos);
}
