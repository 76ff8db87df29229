// greedy rounds over (cost, robot id, target index): one follower per target first, then backups,
// then the unbacked targets watched by the nearest backup; and where a backup stands
#include "picket/robot/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

namespace picket::robot {
namespace {

double dist(const WorldPoint& a, const WorldPoint& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

}  // namespace

std::vector<Role> assign_roles(std::span<const Agent> agents, std::span<const WorldPoint> targets,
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
    // its current target is the one nearest its claimed position, within same_target_m
    std::size_t current = targets.size();
    if (agent.following) {
      double nearest_d = config.same_target_m;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const double dk = dist(targets[k], *agent.following);
        if (dk <= nearest_d) {
          nearest_d = dk;
          current = k;
        }
      }
    }
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const double d = dist(targets[t], agent.at);
      double cost = d;
      if (std::find(agent.sees.begin(), agent.sees.end(), t) == agent.sees.end()) cost += config.unseen_penalty_m;
      if (current == t) cost -= config.hysteresis_m;
      pairs.push_back({cost, d, agent.id, a, t});
    }
  }
  // costs are compared at millimetre resolution so that tiny float differences between robots'
  // views do not decide, and exact ties go to the lower robot id, then the earlier target
  auto rounded = [](double c) { return std::llround(c * 1000.0); };
  std::sort(pairs.begin(), pairs.end(), [&](const Pair& x, const Pair& y) {
    return std::make_tuple(rounded(x.cost), x.robot, x.target) < std::make_tuple(rounded(y.cost), y.robot, y.target);
  });
  std::vector<Role> out(agents.size());
  std::vector<int> robots_on(targets.size(), 0);
  for (int round = 1; round <= std::max(1, config.max_followers); ++round) {
    for (const Pair& p : pairs) {
      if (out[p.agent].target || robots_on[p.target] >= round) continue;
      if (round > 1 && p.distance > config.backup_max_m) continue;
      out[p.agent].target = p.target;
      out[p.agent].backup = round > 1;
      if (round > 1) out[p.agent].watch.push_back(p.target);
      ++robots_on[p.target];
    }
  }
  // a target with its follower only is watched by the nearest backup (ties: lower id) whose
  // watched targets are all within watch_span_m of it: a backup can keep several in view
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (robots_on[t] != 1) continue;
    std::optional<std::size_t> best;
    double best_d = 0.0;
    for (std::size_t a = 0; a < agents.size(); ++a) {
      if (!out[a].backup) continue;
      const bool fits = std::all_of(out[a].watch.begin(), out[a].watch.end(),
                                    [&](std::size_t w) { return dist(targets[w], targets[t]) <= config.watch_span_m; });
      if (!fits) continue;
      const long d = std::llround(dist(agents[a].at, targets[t]) * 1000.0);
      const long bd = std::llround(best_d * 1000.0);
      if (!best || d < bd || (d == bd && agents[a].id < agents[*best].id)) {
        best = a;
        best_d = dist(agents[a].at, targets[t]);
      }
    }
    if (best) out[*best].watch.push_back(t);
  }
  return out;
}

std::vector<std::optional<std::size_t>> assign_targets(std::span<const Agent> agents,
                                                        std::span<const WorldPoint> targets,
                                                        const AssignmentConfig& config) {
  std::vector<std::optional<std::size_t>> out;
  for (const Role& r : assign_roles(agents, targets, config)) out.push_back(r.target);
  return out;
}

WatchGoal watch_goal(const WorldPoint& self, std::span<const WorldPoint> watched, std::optional<WorldPoint> follower,
                     const WatchConfig& config) {
  WatchGoal out;
  if (watched.empty()) return {self, self};
  if (watched.size() == 1) {
    const WorldPoint a = watched[0];
    double ux = self.x_m - a.x_m;
    double uy = self.y_m - a.y_m;
    double n = std::hypot(ux, uy);
    if (n < 1e-6) {
      ux = 1.0;
      uy = 0.0;
      n = 1.0;
    }
    double angle = std::atan2(uy, ux);
    if (follower) {
      // turned away from the follower's side, toward the robot's own
      const double f = std::atan2(follower->y_m - a.y_m, follower->x_m - a.x_m);
      const double rel = std::remainder(angle - f, 2.0 * std::numbers::pi);
      if (std::abs(rel) < config.min_separation_rad) angle = f + (rel >= 0.0 ? 1.0 : -1.0) * config.min_separation_rad;
    }
    out.look_at = a;
    out.stand = {a.x_m + config.distance_m * std::cos(angle), a.y_m + config.distance_m * std::sin(angle)};
    return out;
  }
  // the longest axis of the watched set, viewed square-on from the robot's side
  std::size_t i0 = 0;
  std::size_t j0 = 1;
  for (std::size_t i = 0; i < watched.size(); ++i) {
    for (std::size_t j = i + 1; j < watched.size(); ++j) {
      if (dist(watched[i], watched[j]) > dist(watched[i0], watched[j0])) {
        i0 = i;
        j0 = j;
      }
    }
  }
  WorldPoint c{0.0, 0.0};
  for (const WorldPoint& p : watched) {
    c.x_m += p.x_m / static_cast<double>(watched.size());
    c.y_m += p.y_m / static_cast<double>(watched.size());
  }
  const double len = std::max(dist(watched[i0], watched[j0]), 1e-6);
  const double ex = (watched[j0].x_m - watched[i0].x_m) / len;
  const double ey = (watched[j0].y_m - watched[i0].y_m) / len;
  double nx = -ey;
  double ny = ex;
  if (nx * (self.x_m - c.x_m) + ny * (self.y_m - c.y_m) < 0.0) {
    nx = -nx;
    ny = -ny;
  }
  // standing at c + D n and facing c, a target p is seen at atan(|(p-c).e| / (D - (p-c).n))
  const double t = std::tan(config.half_view_rad);
  double d = 0.0;
  for (const WorldPoint& p : watched) {
    const double along = (p.x_m - c.x_m) * ex + (p.y_m - c.y_m) * ey;
    const double toward = (p.x_m - c.x_m) * nx + (p.y_m - c.y_m) * ny;
    d = std::max({d, toward + std::abs(along) / t, toward + config.distance_m});
  }
  d = std::min(d, config.max_distance_m);
  out.look_at = c;
  out.stand = {c.x_m + d * nx, c.y_m + d * ny};
  return out;
}

}  // namespace picket::robot
