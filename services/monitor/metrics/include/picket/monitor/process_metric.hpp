// the robot processes as the sim and their claims show them: decision latency (publish -> command, per
// answered frame), the robots' own decision time per claim, frames published / answered / dropped /
// late, rejected and clamped commands, sessions, watchdog frames, claims received and their modes;
// metrics.json "latency_ms", "decision_us", "frames_dropped", "robots"
#pragma once

#include <map>
#include <set>
#include <vector>

#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

class ProcessMetric : public Metric {
 public:
  void add_truth(const TruthFrame& frame) override;
  void add_claim(const ClaimSample& claim) override;
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

  static LatencyStats latency_of(const std::vector<double>& samples);

 private:
  RobotSummary robot(std::uint32_t id) const;

  RobotIds ids_;
  std::map<std::uint32_t, RobotSample> latest_;
  std::map<std::uint32_t, std::set<std::uint64_t>> sessions_;
  std::map<std::uint32_t, std::size_t> watchdog_frames_;
  std::map<std::uint32_t, std::vector<double>> latency_samples_;
  std::map<std::uint32_t, std::uint64_t> latency_last_frame_;
  std::vector<double> decision_us_;  // every claim's decision time
  std::map<std::uint32_t, std::size_t> claims_;
  std::map<std::uint32_t, std::map<std::string, std::size_t>> modes_;
};

}  // namespace picket::monitor
