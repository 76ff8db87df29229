// when a robot's claim goes to its teammates: fleet/claims is the fleet's coordination channel, read by
// every robot, so its cost grows with the square of the fleet (N writers x N readers x the frame rate).
// A robot therefore publishes its claim there on every `every`-th frame, and at once whenever what
// teammates assign by changes (its mode, its target, whether it knows its pose, which intruders it sees);
// the per-frame record of every decision goes to fleet/telemetry, which only the monitor reads.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace picket::robot {

// what teammates assign by, of one claim (positions and distances change every frame and are left out:
// they go out with the next periodic claim)
struct ClaimGist {
  int mode{0};                    // the claim's mode code
  std::string target;             // followed intruder, empty for none
  bool has_pose{false};           // the robot knows where it is (its claims place sightings)
  std::vector<std::string> seen;  // intruders in view, sorted (two of one colour appear twice)
  bool operator==(const ClaimGist&) const = default;
};

class ClaimCadence {
 public:
  // `every`: a claim on every every-th frame at least (1: every frame); 0 throws std::invalid_argument.
  explicit ClaimCadence(std::uint32_t every);
  // Whether this frame's claim, whose gist is `gist`, goes to the teammates (and the count restarts).
  bool due(const ClaimGist& gist);
  std::uint32_t every() const { return every_; }

 private:
  std::uint32_t every_;
  std::uint32_t since_{0};  // frames since the last claim sent
  std::optional<ClaimGist> last_;
};

}  // namespace picket::robot
