// scripts/picket and picket-monitor end to end: a fleet comes up, grows, loses a robot, is listed
// truthfully and goes down without a trace; a short run's report agrees with the truth stream
#include <signal.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <set>
#include <thread>

#include "fleet_cli.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

// runs `scripts/picket ARGS...` with runs under `runs_dir`; returns exit status and output
std::pair<int, std::string> run_cli(const std::string& runs_dir, const std::vector<std::string>& args) {
  return run_picket(runs_dir, args);
}

// waits until `pred(status.json)` holds
template <class Pred>
bool wait_status(const std::string& run, Pred pred, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    const json st = read_json(run + "/status.json");
    if (!st.empty() && pred(st)) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

}  // namespace

TEST_CASE("picket up, add, kill -9, status and down do what they say", "[fleet][integration]") {
  const std::string runs = make_temp_dir("picket-fleet-test");
  FleetGuard guard{runs};
  auto [rc, out] = run_cli(runs, {"up", "--scenario", "thesis", "--duration", "0", "--no-video"});
  INFO(out);
  REQUIRE(rc == 0);
  const std::string run = current_run(runs);
  REQUIRE(wait_status(run, [](const json& st) {
    int online = 0;
    if (!st.contains("robots") || !st["robots"].is_object()) return false;
    // compared as JSON, not read with value(): gcc 12 sees a null dereference inside json's get<bool>
    // once read_json is out of line (tests/support)
    for (const auto& [id, r] : st["robots"].items()) online += r.is_object() && r.contains("online") && r["online"] == true;
    return online == 4;
  }, 30s));
  // a second up in the same place is refused
  auto [rc2, out2] = run_cli(runs, {"up", "--scenario", "thesis"});
  CHECK(rc2 == 2);
  CHECK_THAT(out2, Catch::Contains("already up"));

  // a fifth robot joins and drives within about a second (watched on the fleet's own DDS tag)
  const json procs = read_json(run + "/procs.json");
  ::setenv("PICKET_DDS_TAG", procs["meta"]["dds_tag"].get<std::string>().c_str(), 1);
  picket::wire::Participant participant;
  Observer obs(participant);
  auto [rc3, out3] = run_cli(runs, {"add"});
  // from the moment the robot process exists (the CLI's own start-up is not the robot's)
  const auto added_at = std::chrono::steady_clock::now();
  INFO(out3);
  REQUIRE(rc3 == 0);
  CHECK_THAT(out3, Catch::Contains("robot 5 started"));
  double driving_after_s = -1.0;
  while (std::chrono::steady_clock::now() < added_at + 10s && driving_after_s < 0) {
    obs.poll();
    for (const SeenTruth& t : obs.truths()) {
      auto it = t.robots.find(5);
      if (it != t.robots.end() && it->second.frames_answered > 0 &&
          (it->second.left_rad_s != 0.0 || it->second.right_rad_s != 0.0)) {
        driving_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - added_at).count();
        break;
      }
    }
    std::this_thread::sleep_for(10ms);
  }
  INFO("robot 5 driving " << driving_after_s << " s after its process started");
  CHECK(driving_after_s > 0.0);
  CHECK(driving_after_s < 1.2);

  // kill -9 robot 2: its process is gone, its body offline, the others untouched
  auto [rc4, out4] = run_cli(runs, {"kill", "2", "--signal", "KILL"});
  REQUIRE(rc4 == 0);
  REQUIRE(wait_status(run, [](const json& st) {
    if (!st.contains("robots") || !st["robots"].is_object() || !st["robots"].contains("2")) return false;
    const json& r = st["robots"]["2"];
    return r.is_object() && r.contains("online") && r["online"].is_boolean() && !r["online"].get<bool>();
  }, 10s));
  const auto status_result = run_cli(runs, {"status"});
  const std::string status = status_result.second;
  INFO(status);
  REQUIRE(status_result.first == 0);
  auto row = [&status](const std::string& name) {
    // rows start with the name padded to its 10-character column
    const auto at = status.find("\n" + name + std::string(10 - name.size(), ' ') + " ");
    return at == std::string::npos ? std::string() : status.substr(at + 1, status.find('\n', at + 1) - at - 1);
  };
  CHECK_THAT(row("robot-2"), Catch::Contains("dead") && Catch::Contains("offline"));
  for (const char* name : {"robot-1", "robot-3", "robot-4", "robot-5"}) {
    INFO(name);
    CHECK_THAT(row(name), Catch::Contains("running") && Catch::Contains("online"));
  }
  CHECK_THAT(row("sim"), Catch::Contains("running"));
  CHECK_THAT(row("monitor"), Catch::Contains("running"));
  // errors are clear
  CHECK(run_cli(runs, {"kill", "42"}).first == 2);
  CHECK_THAT(run_cli(runs, {"kill", "42"}).second, Catch::Contains("no robot with id 42"));
  CHECK(run_cli(runs, {"add", "--pose", "1,2"}).first == 2);

  // down leaves nothing behind
  auto [rc6, out6] = run_cli(runs, {"down"});
  INFO(out6);
  CHECK(rc6 == 0);
  for (const auto& p : read_json(run + "/procs.json")["processes"]) {
    INFO(p["name"].get<std::string>());
    CHECK_FALSE(alive(p["pid"].get<int>()));
  }
  CHECK(run_cli(runs, {"status"}).first == 0);  // the run folder is still readable
}

TEST_CASE("a short lockstep run writes every report file, and its metrics agree with the truth stream",
          "[fleet][integration]") {
  const std::string runs = make_temp_dir("picket-report-test");
  FleetGuard guard{runs};
  // listen on the fleet's tag before it exists, so the check sees every truth frame the monitor sees
  isolate_dds();
  ::setenv("PICKET_TRUTH_LISTENERS", "1", 1);  // the sim waits for the monitor and for us
  picket::wire::Participant participant;
  Observer obs(participant);
  auto [rc, out] = run_cli(runs, {"up", "--scenario", "thesis", "--clock", "lockstep", "--duration", "20"});
  ::unsetenv("PICKET_TRUTH_LISTENERS");
  INFO(out);
  REQUIRE(rc == 0);
  const std::string run = current_run(runs);
  const json procs = read_json(run + "/procs.json");
  // the monitor writes a partial report.md while the run goes on and finishes its plots after the final
  // one: the run is over when it exits; keep reading the truth meanwhile
  int monitor_pid = 0;
  for (const auto& p : procs["processes"]) {
    if (p["kind"] == "monitor") monitor_pid = p["pid"].get<int>();
  }
  REQUIRE(monitor_pid > 0);
  const auto deadline = std::chrono::steady_clock::now() + 240s;
  while (std::chrono::steady_clock::now() < deadline && alive(monitor_pid)) {
    obs.poll();
    std::this_thread::sleep_for(20ms);
  }
  for (int i = 0; i < 20; ++i) obs.poll();
  struct stat sb {};
  for (const char* f : {"metrics.json", "report.md", "timeseries.json", "topdown.mp4", "trajectories.png",
                        "coverage.png", "follow_distance.png", "centering_robot_1.png"}) {
    INFO(f);
    CHECK(::stat((run + "/" + f).c_str(), &sb) == 0);
    CHECK(sb.st_size > 0);
  }
  const json m = read_json(run + "/metrics.json");
  for (const char* key : {"collisions", "coverage", "rtf", "latency_ms", "centering", "selection_agreement", "follow"}) {
    INFO(key);
    CHECK(m.contains(key));
  }
  REQUIRE(m["latency_ms"].contains("p50"));
  REQUIRE(m["latency_ms"].contains("p99"));
  const auto& truths = obs.truths();
  REQUIRE(truths.size() > 250);
  CHECK(truths.front().frame == 0);

  // collisions: contact episodes with a robot, from the truth's contact lists
  std::set<std::pair<std::string, std::string>> previous;
  int episodes = 0;
  for (const SeenTruth& t : truths) {
    std::set<std::pair<std::string, std::string>> now;
    for (const auto& [a, b] : t.contacts) {
      if (a.rfind("robot_", 0) != 0 && b.rfind("robot_", 0) != 0) continue;
      now.insert(std::minmax(a, b));
    }
    for (const auto& pr : now) episodes += previous.count(pr) == 0 ? 1 : 0;
    previous = std::move(now);
  }
  CHECK(m["collisions"]["total"].get<int>() == episodes);

  // coverage: per intruder, the fraction of truth frames some camera shows it with >= 6 pixels
  const int min_pixels = m["coverage"].value("min_visible_pixels", 6);
  double mean = 0.0;
  for (const char* name : {"blue", "green"}) {
    int seen = 0;
    for (const SeenTruth& t : truths) {
      bool any = false;
      for (const auto& [rid, intruder, px] : t.views) any = any || (intruder == name && static_cast<int>(px) >= min_pixels);
      seen += any ? 1 : 0;
    }
    const double ours = static_cast<double>(seen) / static_cast<double>(truths.size());
    INFO(name);
    CHECK(m["coverage"]["intruders"][name].get<double>() == Approx(ours).margin(0.02));
    mean += ours / 2.0;
  }
  CHECK(m["coverage"]["mean"].get<double>() == Approx(mean).margin(0.02));

  // latency: one sample per (robot, answered frame), p50 and p99
  std::vector<double> lat;
  std::set<std::pair<std::uint32_t, std::uint64_t>> counted;
  for (const SeenTruth& t : truths) {
    for (const auto& [id, r] : t.robots) {
      if (std::isnan(r.last_latency_ms) || !counted.insert({id, r.last_answered_frame}).second) continue;
      lat.push_back(r.last_latency_ms);
    }
  }
  REQUIRE(lat.size() > 100);
  const auto monitor_samples = m["latency_ms"]["samples"].get<std::size_t>();
  INFO("latency samples: ours " << lat.size() << ", the monitor's " << monitor_samples);
  CHECK(monitor_samples == lat.size());
  std::sort(lat.begin(), lat.end());
  auto pct = [&lat](double q) {
    const double pos = q * static_cast<double>(lat.size() - 1);
    const auto lo = static_cast<std::size_t>(pos);
    const std::size_t hi = std::min(lo + 1, lat.size() - 1);
    return lat[lo] + (pos - static_cast<double>(lo)) * (lat[hi] - lat[lo]);
  };
  CHECK(m["latency_ms"]["p50"].get<double>() == Approx(pct(0.5)).epsilon(0.05).margin(0.02));
  CHECK(m["latency_ms"]["p99"].get<double>() == Approx(pct(0.99)).epsilon(0.15).margin(0.1));
  CHECK(m["rtf"].get<double>() == Approx(truths.back().rtf).epsilon(0.05));
}
