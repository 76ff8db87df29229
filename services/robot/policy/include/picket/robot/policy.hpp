// what a robot policy decides each frame, and the interface every policy implements
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "picket/robot/arithmetic_mean_navigation.hpp"
#include "picket/robot/colour_segmenter.hpp"
#include "picket/robot/fleet_view.hpp"
#include "picket/robot/image_view.hpp"
#include "picket/robot/pixel_balance_following.hpp"
#include "picket/robot/policy_config.hpp"
#include "picket/robot/sonar_scan.hpp"
#include "picket/robot/wheel_command.hpp"

namespace picket::robot {

// what the robot is doing this frame
enum class Mode {
  kNavigate,  // obstacles around: Algorithm 1 drives
  kPursue,    // following a target by pixel balance
  kSearch,    // too few target pixels (or none): turning to search
  kStop,      // target big enough in view: holding position
  kEscape,    // wedged: backing off and turning toward the open side
  kFailsafe,  // no usable sensor frames: commanding zero (set by the node, not a policy)
};

// "navigate" / "pursue" / "search" / "stop" / "escape" / "failsafe"
std::string_view to_string(Mode mode);

// one frame's decision and why
struct Decision {
  std::uint64_t frame{0};                   // the sonar frame this answers
  double sim_time_s{0.0};                   // its sim time
  WheelCommand wheels;                      // the command, clamped to +-max wheel speed
  Mode mode{Mode::kNavigate};               // what the robot is doing
  NavigationResult navigation;              // Algorithm 1's step (computed every frame)
  std::optional<FollowResult> following;    // the following step, when segmentation ran
  bool segmented{false};                    // the image was segmented this frame
  bool image_valid{true};                   // false when the image view was unusable
  std::vector<ColourSighting> sightings;    // one per colour class when segmented, else empty
  std::optional<std::string> target;        // the intruder followed
  std::optional<double> target_distance_m;  // its distance, when measured
  std::optional<double> target_bearing_rad; // its bearing in the robot's frame (+ = left), when measured
};

// one camera image through a policy's perception alone (Policy::segment)
struct Segmentation {
  bool image_valid{false};           // false when the view was unusable (then every mask is empty)
  std::vector<ColourClass> classes;  // the policy's colour classes, in the order of the masks
  std::vector<cv::Mat> masks;        // one CV_8U mask per class (255 = the class's pixels), image-sized
};

// a robot's brain: sensors in, decision out; pure (no I/O, no clock)
class Policy {
 public:
  Policy() = default;
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;
  virtual ~Policy() = default;

  // the name make_policy() knows it by
  virtual std::string_view name() const = 0;
  // Hands the policy the last claim of every teammate heard of (this robot is `self_id`; the
  // claims may be old: the policy judges their age by its frames' sim time). Called before
  // decide(); policies that decide alone ignore it.
  virtual void observe_fleet(std::uint32_t self_id, std::span<const PeerClaim> claims) {
    (void)self_id;
    (void)claims;
  }
  // Decides one frame; never throws on bad input (a bad frame is counted, see bad_frames()).
  virtual Decision decide(const SonarScan& sonar, const ImageView& image) = 0;
  // one CV_8U mask per colour class from the last segmented frame (empty unless enabled)
  virtual std::span<const cv::Mat> masks() const = 0;
  // the colour class of each mask, in the same order (the monitor paints and labels them)
  virtual std::span<const ColourClass> mask_classes() const { return {}; }
  // The segmentation decide() would make of `image` (the same classes and pixel tests), and nothing
  // else: no sonar, no tracking, no decision; the policy's state is left as it was. For the monitor's
  // mask tiles, which would otherwise run the whole decide() per image.
  virtual Segmentation segment(const ImageView& image) const = 0;
  // frames whose image was unusable so far
  virtual std::uint64_t bad_frames() const = 0;
};

// the names make_policy() accepts
std::vector<std::string> policy_names();

// Builds the policy called `name` from `config` (validated); throws std::invalid_argument for an
// unknown name (listing the valid ones) and PolicyConfigError for a bad config.
std::unique_ptr<Policy> make_policy(std::string_view name, const PolicyConfig& config);

}  // namespace picket::robot
