// coverage as CMOMMT means it, per intruder and mean: in_view (truth pixels in some camera), detected
// (some live robot's current claim has a sighting attributed to that body), followed (some live
// robot's current claim has that body as its target) and all_followed (every intruder followed at
// once); followed_measured and all_followed_measured count only targets the claim measured (a depth
// reading: within the camera's range), not those a robot drives toward from beyond it (bearing only).
// A frame is settled a few frames after its truth, when the claims deciding on it are in.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "picket/monitor/attribution.hpp"
#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

struct CoverageSettings {
  std::uint32_t min_visible_pixels{6};   // in_view from this many truth pixels
  std::uint64_t claim_stale_frames{16};  // a claim counts for this many frames after its own
  std::uint64_t settle_frames{32};       // frames waited for late claims before a frame is counted ...
  std::uint64_t max_settle_frames{1024};  // ... and, while an online robot's claims have not reached the
                                          // frame yet, up to this many (a live monitor can hear a robot's
                                          // first claims long after the truth of their frames)
  double camera_forward_m{0.05};         // camera ahead of the robot origin
};

struct IntruderCoverage {
  std::size_t in_view_frames{0};
  std::size_t detected_frames{0};
  std::size_t followed_frames{0};
  std::size_t followed_measured_frames{0};  // followed by a claim with a measured distance
  std::optional<double> first_in_view_s;   // first frame with truth pixels
  std::optional<double> first_detected_s;  // first frame some robot's claim saw it
  std::optional<double> first_followed_s;  // first frame some robot claimed it
};

struct CoverageSummary {
  std::size_t frames{0};                             // frames counted
  std::size_t all_followed_frames{0};                // frames with every intruder followed
  std::size_t all_followed_measured_frames{0};       // ... each by a claim with a measured distance
  std::map<std::string, IntruderCoverage> intruders;  // per intruder body
  double fraction(std::size_t n) const { return frames == 0 ? kNaN : static_cast<double>(n) / static_cast<double>(frames); }
  // mean over intruders of in_view / detected / followed fractions (NaN without intruders or frames)
  double mean_in_view() const;
  double mean_detected() const;
  double mean_followed() const;
  double mean_followed_measured() const;
  double all_followed() const { return fraction(all_followed_frames); }
  double all_followed_measured() const { return fraction(all_followed_measured_frames); }
};

class CoverageMetric : public Metric {
 public:
  CoverageMetric(const scenario::Scenario& scenario, const CoverageSettings& settings);
  void add_truth(const TruthFrame& frame) override;
  void add_matched_claim(const ClaimSample& claim, const TruthFrame& truth, const AttributedClaim& attributed) override;
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

  // everything so far, the unsettled frames included
  CoverageSummary summary() const;
  // mean over intruders of the fraction of frames in view so far (truth only: nothing to settle;
  // NaN before any frame or without intruders)
  double mean_in_view_so_far() const;
  // per frame, cumulative: in view per intruder and its mean (every frame so far), followed per
  // intruder by body (the unsettled frames included, as they stand)
  CoverageSeries cumulative_series() const;
  // per settled frame: time, mean detected and mean followed so far, all_followed so far
  const std::vector<std::array<double, 4>>& series() const { return series_; }

 private:
  struct Pending {
    std::uint64_t frame{0};
    double t_s{0.0};
    std::set<std::string> in_view;
    std::set<std::uint32_t> offline;  // robots the sim calls offline in this frame
    std::set<std::uint32_t> online;   // and online
  };
  // whether every robot online in the frame has a claim at or after it (so no claim deciding on it is
  // still on its way)
  bool claims_in_for(const Pending& p) const;
  struct Attributed {
    std::uint64_t frame{0};
    std::optional<std::string> target;
    bool target_measured{false};  // the claim measured its target's distance
    std::vector<std::string> sighted;
  };
  void settle(const Pending& p, CoverageSummary& into) const;
  void prune_claims();

  CoverageSettings settings_;
  std::vector<std::string> names_;
  std::deque<Pending> pending_;
  std::map<std::uint32_t, std::deque<Attributed>> claims_;  // per robot, by frame
  CoverageSummary settled_;
  std::vector<std::array<double, 4>> series_;
  // in view at once (it needs no claims): frames, per intruder frames so far, cumulative series
  std::size_t frames_now_{0};
  std::map<std::string, std::size_t> in_view_now_;
  CoverageSeries cumulative_;  // t_s, seen, mean_seen for every frame; followed for settled frames
};

}  // namespace picket::monitor
