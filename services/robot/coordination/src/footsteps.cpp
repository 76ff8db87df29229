// teammates' footsteps and progress along one of them
#include "picket/robot/footsteps.hpp"

#include <algorithm>
#include <cmath>

namespace picket::robot {
namespace {
double dist(const WorldPoint& a, const WorldPoint& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }
}  // namespace

void Footsteps::record(std::uint32_t robot, double t_s, const WorldPoint& at) {
  if (!std::isfinite(t_s) || !std::isfinite(at.x_m) || !std::isfinite(at.y_m)) return;
  std::vector<Step>& steps = trails_[robot];
  if (!steps.empty() && t_s < steps.back().t_s) steps.clear();  // the clock went back: another run
  if (!steps.empty() && dist(steps.back().at, at) < config_.spacing_m) return;
  steps.push_back({at, t_s});
  const auto keep = static_cast<std::size_t>(std::max(config_.max_steps, 1));
  if (steps.size() > keep) steps.erase(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() - keep));
}

std::span<const Step> Footsteps::trail(std::uint32_t robot) const {
  const auto it = trails_.find(robot);
  if (it == trails_.end()) return {};
  return it->second;
}

std::size_t Footsteps::steps_until(std::uint32_t robot, double t_s) const {
  const std::span<const Step> steps = trail(robot);
  const auto after = std::upper_bound(steps.begin(), steps.end(), t_s, [](double t, const Step& s) { return t < s.t_s; });
  return static_cast<std::size_t>(after - steps.begin());
}

std::optional<TrailGoal> trail_goal(std::span<const Step> trail, std::size_t end, const WorldPoint& self,
                                    std::optional<std::size_t> from_index, const FootstepsConfig& config) {
  end = std::min(end, trail.size());
  if (end == 0) return std::nullopt;
  std::size_t first = 0;
  std::size_t last = end - 1;  // inclusive
  if (from_index) {
    first = std::min(*from_index, end - 1);
    // only a window ahead: a trail that comes back near itself must not make the robot skip a loop
    double along = 0.0;
    last = first;
    while (last + 1 < end && along < config.window_m) {
      along += dist(trail[last].at, trail[last + 1].at);
      ++last;
    }
  }
  std::size_t index = first;
  double best = dist(trail[first].at, self);
  for (std::size_t i = first + 1; i <= last; ++i) {
    const double d = dist(trail[i].at, self);
    if (d < best) {
      best = d;
      index = i;
    }
  }
  TrailGoal out;
  out.index = index;
  // the goal: look_ahead_m along the trail beyond the robot's footstep (or its end)
  std::size_t k = index;
  double along = 0.0;
  while (k + 1 < end && along < config.look_ahead_m) {
    along += dist(trail[k].at, trail[k + 1].at);
    ++k;
  }
  out.goal = trail[k].at;
  out.arrived = dist(self, trail[end - 1].at) <= config.arrive_m;
  return out;
}

WorldPoint FootstepRoute::update(double t_s, std::uint64_t errand, const WorldPoint& self, const WorldPoint& goal,
                                 std::uint32_t guide_id, std::span<const Step> guide, std::size_t guide_end) {
  const double d = dist(self, goal);
  if (!errand_ || *errand_ != errand || t_s < best_t_s_) {
    errand_ = errand;
    best_m_ = d;
    best_t_s_ = t_s;
    on_trail_ = false;
    index_.reset();
  }
  if (d <= best_m_ - config_.stall_progress_m) {
    best_m_ = d;
    best_t_s_ = t_s;
  }
  if (!on_trail_ && t_s - best_t_s_ >= config_.stall_s && guide_end > 0 && d > config_.min_distance_m) {
    on_trail_ = true;
    guide_id_ = guide_id;
    index_.reset();
  }
  if (!on_trail_) return goal;
  if (guide_id != guide_id_) {  // someone else saw it since: their footsteps lead there now
    guide_id_ = guide_id;
    index_.reset();
  }
  const std::optional<TrailGoal> g = trail_goal(guide, guide_end, self, index_, config_);
  if (!g || g->arrived) {
    // at the end of the footsteps (the place was in view from there): straight on, and a new
    // stall may take the footsteps again
    on_trail_ = false;
    index_.reset();
    best_m_ = d;
    best_t_s_ = t_s;
    return goal;
  }
  index_ = g->index;
  return g->goal;
}

}  // namespace picket::robot
