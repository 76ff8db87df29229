// the monitor process: reads sim/truth, sim/events, fleet/telemetry (and, for the video, each robot's
// sensors), feeds the pure metrics, keeps RUN_DIR/status.json fresh, and writes the report at the end
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "claim_intake.hpp"
#include "picket/monitor/mosaic.hpp"
#include "picket/monitor/report.hpp"
#include "picket/monitor/robot_masks.hpp"
#include "picket/monitor/run_metrics.hpp"
#include "picket/monitor/top_down.hpp"
#include "picket/monitor/truth_source.hpp"
#include "picket/monitor/video_recorder.hpp"
#include "picket/monitor/write_health.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/waitset.hpp"
#include "truth_admission.hpp"

namespace picket::monitor {

// what the command line asks for
struct MonitorOptions {
  std::filesystem::path scenario_file;  // --scenario
  std::filesystem::path out_dir;        // --out: the run folder
  bool video{false};                    // --video: write topdown.mp4
  double duration_s{0.0};               // --duration: stop after this much sim time (0: until the sim stops)
  std::filesystem::path plot_script;    // --plot-script: scripts/plot_run.py
  bool plots{true};                     // --no-plots turns this off
  double idle_timeout_s{10.0};          // stop when no truth arrived for this long after some did
  std::string policy{"picket"};         // --policy: the fleet's, whose perception the mask tiles show
  std::filesystem::path robot_config;   // --robot-config: the fleet's robot config (empty: defaults)
};

class MonitorNode {
 public:
  // Loads the scenario, creates the participant and readers; throws on a setup error.
  MonitorNode(const MonitorOptions& options, wire::ShutdownSignal& shutdown);
  ~MonitorNode();
  MonitorNode(const MonitorNode&) = delete;
  MonitorNode& operator=(const MonitorNode&) = delete;

  // Watches until the sim stops, a signal arrives, --duration passes or truth stops; returns why.
  std::string run();
  // Writes metrics.json, timeseries.json, report.md, the plots and the video's end; false if a file
  // could not be written.
  bool finish(const std::string& end_reason);

 private:
  struct RobotSensors;

  // whether a truth or event sample comes from the simulator the monitor believes (see TruthSource)
  std::optional<AdmittedTruth> admit_truth(const picket_msg_WorldTruth& msg, const dds_sample_info_t& info);
  bool from_believed_sim(const dds_sample_info_t& info) const;
  void drain_truth();
  void drain_claims();
  void drain_events();
  void drain_sensors();
  void ensure_sensor_readers(const TruthFrame& frame);
  void render_video_frame();
  void write_status(bool finished);
  void write_partial();
  void log_progress();
  // records a write of `file` that failed (`error`) or worked (null), logging the start and end of a
  // stretch of failures (a full disk)
  void note_write(const char* file, const std::exception* error);
  ReportContext report_context(const std::string& end_reason) const;

  MonitorOptions options_;
  wire::ShutdownSignal& shutdown_;
  scenario::Scenario scenario_;
  RunMetrics metrics_;
  std::chrono::steady_clock::time_point started_;

  wire::Participant participant_;
  wire::Reader<picket_msg_WorldTruth> truth_reader_;
  wire::Reader<picket_msg_SimEvent> event_reader_;
  std::unique_ptr<ClaimIntake> intake_;
  std::map<std::uint32_t, std::unique_ptr<RobotSensors>> sensors_;
  TruthSource truth_source_;
  BelievedSim believed_;  // the believed sim's truth writer (a publication handle) and participant
  std::uint64_t events_refused_{0};

  std::optional<std::chrono::steady_clock::time_point> last_truth_at_;
  std::optional<std::chrono::steady_clock::time_point> stopping_at_;
  std::map<std::uint32_t, std::chrono::steady_clock::time_point> claim_at_;
  std::uint64_t bad_samples_{0};
  double next_partial_sim_s_{0.0};  // the next partial metrics.json / report.md at this sim time ...
  std::chrono::steady_clock::time_point next_partial_wall_{};  // ... and no sooner than this

  std::unique_ptr<VideoRecorder> video_;
  std::unique_ptr<TopDownRenderer> top_down_;
  std::map<std::uint32_t, std::array<float, 8>> sonar_;
  std::map<std::uint32_t, CameraImage> images_;
  std::string video_note_;
  std::unique_ptr<RobotMasks> masks_;  // the robots' own perception, for the mask tiles
  std::string mask_note_;              // what the mask tiles show
  int video_errors_{0};
  WriteHealth writes_;  // what the monitor could not write, and when
};

}  // namespace picket::monitor
