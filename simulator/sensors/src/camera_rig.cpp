#include "picket/sim/camera_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "picket/sim/world.hpp"

namespace picket::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr std::size_t kMaxObjectId = std::numeric_limits<std::uint16_t>::max();
// the Kinect on top of every robot: a dark block, drawn with the robot's own object id so the
// robot's own camera skips it with the chassis
constexpr render::Rgb8 kKinectColor{35, 35, 35};
constexpr double kKinectHalfX_m = 0.03;
constexpr double kKinectHalfY_m = 0.14;
constexpr double kKinectHeight_m = 0.07;

render::Rgb8 to_rgb(scenario::Color c) { return render::Rgb8{c.r, c.g, c.b}; }

}  // namespace

render::CameraModel camera_model_from(const scenario::CameraSettings& camera) {
  render::CameraModel model;
  model.width_px = camera.width_px;
  model.height_px = camera.height_px;
  model.hfov_deg = camera.hfov_deg;
  model.vfov_deg = camera.vfov_deg;
  model.min_range_m = camera.min_range_m;
  model.max_range_m = camera.max_range_m;
  return model;
}

render::Light light_from(const scenario::Lighting& lighting) {
  render::Light light;
  light.ambient = lighting.ambient;
  light.intensity = lighting.directional_intensity;
  light.color_r = lighting.directional_color.r / 255.0;
  light.color_g = lighting.directional_color.g / 255.0;
  light.color_b = lighting.directional_color.b / 255.0;
  const double azimuth = lighting.direction_azimuth_deg * kDegToRad;
  const double elevation = lighting.direction_elevation_deg * kDegToRad;
  light.dir_x = std::cos(elevation) * std::cos(azimuth);
  light.dir_y = std::cos(elevation) * std::sin(azimuth);
  light.dir_z = std::sin(elevation);
  return light;
}

CameraRig::CameraRig(const World& world)
    : world_(&world), settings_(world.scenario().camera), model_(camera_model_from(settings_)) {
  scene_.floor_color = to_rgb(world.scenario().arena.floor_color);
  scene_.light = light_from(world.scenario().lighting);
  update_scene();
}

void CameraRig::update_scene() {
  const std::vector<BodyState> bodies = world_->bodies();
  scene_.prisms.clear();
  intruders_.clear();
  names_.resize(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyState& body = bodies[i];
    // ids beyond 16 bits (65535 bodies) are drawn but not identified
    const auto object_id = static_cast<std::uint16_t>(i + 1 <= kMaxObjectId ? i + 1 : 0);
    names_[i] = body.name;
    render::Prism prism;
    prism.shape = body.shape == scenario::Shape::kCylinder ? render::PrismShape::kCylinder : render::PrismShape::kBox;
    prism.x_m = body.footprint_x_m;
    prism.y_m = body.footprint_y_m;
    prism.yaw_rad = body.yaw_rad;
    prism.half_x_m = 0.5 * body.size_x_m;
    prism.half_y_m = 0.5 * body.size_y_m;
    prism.radius_m = body.radius_m;
    prism.z_min_m = 0.0;  // a vehicle's wheels fill the gap under its chassis
    prism.z_max_m = body.height_m;
    prism.color = to_rgb(body.color);
    prism.object_id = object_id;
    scene_.prisms.push_back(prism);
    if (body.kind == BodyKind::kRobot) {
      render::Prism kinect = prism;
      kinect.shape = render::PrismShape::kBox;
      kinect.x_m = body.x_m;
      kinect.y_m = body.y_m;
      kinect.half_x_m = kKinectHalfX_m;
      kinect.half_y_m = kKinectHalfY_m;
      kinect.z_min_m = body.height_m;
      kinect.z_max_m = body.height_m + kKinectHeight_m;
      kinect.color = kKinectColor;
      scene_.prisms.push_back(kinect);
      auto [it, inserted] = cameras_.try_emplace(body.robot_id);
      if (inserted) it->second.noise = RandomStream(derive_seed(settings_.seed, body.robot_id));
      RobotCamera& camera = it->second;
      camera.object_id = object_id;
      camera.pose.x_m = body.x_m + std::cos(body.yaw_rad) * settings_.mount_forward_m;
      camera.pose.y_m = body.y_m + std::sin(body.yaw_rad) * settings_.mount_forward_m;
      camera.pose.z_m = settings_.mount_height_m;
      camera.pose.yaw_rad = body.yaw_rad;
    } else if (body.kind == BodyKind::kIntruder) {
      intruders_.push_back(IntruderRef{body.name, object_id, body.footprint_x_m, body.footprint_y_m});
    }
  }
}

const CameraView& CameraRig::render(std::uint32_t robot_id) {
  const auto it = cameras_.find(robot_id);
  if (it == cameras_.end()) {
    missing_ = CameraView{};
    missing_.robot_id = robot_id;
    return missing_;
  }
  RobotCamera& camera = it->second;
  CameraView& view = camera.view;
  view.robot_id = robot_id;
  view.valid = true;
  view.pose = camera.pose;
  render::render(scene_, model_, camera.pose, view.frame, camera.object_id);

  // visibility truth from the id buffer, before any noise
  view.intruders.resize(intruders_.size());
  std::vector<int> slot_of_id(names_.size() + 1, -1);
  for (std::size_t j = 0; j < intruders_.size(); ++j) {
    const IntruderRef& ref = intruders_[j];
    view.intruders[j] = IntruderView{ref.name, ref.object_id, 0,
                                     std::hypot(ref.x_m - camera.pose.x_m, ref.y_m - camera.pose.y_m),
                                     std::numeric_limits<double>::infinity()};
    if (ref.object_id != 0) slot_of_id[ref.object_id] = static_cast<int>(j);
  }
  const render::Frame& frame = view.frame;
  for (std::size_t p = 0; p < frame.object_id.size(); ++p) {
    const std::uint16_t id = frame.object_id[p];
    if (id == 0 || id >= slot_of_id.size() || slot_of_id[id] < 0) continue;
    IntruderView& seen = view.intruders[static_cast<std::size_t>(slot_of_id[id])];
    ++seen.pixels;
    const std::uint16_t depth_mm = frame.depth_mm[p];
    if (depth_mm != 0) seen.nearest_depth_m = std::min(seen.nearest_depth_m, depth_mm / 1000.0);
  }
  apply_noise(camera);
  return view;
}

void CameraRig::apply_noise(RobotCamera& camera) {
  render::Frame& frame = camera.view.frame;
  if (settings_.depth_noise) {
    for (std::uint16_t& depth_mm : frame.depth_mm) {
      if (depth_mm == 0) continue;
      const double d = depth_mm / 1000.0;
      const double noisy = d + camera.noise.normal() * settings_.depth_noise_coeff * d * d;
      depth_mm = noisy < settings_.min_range_m || noisy > settings_.max_range_m
                     ? 0
                     : static_cast<std::uint16_t>(std::min(65535.0, std::round(noisy * 1000.0)));
    }
  }
  if (settings_.color_noise) {
    for (std::uint8_t& channel : frame.rgb) {
      const double noisy = channel + camera.noise.normal() * settings_.color_noise_stddev;
      channel = static_cast<std::uint8_t>(std::clamp(std::round(noisy), 0.0, 255.0));
    }
  }
}

const std::string& CameraRig::body_name(std::uint16_t object_id) const {
  static const std::string kNone;
  if (object_id == 0 || object_id > names_.size()) return kNone;
  return names_[object_id - 1U];
}

std::uint16_t CameraRig::object_id_of(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size() && i < kMaxObjectId; ++i) {
    if (names_[i] == name) return static_cast<std::uint16_t>(i + 1);
  }
  return 0;
}

}  // namespace picket::sim
