// clearance: per robot and truth frame, its footprint circle to the nearest obstacle, wall or robot
// surface (moving obstacles where the truth puts them), the run's smallest and what it was measured to;
// metrics.json "min_clearance_m", the series into RunSeries (clearance_m)
#pragma once

#include <map>

#include "picket/monitor/floor_geometry.hpp"
#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

class ClearanceMetric : public Metric {
 public:
  // `series` outlives the metric; its robots' tracks are added before this metric sees the frame.
  ClearanceMetric(const FloorMap& floor, double footprint_radius_m, RunSeries* series);
  void add_truth(const TruthFrame& frame) override;
  void add_claim(const ClaimSample& claim) override { ids_.add(claim); }
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

 private:
  const FloorMap& floor_;
  double radius_m_;
  RunSeries* series_;
  RobotIds ids_;
  std::map<std::uint32_t, ClearanceStats> clearance_;
};

}  // namespace picket::monitor
