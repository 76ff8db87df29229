#include "picket/monitor/collision_metric.hpp"

#include <utility>

namespace picket::monitor {

CollisionMetric::CollisionMetric(std::function<CollisionType(const std::string&, const std::string&)> classify)
    : classify_(std::move(classify)) {}

void CollisionMetric::add_truth(const TruthFrame& t) {
  std::map<Pair, std::size_t> now;
  for (const auto& c : t.contacts) {
    if (c.a.empty() || c.b.empty() || c.a == c.b) continue;
    Pair p = c.a < c.b ? Pair{c.a, c.b} : Pair{c.b, c.a};
    if (now.contains(p)) continue;
    if (const auto it = ongoing_.find(p); it != ongoing_.end()) {
      auto& e = collisions_.episodes[it->second];
      e.last_frame = t.frame;
      e.end_s = t.t_s;
      now.emplace(std::move(p), it->second);
      continue;
    }
    CollisionEpisode e;
    e.a = p.a;
    e.b = p.b;
    e.type = classify_(p.a, p.b);
    e.first_frame = e.last_frame = t.frame;
    e.start_s = e.end_s = t.t_s;
    ++collisions_.by_type[static_cast<std::size_t>(e.type)];
    collisions_.episodes.push_back(std::move(e));
    now.emplace(std::move(p), collisions_.episodes.size() - 1);
  }
  ongoing_ = std::move(now);
}

void CollisionMetric::begin_segment(const TruthSegment& /*segment*/) {
  ongoing_.clear();  // the old world's contacts ended with it; the same pair touching again is a new one
}

void CollisionMetric::summarise(RunSummary& into) const { into.collisions = collisions_; }

void CollisionMetric::to_json(nlohmann::json& out) const {
  nlohmann::json& col = out["collisions"];
  col["total"] = collisions_.total();
  for (std::size_t i = 0; i < kCollisionTypes; ++i) {
    col[collision_type_name(static_cast<CollisionType>(i))] = collisions_.by_type[i];
  }
  nlohmann::json episodes = nlohmann::json::array();
  for (const auto& e : collisions_.episodes) {
    episodes.push_back({{"a", e.a}, {"b", e.b}, {"type", collision_type_name(e.type)}, {"start_s", e.start_s},
                        {"end_s", e.end_s}, {"frames", e.last_frame - e.first_frame + 1}});
  }
  col["episodes"] = episodes;
}

}  // namespace picket::monitor
