// one metric's accumulator: every metric has this shape, so adding one is one new file plus its
// registration in RunMetrics::register_metrics (run_metrics.cpp)
#pragma once

#include <cstdint>
#include <set>

#include <nlohmann/json.hpp>

#include "picket/monitor/attribution.hpp"
#include "picket/monitor/truth_frame.hpp"

namespace picket::monitor {

struct RunSummary;
struct TruthSegment;

class Metric {
 public:
  virtual ~Metric() = default;
  // Adds one truth frame (frames arrive in order, each once).
  virtual void add_truth(const TruthFrame& /*frame*/) {}
  // Adds one credited claim as it arrives (before or after the truth of its frame).
  virtual void add_claim(const ClaimSample& /*claim*/) {}
  // Adds one credited claim together with the truth of its frame, once that frame is known (a claim
  // whose frame never arrives, or came before the window kept, is never matched), and the claim's
  // attribution against that truth (its target's and sightings' bodies), computed once by the core for
  // every metric.
  virtual void add_matched_claim(const ClaimSample& /*claim*/, const TruthFrame& /*truth*/,
                                 const AttributedClaim& /*attributed*/) {}
  // Adds one simulator event.
  virtual void add_event(const EventSample& /*event*/) {}
  // A new simulator's truth begins (the first, or one after a restart).
  virtual void begin_segment(const TruthSegment& /*segment*/) {}
  // Fills this metric's part of the report's summary.
  virtual void summarise(RunSummary& /*into*/) const {}
  // Writes this metric's keys into metrics.json (`out` is the whole document; keys another metric
  // shares, like "collisions", are merged into, never replaced).
  virtual void to_json(nlohmann::json& out) const = 0;
};

// the robots a per-robot table lists: every robot the truth names (body or process) or a claim names
class RobotIds {
 public:
  void add(const TruthFrame& t) {
    for (const auto& b : t.bodies) {
      if (b.kind == BodyKind::kRobot) ids_.insert(b.robot_id);
    }
    for (const auto& r : t.robots) ids_.insert(r.robot_id);
  }
  void add(const ClaimSample& c) { ids_.insert(c.robot_id); }
  const std::set<std::uint32_t>& ids() const { return ids_; }

 private:
  std::set<std::uint32_t> ids_;
};

}  // namespace picket::monitor
