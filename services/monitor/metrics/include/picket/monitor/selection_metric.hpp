// target choice (our Tables 2-3): each claim with a target, matched to the truth of its frame, is
// judged among the intruders that robot detected (its sightings, attributed by body) and truly has in
// view: does it follow the truly nearest (within selection_tie_m)? First and last contested choice per
// robot; metrics.json "selection_agreement"
#pragma once

#include <map>
#include <optional>

#include "picket/monitor/attribution.hpp"
#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

struct SelectionSettings {
  std::uint32_t min_visible_pixels{6};  // truly in view from this many pixels
  double selection_tie_m{0.2};          // true distances closer than this count as a tie
  double camera_forward_m{0.05};        // camera ahead of the robot origin
};

class SelectionMetric : public Metric {
 public:
  SelectionMetric(const scenario::Scenario& scenario, const SelectionSettings& settings);
  void add_truth(const TruthFrame& frame) override { ids_.add(frame); }
  void add_claim(const ClaimSample& claim) override;
  void add_matched_claim(const ClaimSample& claim, const TruthFrame& truth, const AttributedClaim& attributed) override;
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

 private:
  struct State {
    SelectionCounts counts;
    std::size_t received{0};  // claims received; those never matched are `unmatched`
    std::size_t matched{0};
    std::optional<ChoiceSnapshot> first_choice;
    std::optional<ChoiceSnapshot> last_choice;
  };
  SelectionCounts counts_of(const State& s) const;

  SelectionSettings settings_;
  RobotIds ids_;
  std::map<std::uint32_t, State> robots_;
};

}  // namespace picket::monitor
