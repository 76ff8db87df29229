// one pass over the depth image below the horizon band
#include "picket/robot/depth_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace picket::robot {

void depth_obstacle_points(const ImageView& image, const DepthObstacleConfig& config, std::vector<DepthPoint>& out) {
  out.clear();
  if (!image.valid() || image.depth_mm == nullptr || !image.has_intrinsics() || config.band_px <= 0) return;
  const int width = image.width_px;
  const int height = image.height_px;
  const double f = image.fx_px;
  const double cy = 0.5 * height;
  const auto max_mm = static_cast<unsigned>(config.max_range_m * 1000.0);
  for (int band = 0; band * config.band_px < width; ++band) {
    const int x0 = band * config.band_px;
    const int x1 = std::min(width, x0 + config.band_px);
    unsigned best = 0;
    for (int y = 0; y < height; ++y) {
      // a reading z on row y is at height h - z * tan(angle below the horizon) above the floor
      const double tan_down = (y + 0.5 - cy) / f;
      const double limit_m = tan_down > 1e-6 ? (config.camera_height_m - config.min_height_m) / tan_down : 1e9;
      const auto limit_mm = static_cast<unsigned>(std::min(limit_m * 1000.0, static_cast<double>(max_mm)));
      const std::uint16_t* row = image.depth_mm + static_cast<std::ptrdiff_t>(y) * width;
      for (int x = x0; x < x1; ++x) {
        const unsigned z = row[x];
        if (z != 0 && z < limit_mm && (best == 0 || z < best)) best = z;
      }
    }
    if (best == 0) continue;
    const double z_m = best / 1000.0;
    const double column = 0.5 * (x0 + x1) - 0.5;
    const double tan_left = (image.cx_px - (column + 0.5)) / f;
    out.push_back({config.camera_forward_m + z_m, z_m * tan_left});
  }
}

}  // namespace picket::robot
