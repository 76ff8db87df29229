// time in contact and robots that stopped making progress: collisions.contact_s per type (seconds of
// touching, summed over pairs), and per robot stuck.wedged_s: seconds inside 10 s windows in which it
// moved less than 0.3 m while online and not deliberately holding at a standoff (claim mode stop with
// a target)
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <vector>
#include <string>

#include "picket/monitor/metric.hpp"

namespace picket::monitor {

struct StuckSettings {
  double window_s{10.0};    // the window a robot must stay put for
  double min_motion_m{0.3};  // moving less than this over the window is "wedged"
};

struct RobotStuck {
  double wedged_s{0.0};     // seconds in wedged windows (their union)
  std::size_t episodes{0};  // separate wedged stretches
  double first_wedged_s{kNaN};  // start of the first
};

class StuckMetric : public Metric {
 public:
  // `classify` says what a contact between two body names is, as an index into `type_names`.
  StuckMetric(const StuckSettings& settings, std::function<std::size_t(const std::string&, const std::string&)> classify,
              std::vector<std::string> type_names);
  void add_truth(const TruthFrame& frame) override;
  void add_claim(const ClaimSample& claim) override;
  void to_json(nlohmann::json& out) const override;

  // seconds of touching per collision type (index as CollisionType)
  const std::vector<double>& contact_s() const { return contact_s_; }
  const std::map<std::uint32_t, RobotStuck>& robots() const { return robots_; }
  // robots wedged at least once
  std::size_t wedged_robots() const;
  // per robot, each change of state: (sim time, 1 wedged / 0 not) (for the plots)
  const std::map<std::uint32_t, std::vector<std::array<double, 2>>>& wedged_changes() const { return series_; }

 private:
  struct Sample {
    double t_s;
    double x_m;
    double y_m;
    bool excused;  // holding at a standoff, or offline: not wedged whatever it does
  };
  struct Track {
    std::deque<Sample> window;
    double counted_until_s{-INFINITY};  // wedged time is counted up to here
    bool wedged{false};
  };

  StuckSettings settings_;
  std::function<std::size_t(const std::string&, const std::string&)> classify_;
  std::vector<std::string> type_names_;
  std::vector<double> contact_s_;
  std::optional<double> last_t_s_;
  std::map<std::uint32_t, ClaimSample> latest_;  // newest claim per robot
  std::map<std::uint32_t, Track> tracks_;
  std::map<std::uint32_t, RobotStuck> robots_;
  std::map<std::uint32_t, std::vector<std::array<double, 2>>> series_;
};

}  // namespace picket::monitor
