// `picket down` on a loaded machine leaves a complete report: a small realtime fleet with video runs
// while busy children keep every core at 100 %, then `picket down` (no --force) must wait for the
// monitor to finish (video closed, plots drawn) and report.md / metrics.json must be the final ones:
// not partial, with the plots or an explicit "No plots: <why>"
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "fleet_cli.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;
using nlohmann::json;

TEST_CASE("picket down under load waits for the monitor and leaves a complete report", "[monitor][integration]") {
  const std::string runs = make_temp_dir("picket-down-load");
  FleetGuard guard{runs};
  auto [rc, out] = run_picket(runs, {"up", "--scenario", "thesis", "--robots", "4", "--duration", "0"});
  INFO(out);
  REQUIRE(rc == 0);
  const std::string run = current_run(runs);

  // the load: one busy child per core (and one more), niced so the fleet is starved, not frozen
  const long cores = std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN));
  std::vector<ChildProcess> load;
  for (long i = 0; i <= cores; ++i) {
    load.emplace_back(std::vector<std::string>{"/usr/bin/nice", "-n", "5", "/bin/sh", "-c", "while :; do :; done"});
  }
  // run a while under load: at least 10 s of sim time, so there is a video and something to plot
  const auto deadline = std::chrono::steady_clock::now() + 90s;
  double sim_s = 0.0;
  while (std::chrono::steady_clock::now() < deadline && sim_s < 10.0) {
    sim_s = read_json(run + "/status.json").value("sim_time_s", 0.0);
    std::this_thread::sleep_for(200ms);
  }
  REQUIRE(sim_s >= 10.0);

  // down while the machine is still loaded: it must wait, with a progress line, and exit 0
  const auto t0 = std::chrono::steady_clock::now();
  auto [rc_down, out_down] = run_picket(runs, {"down"}, 240s);
  const double down_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  load.clear();  // the busy children are killed and reaped
  INFO(out_down);
  INFO("down took " << down_s << " s");
  CHECK(rc_down == 0);
  CHECK_THAT(out_down, Catch::Contains("is down"));
  CHECK_THAT(out_down, !Catch::Contains("--force: monitor killed"));

  const json status = read_json(run + "/status.json");
  CHECK(status.value("finished", false));
  const json metrics = read_json(run + "/metrics.json");
  REQUIRE_FALSE(metrics.empty());
  CHECK(metrics["partial"] == false);
  CHECK(metrics["frames"].get<int>() > 100);
  const std::string report = read_file(run + "/report.md");
  REQUIRE_FALSE(report.empty());
  CHECK_THAT(report, !Catch::Contains("Partial report"));
  // the final write replaces the "being drawn" note: plots, or a reason there are none
  CHECK_THAT(report, !Catch::Contains("being drawn by scripts/plot_run.py"));
  const bool has_plots = report.find("](trajectories.png)") != std::string::npos;
  const bool says_why = report.find("*No plots: ") != std::string::npos;
  CHECK((has_plots || says_why));
  if (has_plots) CHECK(!read_file(run + "/trajectories.png").empty());
  // the video was closed, not cut: it is named in the report
  CHECK_THAT(report, Catch::Contains("Top-down video: ["));
}
