// passage centring (thesis Table 1): per robot, the frames in which rays at +-90 deg from its origin
// both meet a static surface within passage_range_m; their offset from the midpoint and gap widths;
// metrics.json "centering", the series into RunSeries (passage_t_s, left_m, right_m)
#pragma once

#include "picket/monitor/floor_geometry.hpp"
#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

class CentringMetric : public Metric {
 public:
  // `series` outlives the metric.
  CentringMetric(const FloorMap& floor, double passage_range_m, RunSeries* series);
  void add_truth(const TruthFrame& frame) override;
  void add_claim(const ClaimSample& claim) override { ids_.add(claim); }
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

  // one robot's centring from its passage series
  static CentringStats stats_of(const RobotSeries& series);

 private:
  const FloorMap& floor_;
  double range_m_;
  RunSeries* series_;
  RobotIds ids_;
};

}  // namespace picket::monitor
