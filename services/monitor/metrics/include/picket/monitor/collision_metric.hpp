// collisions: a pair of bodies touching over consecutive truth frames is one episode, counted per type
// (robot-obstacle, -wall, -robot, -intruder; contacts without a robot are "other", not the fleet's);
// metrics.json "collisions" (total, per type, episodes)
#pragma once

#include <functional>
#include <map>
#include <string>
#include <tuple>

#include "picket/monitor/metric.hpp"
#include "picket/monitor/run_summary.hpp"

namespace picket::monitor {

class CollisionMetric : public Metric {
 public:
  // `classify` says what a contact between two body names is.
  explicit CollisionMetric(std::function<CollisionType(const std::string&, const std::string&)> classify);
  void add_truth(const TruthFrame& frame) override;
  void begin_segment(const TruthSegment& segment) override;
  void summarise(RunSummary& into) const override;
  void to_json(nlohmann::json& out) const override;

  const CollisionSummary& collisions() const { return collisions_; }

 private:
  struct Pair {
    std::string a;
    std::string b;
    bool operator<(const Pair& o) const { return std::tie(a, b) < std::tie(o.a, o.b); }
  };
  std::function<CollisionType(const std::string&, const std::string&)> classify_;
  CollisionSummary collisions_;
  std::map<Pair, std::size_t> ongoing_;  // pair -> episode index, touching in the previous frame
};

}  // namespace picket::monitor
