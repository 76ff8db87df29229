// The ROS 2 messages of picket samples, built once for both users: picket-ros2-bridge publishes them,
// picket-record --ros2 serialises them into the recording. Same names, frames and values in both.
// Each builder owns the strings and arrays its messages borrow (wire::borrow, wire::borrow_seq) and borrows
// the picket sample's buffers: a builder must outlive every write of its messages, and the picket sample
// must outlive the builder. Builders neither copy nor move (their messages point into themselves).
// No DDS entity, no clock.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "picket/ros2/types.hpp"
#include "picket/thesis/constants.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::ros2_bridge {

inline constexpr std::size_t kSonars = thesis::kPioneerSonars.size();

// ---- frames (REP 103/105 axes: x forward, y left, z up; the optical frame: z forward, x right, y down)
inline constexpr std::string_view kWorldFrame = "world";
std::string base_frame(std::uint32_t robot_id);            // robot_N/base_link (on the floor, mid-axle)
std::string sonar_frame(std::uint32_t robot_id, std::size_t k);  // robot_N/soK (x along the beam)
std::string camera_frame(std::uint32_t robot_id);          // robot_N/camera_link (x forward)
std::string camera_optical_frame(std::uint32_t robot_id);  // robot_N/camera_optical_frame (images, CameraInfo)

// what the messages say about the sensors: the scenario's sonar (field of view, ranges) and camera (mount)
struct SensorModel {
  scenario::SonarSettings sonar{};
  scenario::CameraSettings camera{};
};

// one sonar scan: a sensor_msgs/Range per transducer (REP 117 readings)
class SonarMessages {
 public:
  SonarMessages(const picket_msg_SonarScan& scan, const scenario::SonarSettings& settings);
  SonarMessages(const SonarMessages&) = delete;
  SonarMessages& operator=(const SonarMessages&) = delete;
  std::array<ros2::Range, kSonars> ranges{};

 private:
  std::array<std::string, kSonars> frames_;
};

// one RGB-D frame: Image rgb8, Image 16UC1 (millimetres, 0 = no reading: REP 118, host byte order) and the
// CameraInfo both share (the depth is rendered from the same pinhole as the colour)
class CameraMessages {
 public:
  explicit CameraMessages(const picket_msg_RgbdFrame& frame);
  CameraMessages(const CameraMessages&) = delete;
  CameraMessages& operator=(const CameraMessages&) = delete;
  // "" when the frame converts; else why not (its buffers do not match its size, or its pinhole is unusable)
  const std::string& error() const { return error_; }
  bool ok() const { return error_.empty(); }
  ros2::Image color{};
  ros2::Image depth{};
  ros2::CameraInfo info{};

 private:
  std::string error_;
  std::string frame_;
  std::string rgb8_{"rgb8"};
  std::string mono16_{"16UC1"};
  std::string model_{"plumb_bob"};  // an ideal pinhole: all five coefficients zero
  std::array<double, 5> d_{};
};

// one ground-truth frame: nav_msgs/Odometry per robot (pose in world, twist in the body frame, zero
// covariances), one tf2_msgs/TFMessage (world -> robot_N/base_link, world -> <intruder>/base_link; empty when
// no body has a finite pose) and the rosgraph_msgs/Clock of its sim time
class TruthMessages {
 public:
  explicit TruthMessages(const picket_msg_WorldTruth& truth);
  TruthMessages(const TruthMessages&) = delete;
  TruthMessages& operator=(const TruthMessages&) = delete;
  struct RobotOdometry {
    std::uint32_t robot_id;
    ros2::Odometry odom;
  };
  std::vector<RobotOdometry> odometry;
  ros2::TFMessage tf{};
  ros2::Clock clock{};
  bool has_tf() const { return !transforms_.empty(); }

 private:
  std::string world_{kWorldFrame};
  std::vector<std::string> child_frames_;
  std::vector<ros2::TransformStamped> transforms_;
};

// /tf_static: each robot's sensors relative to its base_link (base_link -> soK from the Pioneer's sonar
// table, base_link -> camera_link at the scenario's camera mount, camera_link -> camera_optical_frame).
// A static broadcaster's one latched message holds every transform it ever sent, so the set only grows.
class StaticTransforms {
 public:
  explicit StaticTransforms(SensorModel model) : model_(std::move(model)) {}
  StaticTransforms(const StaticTransforms&) = delete;
  StaticTransforms& operator=(const StaticTransforms&) = delete;
  // Adds robot `robot_id`'s transforms, stamped `stamp_ns` (sim time); false when it was there already.
  bool add_robot(std::uint32_t robot_id, std::int64_t stamp_ns);
  std::size_t robots() const { return robots_.size(); }
  // The message with every transform added so far; valid until the next add_robot.
  const ros2::TFMessage& message();

 private:
  struct Entry {
    std::string parent, child;
    std::int64_t stamp_ns;
    std::array<double, 3> xyz;
    std::array<double, 4> q;  // x y z w
  };
  SensorModel model_;
  std::vector<std::uint32_t> robots_;
  std::vector<Entry> entries_;
  std::vector<ros2::TransformStamped> transforms_;
  ros2::TFMessage message_{};
};

// the rotation from a body frame (x forward, y left, z up) to its optical frame (z forward, x right, y down):
// roll -90 deg, then yaw -90 deg; (x, y, z, w)
inline constexpr std::array<double, 4> kOpticalRotation{-0.5, 0.5, -0.5, 0.5};

}  // namespace picket::ros2_bridge
