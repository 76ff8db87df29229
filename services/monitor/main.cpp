// picket-monitor: watches a run (truth, events, claims) and writes its metrics, report, plots and
// top-down video into the run folder; it never steers
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <signal.h>

#include <exception>
#include <string>

#include "monitor_node.hpp"
#include "replay.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/waitset.hpp"

#ifndef PICKET_SOURCE_DIR
#error "PICKET_SOURCE_DIR must name the source tree (for scripts/plot_run.py)"
#endif

int main(int argc, char** argv) {
  picket::wire::ShutdownSignal shutdown;  // first: every later thread inherits the blocked signals
  picket::wire::init_logging("picket-monitor");
  ::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg child is seen as a failed write, not a fatal signal

  picket::monitor::MonitorOptions options;
  options.plot_script = std::string(PICKET_SOURCE_DIR) + "/scripts/plot_run.py";
  bool no_plots = false;
  CLI::App app{"picket-monitor: watches a picket run and writes metrics.json, report.md, plots and a video"};
  app.add_option("--scenario", options.scenario_file,
                 "scenario file the sim runs (with --replay: default the one stored in the recording)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", options.out_dir, "run folder to write into")->required();
  app.add_flag("--video", options.video, "also write a top-down video (topdown.mp4)");
  app.add_option("--duration", options.duration_s, "stop after this much sim time, s (0: when the sim stops)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--plot-script", options.plot_script, "the plot script")->capture_default_str();
  app.add_option("--idle-timeout", options.idle_timeout_s, "stop when no truth came for this long, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--no-plots", no_plots, "do not run the plot script");
  std::string replay;
  app.add_option("--replay", replay, "regenerate the report from a recording (picket-record's run.mcap) instead of DDS")
      ->check(CLI::ExistingFile);
  app.add_option("--policy", options.policy, "the fleet's policy: the video's mask tiles are its perception")
      ->capture_default_str();
  app.add_option("--robot-config", options.robot_config, "the fleet's robot config file (default: none)")
      ->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  options.plots = !no_plots;
  if (options.scenario_file.empty() && replay.empty()) {
    spdlog::error("--scenario is required (only a --replay can take it from the recording)");
    return 2;
  }

  if (!replay.empty()) {
    if (options.video) spdlog::warn("--video: a replay draws no video (the recording has no renderer state)");
    try {
      return picket::monitor::replay_recording(options, replay) ? 0 : 1;
    } catch (const std::exception& e) {
      spdlog::error("replay: {}", e.what());
      return 1;
    }
  }
  try {
    picket::monitor::MonitorNode node(options, shutdown);
    const std::string reason = node.run();
    spdlog::info("stopping: {}", reason);
    return node.finish(reason) ? 0 : 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
