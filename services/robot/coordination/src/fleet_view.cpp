// placing a sighting in the arena frame
#include "picket/robot/fleet_view.hpp"

#include <algorithm>
#include <cmath>

namespace picket::robot {

std::optional<WorldPoint> place_sighting(double x_m, double y_m, double yaw_rad, double distance_m, double bearing_rad,
                                         double camera_forward_m, double centre_offset_m) {
  if (!std::isfinite(distance_m) || !std::isfinite(bearing_rad) || !std::isfinite(x_m) || !std::isfinite(y_m) ||
      !std::isfinite(yaw_rad)) {
    return std::nullopt;
  }
  const double cx = x_m + camera_forward_m * std::cos(yaw_rad);
  const double cy = y_m + camera_forward_m * std::sin(yaw_rad);
  // the depth image gives the distance along the optical axis: the ray is longer by 1 / cos(bearing)
  const double along = distance_m / std::max(std::cos(bearing_rad), 0.2) + centre_offset_m;
  return WorldPoint{cx + along * std::cos(yaw_rad + bearing_rad), cy + along * std::sin(yaw_rad + bearing_rad)};
}

}  // namespace picket::robot
