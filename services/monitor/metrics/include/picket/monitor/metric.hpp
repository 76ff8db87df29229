// one metric's accumulator: every metric has this shape, so adding one is one new file plus its
// registration in RunMetrics (make_metrics in metric_registry.cpp)
#pragma once

#include <nlohmann/json.hpp>

#include "picket/monitor/truth_frame.hpp"

namespace picket::monitor {

class Metric {
 public:
  virtual ~Metric() = default;
  // Adds one truth frame (frames arrive in order, each once).
  virtual void add_truth(const TruthFrame& /*frame*/) {}
  // Adds one credited claim as it arrives (before or after the truth of its frame).
  virtual void add_claim(const ClaimSample& /*claim*/) {}
  // Adds one credited claim together with the truth of its frame, once that frame is known.
  virtual void add_matched_claim(const ClaimSample& /*claim*/, const TruthFrame& /*truth*/) {}
  // Adds one simulator event.
  virtual void add_event(const EventSample& /*event*/) {}
  // Writes this metric's keys into metrics.json (`out` is the whole document).
  virtual void to_json(nlohmann::json& out) const = 0;
};

}  // namespace picket::monitor
