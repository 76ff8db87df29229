// picket-record: records every picket topic of a running fleet into one MCAP file (docs/RECORDING.md):
// raw CDR as received, omgidl schemas, zstd chunks, indexes and summary; metadata.yaml beside it.
// Stops cleanly on SIGINT/SIGTERM (footer written); a kill -9 or a full disk leaves a file readable up to
// its last complete chunk.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <signal.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "picket/scenario/scenario.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/waitset.hpp"
#include "recorder.hpp"

int main(int argc, char** argv) {
  picket::wire::ShutdownSignal shutdown;
  picket::wire::init_logging("picket-record");
  // a file-size limit (ulimit -f) is a write error like a full disk, not a fatal signal
  ::signal(SIGXFSZ, SIG_IGN);
  picket::recorder::RecorderOptions options;
  std::string meta;
  CLI::App app{"picket-record: every picket topic of a running fleet into an MCAP file"};
  app.add_option("--out", options.out, "the .mcap file to write (truncated)")->required();
  std::string robots;
  app.add_option("--robots", robots, "robot ids to read from the start, comma-separated (others: once they announce themselves)");
  app.add_option("--flush", options.flush_s, "write the open chunk at least every this many seconds (bounds what a kill loses)")
      ->check(CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  app.add_option("--rgbd-every", options.rgbd_every, "record every n-th camera frame of each robot (1: all)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--ros2", options.ros2,
               "also write ROS-typed channels (sensor_msgs/Image, Range, nav_msgs/Odometry, /tf; ros2msg schemas, "
               "XCDR1) converted from the picket samples recorded");
  std::string scenario_file;
  app.add_option("--scenario", scenario_file,
                 "the scenario the sim runs: its text is stored in the file (picket-monitor --replay then needs no "
                 "--scenario), its sonar and camera settings go into the ROS-typed messages")
      ->check(CLI::ExistingFile);
  app.add_option("--meta", meta, "key=value[,key=value...] for the file's picket_run metadata record");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (std::size_t at = 0; at < meta.size();) {
    const std::size_t comma = std::min(meta.find(',', at), meta.size());
    const std::string kv(meta, at, comma - at);
    at = comma + 1;
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      spdlog::error("--meta '{}': expected key=value", kv);
      return 2;
    }
    options.run_metadata.emplace(std::string(kv, 0, eq), std::string(kv, eq + 1));
  }
  for (std::size_t at = 0; at < robots.size();) {
    const std::size_t comma = std::min(robots.find(',', at), robots.size());
    const std::string id(robots, at, comma - at);
    try {
      std::size_t used = 0;
      const unsigned long v = std::stoul(id, &used);
      if (used != id.size() || v == 0 || v > 0xFFFFFFFFUL) throw std::invalid_argument(id);
      options.robot_ids.push_back(static_cast<std::uint32_t>(v));
    } catch (const std::exception&) {
      spdlog::error("--robots '{}': '{}' is not a robot id (1..2^32-1)", robots, id);
      return 2;
    }
    at = comma + 1;
  }
  if (options.out.has_parent_path() && !std::filesystem::is_directory(options.out.parent_path())) {
    spdlog::error("--out {}: no such directory", options.out.string());
    return 2;
  }
  if (!scenario_file.empty()) {
    // checked as the sim checks it: a file the replay could not load is refused now, not found out later
    std::ifstream in(scenario_file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in || text.str().empty()) {
      spdlog::error("--scenario {}: cannot read it", scenario_file);
      return 2;
    }
    try {
      const picket::scenario::Scenario sc = picket::scenario::parse_scenario(text.str(), scenario_file);
      options.sensors = {sc.sonar, sc.camera};
    } catch (const std::exception& e) {
      spdlog::error("--scenario: {}", e.what());
      return 2;
    }
    options.scenario_file = scenario_file;
    options.scenario_text = text.str();
  }
  picket::wire::ensure_loopback_config();
  try {
    picket::recorder::Recorder recorder(options, shutdown);
    const std::string why = recorder.run();
    spdlog::info("stopping: {}", why);
    recorder.finish();
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{} (the file keeps every chunk written before: see docs/RECORDING.md)", e.what());
    return 1;
  }
}
