// obstacles in the depth image: per band of columns, the nearest reading that is not the floor,
// as a point in the robot frame (the camera sees what the sonars miss at oblique incidence)
#pragma once

#include <vector>

#include "picket/robot/image_view.hpp"

namespace picket::robot {

// where the camera is and what counts
struct DepthObstacleConfig {
  double camera_height_m{0.32};   // optical centre above the floor (scenario camera.mount_height_m)
  double camera_forward_m{0.05};  // ahead of the robot origin (camera.mount_forward_m)
  double min_height_m{0.06};      // a reading lower above the floor than this is the floor
  double max_range_m{2.5};        // farther readings are not obstacles
  int band_px{8};                 // columns per band (one point per band)
};

// a point in the robot frame, metres
struct DepthPoint {
  double x_m{0.0};  // ahead
  double y_m{0.0};  // left
};

// Fills `out` with one point per band of columns that has an obstacle reading (square pixels:
// fy = fx, principal row at the image centre). Nothing when the view has no depth or intrinsics.
void depth_obstacle_points(const ImageView& image, const DepthObstacleConfig& config, std::vector<DepthPoint>& out);

}  // namespace picket::robot
