// explaining far blobs by the known tracks
#include "picket/robot/far_blob.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace picket::robot {

bool far_blob_explained(const FarBlob& blob, const WorldPoint& camera, double yaw_rad,
                        std::span<const KnownTarget> known, const FarBlobConfig& config) {
  if (!std::isfinite(blob.bearing_rad)) return false;
  for (const KnownTarget& k : known) {
    if (k.colour != blob.colour) continue;
    const double dx = k.at.x_m - camera.x_m;
    const double dy = k.at.y_m - camera.y_m;
    const double d = std::hypot(dx, dy);
    if (!std::isfinite(d)) continue;
    const double bearing = std::remainder(std::atan2(dy, dx) - yaw_rad, 2.0 * std::numbers::pi);
    const double off = std::abs(std::remainder(bearing - blob.bearing_rad, 2.0 * std::numbers::pi));
    // a target at the camera (d near 0) subtends any angle: explained
    const double slack = std::max(0.0, blob.half_width_rad) + config.bearing_tolerance_rad +
                         std::atan2(config.position_error_m, std::max(d, 1e-6));
    if (off <= slack) return true;
  }
  return false;
}

std::optional<std::size_t> far_blob_to_approach(std::span<const FarBlob> blobs, const WorldPoint& camera,
                                                double yaw_rad, std::span<const KnownTarget> known,
                                                const FarBlobConfig& config) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    if (!std::isfinite(blobs[i].bearing_rad)) continue;
    if (far_blob_explained(blobs[i], camera, yaw_rad, known, config)) continue;
    if (!best || blobs[i].pixels > blobs[*best].pixels) best = i;
  }
  return best;
}

}  // namespace picket::robot
