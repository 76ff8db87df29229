#include "picket/sim/geometry2d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace picket::sim {

double wrap_angle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

double distance_to_footprint(const Footprint& footprint, double x_m, double y_m) {
  const double dx = x_m - footprint.x_m;
  const double dy = y_m - footprint.y_m;
  if (footprint.shape == scenario::Shape::kCylinder) {
    return std::max(0.0, std::hypot(dx, dy) - footprint.radius_m);
  }
  // into the box's own frame
  const double c = std::cos(footprint.yaw_rad);
  const double s = std::sin(footprint.yaw_rad);
  const double local_x = c * dx + s * dy;
  const double local_y = -s * dx + c * dy;
  const double out_x = std::max(0.0, std::abs(local_x) - footprint.half_x_m);
  const double out_y = std::max(0.0, std::abs(local_y) - footprint.half_y_m);
  return std::hypot(out_x, out_y);
}

bool circle_overlaps(const Footprint& footprint, double x_m, double y_m, double radius_m) {
  return distance_to_footprint(footprint, x_m, y_m) < radius_m;
}

bool circle_inside(const Rect& rect, double x_m, double y_m, double radius_m) {
  return x_m - radius_m >= rect.min_x_m && x_m + radius_m <= rect.max_x_m &&
         y_m - radius_m >= rect.min_y_m && y_m + radius_m <= rect.max_y_m;
}

}  // namespace picket::sim
