// a blob seen only from beyond depth range has a bearing and no position: it is an intruder the
// fleet already knows when a known track lies along that bearing; otherwise a robot with no
// follower's role drives toward it until depth places it and the assignment rule can hand it out
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "picket/robot/fleet_view.hpp"

namespace picket::robot {

// one blob of the camera image without a depth reading
struct FarBlob {
  std::string colour;         // its colour class
  double bearing_rad{0.0};    // of its centre, + = left, in the robot's frame
  double half_width_rad{0.0}; // half its angular width (>= 0)
  int pixels{0};              // its size, to prefer the larger of several
};

// a known intruder: colour and (predicted) position in the arena frame
struct KnownTarget {
  std::string colour;
  WorldPoint at;
};

struct FarBlobConfig {
  double bearing_tolerance_rad{0.08};  // beyond the blob's own width, a track this far off its bearing explains it
  double position_error_m{1.0};        // a track's position is this uncertain: nearer tracks get more angle
  double memory_s{8.0};                // an unexplained far blob out of view (avoidance turned away) is still
                                       // driven toward, by its last world bearing, this long
};

// true when a known target of the blob's colour lies along its bearing, seen from the camera at
// `camera` facing `yaw_rad`: within the blob's half width plus the tolerance plus the angle the
// target's position error subtends at its distance
bool far_blob_explained(const FarBlob& blob, const WorldPoint& camera, double yaw_rad,
                        std::span<const KnownTarget> known, const FarBlobConfig& config);

// the blob (index into `blobs`) a robot without a follower's role approaches: the largest that
// no known target explains (ties: the first); nullopt when every blob is explained
std::optional<std::size_t> far_blob_to_approach(std::span<const FarBlob> blobs, const WorldPoint& camera,
                                                double yaw_rad, std::span<const KnownTarget> known,
                                                const FarBlobConfig& config);

}  // namespace picket::robot
