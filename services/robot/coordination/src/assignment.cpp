// greedy rounds over (cost, robot id, target index): one follower per target first, then backups
#include "picket/robot/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace picket::robot {

std::vector<std::optional<std::size_t>> assign_targets(std::span<const Agent> agents,
                                                        std::span<const WorldPoint> targets,
                                                        const AssignmentConfig& config) {
  struct Pair {
    double cost;
    double distance;
    std::uint32_t robot;
    std::size_t agent;
    std::size_t target;
  };
  std::vector<Pair> pairs;
  pairs.reserve(agents.size() * targets.size());
  for (std::size_t a = 0; a < agents.size(); ++a) {
    const Agent& agent = agents[a];
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const double d = std::hypot(targets[t].x_m - agent.at.x_m, targets[t].y_m - agent.at.y_m);
      double cost = d;
      if (std::find(agent.sees.begin(), agent.sees.end(), t) == agent.sees.end()) cost += config.unseen_penalty_m;
      if (agent.following) {
        // its current target is the one nearest its claimed position, within same_target_m
        std::size_t nearest = targets.size();
        double nearest_d = config.same_target_m;
        for (std::size_t k = 0; k < targets.size(); ++k) {
          const double dk = std::hypot(targets[k].x_m - agent.following->x_m, targets[k].y_m - agent.following->y_m);
          if (dk <= nearest_d) {
            nearest_d = dk;
            nearest = k;
          }
        }
        if (nearest == t) cost -= config.hysteresis_m;
      }
      pairs.push_back({cost, d, agent.id, a, t});
    }
  }
  // costs are compared at millimetre resolution so that tiny float differences between robots'
  // views do not decide, and exact ties go to the lower robot id, then the earlier target
  auto rounded = [](double c) { return std::llround(c * 1000.0); };
  std::sort(pairs.begin(), pairs.end(), [&](const Pair& x, const Pair& y) {
    return std::make_tuple(rounded(x.cost), x.robot, x.target) < std::make_tuple(rounded(y.cost), y.robot, y.target);
  });
  std::vector<std::optional<std::size_t>> out(agents.size());
  std::vector<int> followers(targets.size(), 0);
  for (int round = 1; round <= std::max(1, config.max_followers); ++round) {
    for (const Pair& p : pairs) {
      if (out[p.agent] || followers[p.target] >= round) continue;
      if (round > 1 && p.distance > config.backup_max_m) continue;
      out[p.agent] = p.target;
      ++followers[p.target];
    }
  }
  return out;
}

}  // namespace picket::robot
