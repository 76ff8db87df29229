// the run's files in RUN_DIR: metrics.json (the numbers), timeseries.json (what the plots draw) and
// report.md (the thesis's Tables 1-4 beside ours, with the plots)
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "picket/monitor/run_metrics.hpp"

namespace picket::monitor {

// what the report says about the run beyond the metrics
struct ReportContext {
  std::string scenario_file;             // the scenario the monitor loaded
  std::string end_reason;                // why the monitor stopped ("sim stopping", "SIGTERM", ...)
  double wall_duration_s{0.0};           // how long the monitor ran
  std::vector<std::string> plots;        // PNG file names in RUN_DIR that the plot script wrote
  std::string plot_note;                 // why there are no plots (empty when there are)
  std::optional<std::string> video_file;  // the video's file name in RUN_DIR, if one was written
  std::string video_note;                // a word on the video (frames, codec, or why none)
  bool partial{false};                   // the run is still going, or the monitor was stopped before its end
  std::string mask_note;                 // what the video's mask tiles show
  std::string writes_note;               // what the monitor could not write (WriteHealth::summary), or empty
};

// metrics.json: collisions, coverage, rtf, latency_ms, centering, selection_agreement, follow,
// first_detection_s, frames_dropped, min_clearance_m, events, ... Unknown numbers are left out.
// `partial`: the run is not over (or the monitor was stopped before writing its end).
nlohmann::json metrics_json(const RunSummary& summary, const RunMetrics& metrics, bool partial = false);

// timeseries.json: the arena, each robot's track, clearance, passage sides and follow distances,
// intruder tracks, coverage over time and the events (unknown numbers are null).
nlohmann::json timeseries_json(const RunMetrics& metrics);

// report.md's text.
std::string report_markdown(const RunSummary& summary, const RunMetrics& metrics, const ReportContext& context);

// Writes `text` to `path` through a temporary file in the same folder and a rename; throws
// std::runtime_error naming the path when it cannot.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

// Writes metrics.json alone into `run_dir` (atomically), marked partial or not; `writes` (WriteHealth::json,
// what the monitor could not write) goes in as "writes" when not null.
void write_metrics_file(const std::filesystem::path& run_dir, const RunSummary& summary, const RunMetrics& metrics,
                        bool partial, const nlohmann::json& writes = nullptr);

// Writes metrics.json (final) and timeseries.json into `run_dir` (created if missing).
void write_data_files(const std::filesystem::path& run_dir, const RunSummary& summary, const RunMetrics& metrics,
                      const nlohmann::json& writes = nullptr);

// Writes report.md into `run_dir`.
void write_report(const std::filesystem::path& run_dir, const RunSummary& summary, const RunMetrics& metrics,
                  const ReportContext& context);

}  // namespace picket::monitor
