// what a robot knows of its teammates: their last claims, as plain values (no DDS)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace picket::robot {

// a position in the arena (odometry) frame, metres
struct WorldPoint {
  double x_m{0.0};
  double y_m{0.0};
};

// one intruder one robot sees, placed in the arena frame
struct SeenIntruder {
  std::string colour;       // its colour class
  WorldPoint at;            // estimated centre
  double sim_time_s{0.0};   // when it was seen
  std::uint32_t seer{0};    // by whom
};

// one blob in a teammate's claim, as it measured it
struct PeerSighting {
  std::string colour;       // colour class
  double distance_m{0.0};   // camera to the blob (NaN: no depth reading)
  double bearing_rad{0.0};  // + = left, in the teammate's frame (NaN: unknown)
};

// a teammate's last claim
struct PeerClaim {
  std::uint32_t robot_id{0};           // who
  double sim_time_s{0.0};              // the sim time of the frame it decided on
  bool has_pose{false};                // its pose below is valid
  double x_m{0.0};                     // its odometry pose
  double y_m{0.0};
  double yaw_rad{0.0};
  bool active{true};                   // false when failsafe (not driving: no follower, no obstacle model)
  bool following{false};               // pursuing or at the standoff of `target`
  std::string target;                  // colour class of its target; empty for none
  double target_distance_m{0.0};       // its target's distance (NaN: unknown)
  double target_bearing_rad{0.0};      // and bearing (NaN: unknown)
  std::vector<PeerSighting> sightings; // every blob it sees
};

// Places a blob at `distance_m` (depth of its near face along the optical axis) and `bearing_rad`
// from a robot pose: the centre is `centre_offset_m` beyond the face, the camera
// `camera_forward_m` ahead of the robot origin. nullopt when distance or bearing is not finite.
std::optional<WorldPoint> place_sighting(double x_m, double y_m, double yaw_rad, double distance_m, double bearing_rad,
                                         double camera_forward_m, double centre_offset_m);

}  // namespace picket::robot
