// the run's metrics, computed from ground truth: collisions, clearance, passage centring (thesis
// Table 1), target choice (Tables 2-3), follow distance (Table 4), coverage (Parker's CMOMMT),
// first detection, latency and dropped frames. Pure: fed plain structs, no DDS, no clock.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "picket/monitor/attribution.hpp"
#include "picket/monitor/claim_count_metric.hpp"
#include "picket/monitor/coverage_metric.hpp"
#include "picket/monitor/floor_geometry.hpp"
#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"
#include "picket/monitor/stuck_metric.hpp"
#include "picket/monitor/truth_frame.hpp"
#include "picket/monitor/truth_source.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::monitor {

// Accumulates a run's truth, claims and events and summarises them. Claims may arrive before or
// after the truth of their frame; each is matched to it. Per-frame input never throws. The core keeps
// what every metric shares (frame bookkeeping, matching claims to their truth, the robots' and bodies'
// tracks, events); each metric is its own accumulator (register_metrics).
class RunMetrics {
 public:
  explicit RunMetrics(const scenario::Scenario& scenario);
  RunMetrics(const scenario::Scenario& scenario, const MetricsConfig& config);

  // Adds one truth frame (in frame order).
  void add_truth(const TruthFrame& frame);
  // Adds one robot claim; one received before (same robot, session and seq) counts only as a duplicate.
  void add_claim(const ClaimSample& claim);
  // Adds one simulator event.
  void add_event(const EventSample& event);
  // Counts a claim the monitor refused to credit (forged, or out of bounds), by reason.
  void add_refused_claim(std::uint32_t robot_id, const std::string& reason);
  // A new simulator's truth begins (the first, or one after a restart): recorded, and contacts that were
  // ongoing end with the old world.
  void begin_segment(const TruthSegment& segment);
  // The truth samples refused so far (from writers the monitor does not believe).
  void set_truth_refused(std::uint64_t n) { truth_refused_ = n; }

  // Everything, summarised: the core's part, then each metric's.
  RunSummary summary() const;

  // live state, for status.json and the video
  std::size_t frames() const { return frames_; }
  double sim_time_s() const { return last_t_s_; }
  double rtf() const { return rtf_; }
  // Mean over intruders of the fraction of frames in view (truth pixels) so far (NaN before any frame).
  double coverage_so_far() const { return coverage_metric_->mean_in_view_so_far(); }
  // The newest truth frame, if any.
  const TruthFrame* latest_truth() const { return window_.empty() ? nullptr : &window_.back(); }
  // Each robot's newest claim.
  const std::map<std::uint32_t, ClaimSample>& latest_claims() const { return latest_claims_; }
  // Each robot's newest process state.
  const std::map<std::uint32_t, RobotSample>& latest_robots() const { return latest_robots_; }
  // True if robot `id`'s newest claim still counts at truth frame `frame` (fresh, robot online).
  bool claim_current(std::uint32_t robot_id, std::uint64_t frame) const;

  const MetricsConfig& config() const { return config_; }
  const FloorMap& floor() const { return core_->floor; }
  const scenario::Scenario& scenario() const { return core_->scenario; }
  const std::map<std::uint32_t, RobotSeries>& robot_series() const { return core_->series.robots; }
  const std::map<std::string, BodySeries>& body_series() const { return core_->series.bodies; }
  // coverage over time (cumulative), by body
  CoverageSeries coverage_series() const { return coverage_metric_->cumulative_series(); }
  const std::vector<EventSample>& events() const { return events_; }

  // the per-metric accumulators, in registration order (metrics.json asks each for its keys)
  const std::vector<std::unique_ptr<Metric>>& metrics() const { return metrics_; }
  const ClaimCountMetric& claim_counts() const { return *claim_count_; }
  const CoverageMetric& coverage() const { return *coverage_metric_; }
  const StuckMetric& stuck() const { return *stuck_; }
  // claims attributed against the truth of their frame so far (once each, shared by every metric)
  std::uint64_t claims_attributed() const { return claims_attributed_; }

 private:
  // what the metrics hold references to: on the heap, so a moved RunMetrics keeps them valid
  struct Core {
    scenario::Scenario scenario;
    FloorMap floor;
    std::map<std::string, BodyKind> known_kinds;
    RunSeries series;
    IntruderClasses classes;  // which bodies a colour class may mean: attribution, once per matched claim
    BodyKind kind_of(const std::string& name) const;
    CollisionType classify(const std::string& a, const std::string& b) const;
  };

  void register_metrics();
  void add_tracks(const TruthFrame& frame);
  void match(const ClaimSample& claim, const TruthFrame& truth);
  const TruthFrame* window_frame(std::uint64_t frame) const;

  MetricsConfig config_;
  std::unique_ptr<Core> core_;

  std::size_t frames_{0};
  std::uint64_t frames_missed_{0};
  std::vector<TruthSegment> segments_;
  std::uint64_t truth_refused_{0};
  std::optional<std::uint64_t> last_frame_;
  double first_t_s_{kNaN};
  double last_t_s_{kNaN};
  double rtf_{kNaN};

  std::deque<TruthFrame> window_;
  std::deque<ClaimSample> pending_claims_;

  std::map<std::uint32_t, ClaimSample> latest_claims_;
  std::map<std::uint32_t, RobotSample> latest_robots_;

  std::vector<EventSample> events_;
  std::map<std::string, std::size_t> event_counts_;

  std::vector<std::unique_ptr<Metric>> metrics_;
  std::uint64_t claims_attributed_{0};
  ClaimCountMetric* claim_count_{nullptr};
  CoverageMetric* coverage_metric_{nullptr};
  StuckMetric* stuck_{nullptr};
};

// Samples one robot's passage series at `count` evenly spaced instants of its time in the passage
// (our Table 1); each entry is (t_s, left_m, right_m).
std::vector<std::array<double, 3>> passage_samples(const RobotSeries& series, std::size_t count);

}  // namespace picket::monitor
