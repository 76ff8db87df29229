// a blob seen only from beyond depth range has a bearing and no position: it is an intruder the
// fleet already knows when a known track lies along that bearing; otherwise a robot with no
// follower's role drives toward it until depth places it and the assignment rule can hand it out.
// Its claim names the blob (colour and bearing, no distance), so teammates that see the same far
// blob (their rays meet beyond depth range, or run side by side) leave it to the one nearer it.
#pragma once

#include <cstdint>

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

// a teammate driving toward a far blob, from its claim: where its camera is and which way it looks
struct FarClaim {
  std::uint32_t robot_id{0};
  std::string colour;
  WorldPoint camera;             // arena frame
  double world_bearing_rad{0.0}; // of the blob, arena frame
};

struct FarBlobConfig {
  double bearing_tolerance_rad{0.08};  // beyond the blob's own width, a track this far off its bearing explains it
  double position_error_m{1.0};        // a track's position is this uncertain: nearer tracks get more angle
  double memory_s{8.0};                // an unexplained far blob out of view (avoidance turned away) is still
                                       // driven toward, by its last world bearing, this long
  double ray_min_m{4.0};     // two robots' rays at one far blob meet at least this far ahead of both
  double ray_max_m{60.0};    // and at most this far (farther: bearing noise, not one blob)
  double parallel_rad{0.06}; // rays closer than this in angle run side by side: one blob when ...
  double lane_m{1.5};        // ... they are this close sideways
  double tie_m{0.5};         // nearer by less than this: the lower robot id keeps the blob
};

// true when a known target of the blob's colour lies along its bearing, seen from the camera at
// `camera` facing `yaw_rad`: within the blob's half width plus the tolerance plus the angle the
// target's position error subtends at its distance
bool far_blob_explained(const FarBlob& blob, const WorldPoint& camera, double yaw_rad,
                        std::span<const KnownTarget> known, const FarBlobConfig& config);

// true when a teammate's far claim points at the same blob (its colour; the two rays meet between
// ray_min_m and ray_max_m ahead of both, or run side by side within lane_m) and that teammate is
// nearer the blob (by more than tie_m; within it the lower id): this robot leaves the blob to it.
// The rule is the same on every robot, so of two robots on one far blob exactly one keeps it.
bool far_blob_yielded(const FarBlob& blob, const WorldPoint& camera, double yaw_rad, std::uint32_t self_id,
                      std::span<const FarClaim> claims, const FarBlobConfig& config);

// the blob (index into `blobs`) a robot without a follower's role approaches: the largest that
// no known target explains and no nearer teammate drives toward (ties: the first); nullopt when
// every blob is explained or taken
std::optional<std::size_t> far_blob_to_approach(std::span<const FarBlob> blobs, const WorldPoint& camera,
                                                double yaw_rad, std::span<const KnownTarget> known,
                                                const FarBlobConfig& config, std::uint32_t self_id = 0,
                                                std::span<const FarClaim> claims = {});

}  // namespace picket::robot
