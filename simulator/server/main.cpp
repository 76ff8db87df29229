// picket-sim: the ODE physics server. Parse, check, build, run, clean exit (2 for a bad command line).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "picket/scenario/scenario.hpp"
#include "picket/sim/sim_server.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/waitset.hpp"

namespace {
constexpr int kUsageError = 2;  // a value on the command line is refused
}  // namespace

int main(int argc, char** argv) {
  // first, so every thread (Cyclone's too) inherits the blocked stop signals
  picket::wire::ShutdownSignal shutdown;
  CLI::App app{"picket-sim: the ODE world, its sensors and its ground truth on DDS"};
  std::string scenario_path;
  std::string clock = "realtime";
  picket::sim::ServerOptions options;
  int snapshot_id = -1;
  std::string snapshot_dir;
  double snapshot_time_s = 0.0;
  bool no_cameras = false;
  std::string latency_spec, drop_spec;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required()->check(CLI::ExistingFile);
  app.add_option("--clock", clock, "realtime (paced to the wall clock) or lockstep (waits for every robot)")
      ->check(CLI::IsMember({"realtime", "lockstep"}));
  app.add_option("--rtf", options.rtf, "realtime: sim seconds per wall second (0 < rtf <= 1000)");
  app.add_option("--duration", options.duration_s, "stop after this many sim seconds (0 = until stopped)");
  app.add_option("--wait-robots", options.wait_robots, "hold frame 0 until this many robots are online (either clock)");
  app.add_option("--wait-robots-timeout", options.wait_robots_timeout_s, "... for at most this many wall seconds");
  app.add_option("--wait-truth-readers", options.wait_truth_readers,
                 "hold frame 0 until this many sim/truth readers (a monitor) are matched");
  app.add_option("--wait-truth-readers-timeout", options.wait_truth_readers_timeout_s,
                 "... for at most this many wall seconds");
  app.add_option("--lockstep-timeout", options.lockstep_timeout_s, "lockstep: wall seconds to wait for answers");
  app.add_flag("--no-cameras", no_cameras, "publish sonar only (no RGB-D rendering)");
  app.add_option("--sensor-threads", options.sensor_threads,
                 "threads rendering and ray-casting sensors (0 = one per hardware thread; results identical)");
  app.add_option("--progress-period", options.progress_period_s, "wall seconds between progress lines");
  app.add_option("--inject-latency-ms", latency_spec,
                 "fault injection: send frames this late, [ID:]MS[,...] (a bare MS means every robot)");
  app.add_option("--drop-frames-pct", drop_spec, "fault injection: withhold this share of frames, [ID:]PCT[,...]");
  app.add_option("--fault-file", options.fault_file,
                 "fault injection: a file of 'latency_ms SPEC' / 'drop_pct SPEC' lines, re-read when it changes");
  app.add_option("--snapshot", snapshot_id, "write robot ID's colour and depth images as PNG, then exit");
  app.add_option("--out", snapshot_dir, "--snapshot: output folder");
  app.add_option("--at", snapshot_time_s, "--snapshot: sim time of the picture (s)");
  CLI11_PARSE(app, argc, argv);
  options.clock = clock == "lockstep" ? picket::sim::ClockMode::kLockstep : picket::sim::ClockMode::kRealtime;
  options.cameras = !no_cameras;

  picket::wire::init_logging("picket-sim");
  try {
    if (!latency_spec.empty()) options.faults.set_latency(latency_spec, "--inject-latency-ms");
    if (!drop_spec.empty()) options.faults.set_drop(drop_spec, "--drop-frames-pct");
    picket::sim::validate(options);
    if (!std::isfinite(snapshot_time_s) || snapshot_time_s < 0.0 || snapshot_time_s > 3600.0) {
      throw std::invalid_argument("--at must be a finite number of seconds in 0..3600");
    }
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
  try {
    picket::scenario::Scenario scenario = picket::scenario::load_scenario(scenario_path);
    if (snapshot_id >= 0) {
      if (snapshot_dir.empty()) throw std::invalid_argument("--snapshot needs --out DIR");
      for (const std::string& f :
           picket::sim::write_snapshot(scenario, static_cast<std::uint32_t>(snapshot_id), snapshot_time_s,
                                       snapshot_dir)) {
        std::printf("%s\n", f.c_str());
      }
      return 0;
    }
    spdlog::info("scenario {} ({}), clock {}, rtf {}", scenario.name, scenario_path, clock, options.rtf);
    picket::sim::SimServer server(std::move(scenario), std::move(options), shutdown);
    server.run();
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
