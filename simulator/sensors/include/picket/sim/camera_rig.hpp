// the robots' Kinect-like RGB-D cameras: the world as a render::Scene of prisms (one stable
// object id per body), each robot's view rendered from its mount, optional seeded noise, and the
// truth of which intruders each camera sees
#pragma once

#include <picket/render/renderer.hpp>
#include <picket/scenario/scenario.hpp>
#include <picket/sim/random.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace picket::sim {

class World;

// what one camera sees of one intruder (noise-free truth)
struct IntruderView {
  std::string name;                                            // the intruder
  std::uint16_t object_id{0};                                  // its id in the frame's object_id buffer
  std::uint32_t pixels{0};                                     // pixels showing it
  double distance_m{0.0};                                      // optical centre to its footprint centre, floor plane
  double nearest_depth_m{std::numeric_limits<double>::infinity()};  // smallest depth over its pixels
};

// one robot's rendered camera frame and its truth
struct CameraView {
  std::uint32_t robot_id{0};          // whose camera
  bool valid{false};                  // false: no such robot at the last update_scene()
  render::CameraPose pose;            // optical centre and heading used
  render::Frame frame;                // colour, depth (mm, 0 = none), object ids
  std::vector<IntruderView> intruders;  // every intruder, in scenario order
};

// Builds the camera model from the scenario's camera settings.
render::CameraModel camera_model_from(const scenario::CameraSettings& camera);
// Builds the renderer's light from the scenario's lighting (direction from azimuth and elevation).
render::Light light_from(const scenario::Lighting& lighting);

// Renders every robot's camera over one world (which must outlive the rig).
class CameraRig {
 public:
  // Binds the rig to `world`; camera, lighting and noise come from world.scenario().
  explicit CameraRig(const World& world);

  // Rebuilds the scene and every robot's camera pose from the world; call once per camera frame.
  void update_scene();
  // Renders robot `robot_id`'s view of the last update_scene(); the reference stays valid until the
  // next render of that robot. Calls for different robots that exist may run on different threads.
  const CameraView& render(std::uint32_t robot_id);

  // True if robot `robot_id` had a body at the last update_scene() (render() then draws its view).
  bool has_camera(std::uint32_t robot_id) const { return cameras_.count(robot_id) != 0; }
  // The scene of the last update_scene().
  const render::Scene& scene() const { return scene_; }
  // The camera model every robot uses.
  const render::CameraModel& model() const { return model_; }
  // The body drawn with `object_id` (empty for 0 or an unknown id).
  const std::string& body_name(std::uint16_t object_id) const;
  // The object id of body `name`, 0 if it has none.
  std::uint16_t object_id_of(const std::string& name) const;

 private:
  struct RobotCamera {
    render::CameraPose pose;
    std::uint16_t object_id{0};
    RandomStream noise;
    CameraView view;
  };
  struct IntruderRef {
    std::string name;
    std::uint16_t object_id;
    double x_m;
    double y_m;
  };

  void apply_noise(RobotCamera& camera);

  const World* world_;
  scenario::CameraSettings settings_;
  render::CameraModel model_;
  render::Scene scene_;
  std::vector<std::string> names_;  // object id - 1 -> body name
  std::vector<IntruderRef> intruders_;
  std::map<std::uint32_t, RobotCamera> cameras_;
  CameraView missing_;  // returned for a robot that does not exist
};

}  // namespace picket::sim
