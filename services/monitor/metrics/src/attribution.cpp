#include "picket/monitor/attribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace picket::monitor {
namespace {

double wrap_pi(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

bool same_colour(const scenario::Color& a, const scenario::Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

IntruderClasses::IntruderClasses(const scenario::Scenario& sc) {
  for (const auto& named : sc.intruders) {
    auto& bodies = by_class_[named.name];
    for (const auto& other : sc.intruders) {
      if (other.name == named.name || same_colour(other.color, named.color)) bodies.push_back(other.name);
    }
  }
}

std::vector<std::string> IntruderClasses::bodies_of(const std::string& class_name) const {
  const auto it = by_class_.find(class_name);
  return it == by_class_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<std::string> attribute_sighting(const IntruderClasses& classes, const TruthFrame& truth,
                                              std::uint32_t robot_id, double camera_forward_m,
                                              const std::string& class_name, double bearing_rad, double distance_m,
                                              const AttributionGate& gate) {
  const BodySample* robot = nullptr;
  for (const auto& b : truth.bodies) {
    if (b.kind == BodyKind::kRobot && b.robot_id == robot_id) robot = &b;
  }
  const std::vector<std::string> names = classes.bodies_of(class_name);
  // without geometry (no pose in the truth, or no bearing) only an unambiguous class is attributed
  if (robot == nullptr || !std::isfinite(bearing_rad)) {
    return names.size() == 1 ? std::optional<std::string>(names.front()) : std::nullopt;
  }
  std::vector<const BodySample*> candidates;
  for (const auto& b : truth.bodies) {
    if (b.kind != BodyKind::kIntruder) continue;
    if (names.empty() || std::find(names.begin(), names.end(), b.name) != names.end()) candidates.push_back(&b);
  }
  if (candidates.empty()) return std::nullopt;
  const double cam_x = robot->x_m + camera_forward_m * std::cos(robot->yaw_rad);
  const double cam_y = robot->y_m + camera_forward_m * std::sin(robot->yaw_rad);
  const BodySample* best = nullptr;
  double best_score = INFINITY;
  for (const BodySample* b : candidates) {
    const double dx = b->x_m - cam_x;
    const double dy = b->y_m - cam_y;
    const double d = std::hypot(dx, dy);
    const double bearing_true = wrap_pi(std::atan2(dy, dx) - robot->yaw_rad);
    const double bearing_error = std::abs(wrap_pi(bearing_true - bearing_rad));
    const double half_width = d > 1e-6 ? std::atan(gate.body_radius_m / d) : std::numbers::pi;
    if (bearing_error > gate.bearing_rad + half_width) continue;
    double score = bearing_error / std::max(gate.bearing_rad, 1e-6);
    if (std::isfinite(distance_m)) {
      const double distance_error = std::abs(distance_m - std::max(d - gate.depth_offset_m, 0.0));
      const double allowed = gate.distance_m + gate.distance_fraction * d;
      if (distance_error > allowed) continue;
      score += distance_error / allowed;
    }
    if (score < best_score) {
      best_score = score;
      best = b;
    }
  }
  return best == nullptr ? std::nullopt : std::optional<std::string>(best->name);
}

AttributedClaim attribute_claim(const IntruderClasses& classes, const TruthFrame& truth, const ClaimSample& c,
                                double camera_forward_m, const AttributionGate& gate) {
  AttributedClaim out;
  for (const auto& s : c.sightings) {
    const auto body = attribute_sighting(classes, truth, c.robot_id, camera_forward_m, s.intruder, s.bearing_rad,
                                         s.distance_m, gate);
    out.sightings.push_back(body);
    if (body && std::find(out.sighted.begin(), out.sighted.end(), *body) == out.sighted.end()) {
      out.sighted.push_back(*body);
    }
  }
  if (!c.target.empty()) {
    out.target = attribute_sighting(classes, truth, c.robot_id, camera_forward_m, c.target, c.target_bearing_rad,
                                    c.target_distance_m, gate);
  }
  return out;
}

}  // namespace picket::monitor
