#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "monitor_test_support.hpp"
#include "picket/monitor/plot_runner.hpp"
#include "picket/monitor/report.hpp"
#include "picket/monitor/status_json.hpp"
#include "picket/monitor/write_health.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;

namespace {

std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("picket-monitor-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// a short run: two robots in a corridor, one following blue, a contact, events
RunMetrics small_run() {
  auto sc = arena_scenario();
  sc.obstacles = {box("north", 10, 7, 10, 2), box("south", 10, 3, 10, 2)};
  RunMetrics m(sc);
  for (std::uint64_t k = 0; k < 40; ++k) {
    TruthFrame t = frame(k);
    const double x = 6.0 + 0.05 * static_cast<double>(k);
    t.bodies = {robot(1, x, 5.1), robot(2, x - 1.0, 4.9), intruder("blue", x + 2.0, 5.1, k > 10 ? 0.1 : 0.0),
                intruder("green", 18, 8)};
    t.views = {{1, "blue", 200, 2.0}, {1, "green", 20, 8.5}, {2, "blue", 150, 3.0}};
    RobotSample r1 = online(1);
    r1.frames_published = k + 1;
    r1.frames_answered = k + 1;
    r1.last_answered_frame = k;
    r1.last_latency_ms = 1.0 + 0.01 * static_cast<double>(k);
    t.robots = {r1, online(2)};
    if (k == 20) t.contacts = {{"robot_2", "south"}};
    m.add_truth(t);
    ClaimSample c = claim(1, k, "blue");
    c.target_distance_m = 1.7;
    c.sightings = {{"blue", 100, 100, 1.7}, {"green", 10, 10, 8.2}};
    m.add_claim(c);
  }
  m.add_event({0, 0.0, 0, "spawned", 1, "robot_1", "took the body"});
  m.add_event({1, 2.5, 39, "sim_stopping", 0, "", "duration | reached"});
  return m;
}

}  // namespace

TEST_CASE("metrics.json has every key picket demo and the docs read", "[monitor][report]") {
  const RunMetrics m = small_run();
  const auto j = metrics_json(m.summary(), m);
  for (const char* key : {"collisions", "coverage", "rtf", "latency_ms", "centering", "selection_agreement", "follow",
                          "first_detection_s", "frames_dropped", "min_clearance_m", "events", "follow_tables"}) {
    INFO(key);
    CHECK(j.contains(key));
  }
  CHECK(j["collisions"]["total"] == 1);
  CHECK(j["collisions"]["robot_obstacle"] == 1);
  CHECK(j["coverage"]["mean"].get<double>() == Approx(1.0));
  CHECK(j["coverage"]["intruders"]["blue"].get<double>() == Approx(1.0));
  CHECK(j["rtf"].get<double>() == Approx(1.0));
  CHECK(j["latency_ms"]["p50"].get<double>() == Approx(1.195));
  CHECK(j["latency_ms"]["p99"].is_number());
  CHECK(j["selection_agreement"]["fraction"].get<double>() == Approx(1.0));
  CHECK(j["selection_agreement"]["robots"]["1"]["compared"] == 40);
  CHECK(j["centering"]["1"]["samples"] == 40);
  CHECK(j["centering"]["1"]["mean_abs_offset_m"].get<double>() == Approx(0.1));
  CHECK(j["follow"]["1"]["mean_centre_m"].get<double>() == Approx(2.0));
  CHECK(j["first_detection_s"]["blue"].get<double>() == Approx(0.0));
  CHECK(j["frames_dropped"]["1"] == 0);
  CHECK(j["events"]["counts"]["spawned"] == 1);
  // robot 2 never answered: its latency has no percentiles, rather than a null or NaN
  CHECK(j["latency_ms"]["robots"]["2"]["samples"] == 0);
  CHECK_FALSE(j["latency_ms"]["robots"]["2"].contains("p50"));
  // nothing non-finite anywhere (nlohmann would write NaN as null): strict JSON with every number known
  std::function<void(const nlohmann::json&, const std::string&)> finite = [&](const nlohmann::json& v,
                                                                              const std::string& at) {
    if (v.is_number_float()) {
      INFO(at);
      CHECK(std::isfinite(v.get<double>()));
    }
    if (v.is_structured()) {
      for (auto it = v.begin(); it != v.end(); ++it) finite(*it, at + "/" + (v.is_object() ? it.key() : std::string("[]")));
    }
    CHECK_FALSE(v.is_null());
  };
  finite(j, "");
}

TEST_CASE("timeseries.json holds what the plots draw", "[monitor][report]") {
  const RunMetrics m = small_run();
  const auto j = timeseries_json(m);
  CHECK(j["robots"]["1"]["t_s"].size() == 40);
  CHECK(j["robots"]["1"]["passage"]["left_m"].size() == 40);
  CHECK(j["robots"]["1"]["follow"]["gap_m"].size() == 40);
  CHECK(j["bodies"]["blue"]["x_m"].size() == 40);
  CHECK(j["coverage"]["seen"]["green"].size() == 40);
  CHECK(j["arena"]["obstacles"].size() == 2);
  CHECK(j["arena"]["intruders"]["blue"]["color"][2] == 230);
  CHECK(j["events"].size() == 2);
}

TEST_CASE("report.md sets the thesis's tables beside ours", "[monitor][report]") {
  const RunMetrics m = small_run();
  ReportContext ctx;
  ctx.scenario_file = "unit.yaml";
  ctx.end_reason = "the sim is stopping";
  ctx.plots = {"coverage.png", "follow_distance.png"};
  const std::string md = report_markdown(m.summary(), m, ctx);
  for (const char* text : {"## Table 1", "## Tables 2-3", "## Table 4", "1.79-1.84", "| 2 | left (m) | 1.79 |",
                           "6.05", "8.52", "7.29", "Robot 3 (sic; robot 4)", "1 robot blue, 3 green",
                           "![coverage over time](coverage.png)", "follow_distance.png", "robot_2 - south",
                           "duration \\| reached"}) {
    INFO(text);
    CHECK(md.find(text) != std::string::npos);
  }
  // a plot the script did not write is not embedded
  CHECK(md.find("trajectories.png") == std::string::npos);
}

TEST_CASE("files are written through a rename, status.json carries the live fields", "[monitor][report]") {
  const auto dir = temp_dir("files");
  const RunMetrics m = small_run();
  write_data_files(dir, m.summary(), m);
  ReportContext ctx;
  write_report(dir, m.summary(), m, ctx);
  CHECK(nlohmann::json::parse(slurp(dir / "metrics.json"))["collisions"]["total"] == 1);
  CHECK(nlohmann::json::parse(slurp(dir / "timeseries.json")).contains("robots"));
  CHECK(slurp(dir / "report.md").rfind("# picket run report", 0) == 0);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    CHECK(e.path().string().find(".tmp") == std::string::npos);
  }
  const auto status = status_json(m, {{1, 0.25}}, 1.7e9, false);
  CHECK(status["written_unix"].get<double>() == Approx(1.7e9));
  CHECK(status["sim_time_s"].get<double>() == Approx(39 * 0.064));
  CHECK(status["coverage"]["in_view"].get<double>() == Approx(m.coverage().summary().mean_in_view()));
  CHECK(status["coverage"]["followed"].get<double>() == Approx(m.coverage().summary().mean_followed()));
  CHECK(status["coverage"]["frames"] == m.coverage().summary().frames);
  CHECK(status["robots"]["1"]["online"] == true);
  CHECK(status["robots"]["1"]["target"] == "blue");
  CHECK(status["robots"]["1"]["mode"] == "pursue");
  CHECK(status["robots"]["1"]["frames_answered"] == 40);
  CHECK(status["robots"]["1"]["last_frame_age_s"].get<double>() == Approx(0.25));
  CHECK(status["robots"]["2"].contains("latency_ms") == false);
  std::filesystem::remove_all(dir);
}

// hidden from discovery: ctest runs it as monitor_plot_script, where exit code 77 is a skip
TEST_CASE("scripts/plot_run.py draws the plots from a run folder", "[monitor][report][.][plots]") {
  // the interpreters the runner tries (PATH's python3, then Debian's); the skip names why each failed
  if (std::system("python3 -c 'import matplotlib' >/dev/null 2>&1") != 0 &&
      std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "skipped: no python3 with matplotlib; what each said:\n");
    (void)std::system("python3 -c 'import matplotlib' 1>&2; /usr/bin/python3 -c 'import matplotlib' 1>&2");
    std::exit(77);  // a ctest skip (SKIP_RETURN_CODE 77), never a silent pass
  }
  const auto dir = temp_dir("plots");
  const RunMetrics m = small_run();
  write_data_files(dir, m.summary(), m);
  const PlotOutcome out =
      run_plot_script(std::filesystem::path(PICKET_SOURCE_DIR) / "scripts" / "plot_run.py", dir, std::chrono::seconds(120));
  INFO(out.note << "\n" << slurp(dir / "plots.log"));
  REQUIRE(out.ok);
  for (const char* png : {"trajectories.png", "coverage.png", "follow_distance.png", "centering_robot_1.png",
                          "clearance.png"}) {
    INFO(png);
    CHECK(std::find(out.plots.begin(), out.plots.end(), png) != out.plots.end());
  }
  // contact time and wedged stretches: drawn whether or not a robot was wedged
  for (const char* png : {"stuck.png"}) {
    INFO(png);
    CHECK(std::find(out.plots.begin(), out.plots.end(), png) != out.plots.end());
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a missing plot script is reported, not fatal", "[monitor][report]") {
  const auto dir = temp_dir("noscript");
  const PlotOutcome out = run_plot_script(dir / "nope.py", dir, std::chrono::seconds(5));
  CHECK_FALSE(out.ok);
  CHECK(out.note.find("does not exist") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("write failures (a full disk) are counted by file and stretch, and said once writing works", "[monitor][report]") {
  WriteHealth w;
  CHECK(w.json().is_null());
  CHECK(w.summary().empty());
  CHECK_FALSE(w.succeeded(99.0));  // nothing to recover from
  CHECK(w.failed("status.json", "cannot write status.json.tmp (disk full?)", 100.0, 20.0));   // a stretch starts
  CHECK_FALSE(w.failed("status.json", "cannot write status.json.tmp (disk full?)", 101.0, 21.0));
  CHECK_FALSE(w.failed("metrics.json + report.md (partial)", "cannot write metrics.json.tmp", 102.0, 22.5));
  CHECK(w.failing());
  CHECK(w.json()["failing"] == true);
  CHECK(w.summary().find("still failing") != std::string::npos);
  CHECK(w.succeeded(104.5));
  CHECK_FALSE(w.succeeded(105.0));  // once per stretch
  const auto j = w.json();
  CHECK(j["failing"] == false);
  CHECK(j["failures"] == 3);
  CHECK(j["stretches"] == 1);
  CHECK(j["by_file"]["status.json"] == 2);
  CHECK(j["first_failed_sim_s"].get<double>() == Approx(20.0));
  CHECK(j["last_failed_sim_s"].get<double>() == Approx(22.5));
  CHECK(j["recovered_unix"].get<double>() == Approx(104.5));
  const std::string text = w.summary();
  CHECK(text.find("3 writes failed") != std::string::npos);
  CHECK(text.find("writing again 4.5 s after the first failure") != std::string::npos);
  CHECK(w.failed("status.json", "again", 200.0, 80.0));  // a second stretch
  CHECK(w.json()["stretches"] == 2);
}

TEST_CASE("status.json, metrics.json and report.md say what the monitor could not write", "[monitor][report]") {
  const RunMetrics m = small_run();
  WriteHealth w;
  w.failed("status.json", "cannot write (disk full?)", 100.0, 1.0);
  w.succeeded(103.0);
  CHECK_FALSE(status_json(m, {}, 1.7e9, false).contains("writes"));
  CHECK(status_json(m, {}, 1.7e9, false, w.json())["writes"]["failures"] == 1);
  ReportContext ctx;
  CHECK(report_markdown(m.summary(), m, ctx).find("Writes failed") == std::string::npos);
  ctx.writes_note = w.summary();
  CHECK(report_markdown(m.summary(), m, ctx).find("**Writes failed**: 1 writes failed (status.json 1)") !=
        std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / ("picket-writes-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  write_metrics_file(dir, m.summary(), m, true, w.json());
  std::ifstream f(dir / "metrics.json");
  const auto j = nlohmann::json::parse(f);
  CHECK(j["writes"]["by_file"]["status.json"] == 1);
  // a write that cannot happen leaves the file as it was, and no temporary behind
  CHECK_THROWS(write_file_atomic(dir / "missing" / "metrics.json", "x"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  CHECK(files == 1);
  std::filesystem::remove_all(dir);
}
