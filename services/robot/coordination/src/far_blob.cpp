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

bool far_blob_yielded(const FarBlob& blob, const WorldPoint& camera, double yaw_rad, std::uint32_t self_id,
                      std::span<const FarClaim> claims, const FarBlobConfig& config) {
  if (!std::isfinite(blob.bearing_rad) || !std::isfinite(yaw_rad)) return false;
  const double a1 = yaw_rad + blob.bearing_rad;
  const double u1x = std::cos(a1);
  const double u1y = std::sin(a1);
  for (const FarClaim& c : claims) {
    if (c.robot_id == self_id || c.colour != blob.colour || !std::isfinite(c.world_bearing_rad) ||
        !std::isfinite(c.camera.x_m) || !std::isfinite(c.camera.y_m)) {
      continue;
    }
    const double u2x = std::cos(c.world_bearing_rad);
    const double u2y = std::sin(c.world_bearing_rad);
    const double dx = c.camera.x_m - camera.x_m;  // from my camera to theirs
    const double dy = c.camera.y_m - camera.y_m;
    const double cross = u1x * u2y - u1y * u2x;
    // how much nearer the blob the teammate is (positive: nearer than me)
    double nearer_m = 0.0;
    if (std::abs(cross) < std::sin(config.parallel_rad)) {
      // side by side: the same way, close sideways; the one farther along the ray is nearer
      if (u1x * u2x + u1y * u2y <= 0.0) continue;
      if (std::abs(u1x * dy - u1y * dx) > config.lane_m) continue;
      nearer_m = u1x * dx + u1y * dy;
    } else {
      // my ray at s, theirs at t: the point both look at
      const double s = (dx * u2y - dy * u2x) / cross;
      const double t = (dx * u1y - dy * u1x) / cross;
      if (s < config.ray_min_m || t < config.ray_min_m || s > config.ray_max_m || t > config.ray_max_m) continue;
      nearer_m = s - t;
    }
    if (nearer_m > config.tie_m) return true;
    if (std::abs(nearer_m) <= config.tie_m && c.robot_id < self_id) return true;
  }
  return false;
}

std::optional<std::size_t> far_blob_to_approach(std::span<const FarBlob> blobs, const WorldPoint& camera,
                                                double yaw_rad, std::span<const KnownTarget> known,
                                                const FarBlobConfig& config, std::uint32_t self_id,
                                                std::span<const FarClaim> claims) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    if (!std::isfinite(blobs[i].bearing_rad)) continue;
    if (far_blob_explained(blobs[i], camera, yaw_rad, known, config)) continue;
    if (far_blob_yielded(blobs[i], camera, yaw_rad, self_id, claims, config)) continue;
    if (!best || blobs[i].pixels > blobs[*best].pixels) best = i;
  }
  return best;
}

}  // namespace picket::robot
