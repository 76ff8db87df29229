// attribution by body, not by name: a robot's sighting (bearing and depth in its own frame) is
// matched to the intruder body of that colour class nearest the position it implies, with the
// robot's TRUE pose from the truth of the claim's frame. Pure geometry.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "picket/monitor/truth_frame.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::monitor {

// how far a sighting may be from a body and still be credited to it
struct AttributionGate {
  double bearing_rad{0.25};        // bearing error allowed, on top of the body's own angular half-width
  double body_radius_m{0.3};       // an intruder's half extent (angular half-width = atan(r / d))
  double depth_offset_m{0.2};      // the robot's depth reads the near surface, about this before the centre
  double distance_m{0.5};          // depth error allowed ...
  double distance_fraction{0.15};  // ... plus this fraction of the distance
};

// which intruder bodies each colour class name can mean: the body of that name and every intruder
// painted its colour; a class no body is named after may mean any intruder
class IntruderClasses {
 public:
  explicit IntruderClasses(const scenario::Scenario& scenario);
  // Intruder body names that `class_name` may mean (scenario order); empty means "any intruder".
  std::vector<std::string> bodies_of(const std::string& class_name) const;

 private:
  std::map<std::string, std::vector<std::string>> by_class_;
};

// The intruder body in `truth` that a sighting of `class_name` at (bearing, distance) from robot
// `robot_id`'s camera means, or nullopt when no body of that class is within the gate. A NaN
// distance is matched on bearing alone; without a bearing (or without the robot in the truth) a
// class is attributed only when it names one body.
std::optional<std::string> attribute_sighting(const IntruderClasses& classes, const TruthFrame& truth,
                                              std::uint32_t robot_id, double camera_forward_m,
                                              const std::string& class_name, double bearing_rad,
                                              double distance_m, const AttributionGate& gate = {});

// one claim attributed: its target's body and the bodies of all its sightings
struct AttributedClaim {
  std::optional<std::string> target;                    // the body the robot follows (nullopt: no target, or none matches)
  std::vector<std::string> sighted;                     // bodies its sightings match (each once)
  std::vector<std::optional<std::string>> sightings;    // each sighting's body, in the claim's order
};

// Attributes a whole claim against the truth of its frame.
AttributedClaim attribute_claim(const IntruderClasses& classes, const TruthFrame& truth, const ClaimSample& claim,
                                double camera_forward_m, const AttributionGate& gate = {});

}  // namespace picket::monitor
