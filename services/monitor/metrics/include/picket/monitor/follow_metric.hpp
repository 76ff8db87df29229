// following (our Table 4): every claim matched to its truth frame becomes a follow point (its target
// body by attribution, the true origin-to-origin and camera-to-footprint distances, the robot's own
// estimate); per robot the follow distances while pursuing or stopped, and per intruder a table from
// when it starts moving (or is first followed) of each follower's distance; metrics.json "follow",
// "follow_tables", the points into RunSeries (follow)
#pragma once

#include "picket/monitor/attribution.hpp"
#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

struct FollowSettings {
  double camera_forward_m{0.05};    // camera ahead of the robot origin (the follow gap is measured from it)
  double table_step_s{4.0};         // Table 4 row spacing
  std::size_t table_rows{8};        // Table 4 rows at most
};

class FollowMetric : public Metric {
 public:
  // `series` outlives the metric; its bodies' tracks come from the core.
  FollowMetric(const scenario::Scenario& scenario, const FollowSettings& settings, RunSeries* series);
  void add_truth(const TruthFrame& frame) override;
  void add_claim(const ClaimSample& claim) override { ids_.add(claim); }
  void add_matched_claim(const ClaimSample& claim, const TruthFrame& truth, const AttributedClaim& attributed) override;
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

 private:
  FollowStats stats_of(const RobotSeries& series) const;
  std::vector<FollowTable> tables() const;

  const scenario::Scenario& scenario_;
  FollowSettings settings_;
  RunSeries* series_;
  RobotIds ids_;
  std::vector<std::string> names_;  // intruders: the scenario's, then any the truth adds
};

}  // namespace picket::monitor
