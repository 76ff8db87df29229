// the scenario's key tables and the rules between keys
#include "settings.hpp"

#include <array>
#include <string>

#include "picket/thesis/constants.hpp"

namespace picket::scenario {
namespace {

using config::above;
using config::above_up_to;
using config::any;
using config::at_least;
using config::between;
using config::format_number;
using config::join;
using config::within;

// a field of view must be a proper cone; a sonar cone or an incidence limit beyond a right angle
// means nothing
constexpr double kMaxFieldOfView_deg = 180.0;
constexpr double kRightAngle_deg = 90.0;

// ranges that keep the simulator alive: each has its reason, which the refusal quotes
constexpr auto kStepRange = within(1e-4, 0.05).because(
    "the physics step: below 0.1 ms one 64 ms sensor period needs more than 640 ODE steps and the sim stalls "
    "(1e-12 never finishes frame 0, 1e-300 aborts inside ODE); above 50 ms the wheel contacts blow up");
constexpr auto kPeriodRange = within(1e-3, 10.0).because(
    "a sensor period: every period renders and publishes a frame per robot, so below 1 ms the sim does nothing "
    "else; beyond 10 s a lockstep robot waits that long for each frame");
constexpr auto kImageWidthRange = within(1, 1280).because("the camera is a Kinect v1: at most 640x480 pixels");
constexpr auto kImageHeightRange = within(1, 960).because("the camera is a Kinect v1: at most 640x480 pixels");
constexpr auto kArenaSizeRange = above_up_to(0.0, 1000.0).because(
    "the arena edge: the ODE hash space and float32 depth images lose precision beyond 1 km");
constexpr auto kClutterCountRange = within(0, 50000).because("placement tries 500 candidates per obstacle");
constexpr auto kRaysRange = within(1, 1000).because("each ray is cast against every body every sonar period");

// the Kinect v1's full resolution: a larger frame is rendered per robot each period and does not
// fit the transport's comfortable sample size
constexpr int kMaxCameraPixels = 640 * 480;

constexpr std::array<Key<Scenario>, 2> kScenarioKeys{{
    {"duration_s", &Scenario::duration_s, above(0.0), "how long `picket demo` runs the world, sim s"},
    {"seed", &Scenario::seed, any(), "master seed"},
}};

constexpr std::array<Key<Arena>, 2> kArenaKeys{{
    {"wall_height_m", &Arena::wall_height_m, above(0.0), "boundary wall height, m"},
    {"wall_thickness_m", &Arena::wall_thickness_m, above(0.0), "boundary wall thickness (inside the rectangle), m"},
}};

constexpr std::array<Key<Obstacle>, 4> kObstacleKeys{{
    {"radius_m", &Obstacle::radius_m, above(0.0), "cylinder radius, m"},
    {"height_m", &Obstacle::height_m, above(0.0), "height above the floor, m"},
    {"loop", &Obstacle::loop, any(), "moving: after the last waypoint go back to the first"},
    {"speed_m_s", &Obstacle::speed_m_s, above(0.0), "moving: speed along the waypoints, m/s"},
}};

constexpr std::array<Key<Intruder>, 3> kIntruderKeys{{
    {"length_m", &Intruder::length_m, above(0.0), "body footprint along its heading, m"},
    {"width_m", &Intruder::width_m, above(0.0), "body footprint across, m"},
    {"height_m", &Intruder::height_m, above(0.0), "body height, m"},
}};

constexpr std::array<Key<IntruderMotion>, 5> kMotionKeys{{
    {"speed_m_s", &IntruderMotion::speed_m_s, above(0.0), "ground speed, m/s (thesis Table 4: 0.11)"},
    {"start_time_s", &IntruderMotion::start_time_s, at_least(0.0), "sim time at which motion begins, s"},
    {"loop", &IntruderMotion::loop, any(), "waypoints: loop back to the first"},
    {"seed", &IntruderMotion::seed, any(), "wander: its own random stream"},
    {"turn_period_s", &IntruderMotion::turn_period_s, above(0.0), "wander: mean time between heading changes, s"},
}};

constexpr std::array<Key<Lighting>, 4> kLightingKeys{{
    {"ambient", &Lighting::ambient, within(0.0, 2.0), "ambient intensity"},
    {"directional_intensity", &Lighting::directional_intensity, within(0.0, 4.0), "directional light intensity"},
    {"direction_azimuth_deg", &Lighting::direction_azimuth_deg, any(), "azimuth the light comes from, deg"},
    {"direction_elevation_deg", &Lighting::direction_elevation_deg, within(0.0, kRightAngle_deg),
     "elevation of the light above the floor, deg"},
}};

constexpr std::array<Key<SonarSettings>, 9> kSonarKeys{{
    {"period_s", &SonarSettings::period_s, kPeriodRange, "publish period, sim s (thesis TIME_STEP)"},
    {"max_range_m", &SonarSettings::max_range_m, above_up_to(0.0, 100.0), "beyond this: no echo, m"},
    {"min_range_m", &SonarSettings::min_range_m, at_least(0.0), "closer readings clamp to this, m"},
    {"cone_half_angle_deg", &SonarSettings::cone_half_angle_deg, between(0.0, kRightAngle_deg),
     "half-width of the beam cone, deg"},
    {"rays_per_cone", &SonarSettings::rays_per_cone, kRaysRange, "rays spread across the cone"},
    {"max_incidence_deg", &SonarSettings::max_incidence_deg, within(0.0, kRightAngle_deg),
     "no echo when the surface is met further from its normal, deg"},
    {"noise", &SonarSettings::noise, any(), "Gaussian range noise on/off"},
    {"noise_stddev_fraction", &SonarSettings::noise_stddev_fraction, at_least(0.0),
     "noise sigma as a fraction of the range"},
    {"seed", &SonarSettings::seed, any(), "noise seed"},
}};

constexpr std::array<Key<CameraSettings>, 15> kCameraKeys{{
    {"enabled", &CameraSettings::enabled, any(), "render and publish robot/<id>/rgbd"},
    {"width_px", &CameraSettings::width_px, kImageWidthRange, "image width, px"},
    {"height_px", &CameraSettings::height_px, kImageHeightRange, "image height, px"},
    {"hfov_deg", &CameraSettings::hfov_deg, between(0.0, kMaxFieldOfView_deg), "horizontal field of view, deg"},
    {"vfov_deg", &CameraSettings::vfov_deg, between(0.0, kMaxFieldOfView_deg), "vertical field of view, deg"},
    {"period_s", &CameraSettings::period_s, kPeriodRange, "publish period, sim s (default: the sonar's)"},
    {"min_range_m", &CameraSettings::min_range_m, at_least(0.0), "depth below this reads 0, m"},
    {"max_range_m", &CameraSettings::max_range_m, above_up_to(0.0, 1000.0), "depth beyond this reads 0, m"},
    {"mount_height_m", &CameraSettings::mount_height_m, above(0.0), "optical centre above the floor, m"},
    {"mount_forward_m", &CameraSettings::mount_forward_m, any(), "optical centre ahead of the robot origin, m"},
    {"depth_noise", &CameraSettings::depth_noise, any(), "Kinect-like depth noise on/off"},
    {"depth_noise_coeff", &CameraSettings::depth_noise_coeff, at_least(0.0), "sigma_m = coeff * depth_m^2"},
    {"color_noise", &CameraSettings::color_noise, any(), "per-pixel colour noise on/off"},
    {"color_noise_stddev", &CameraSettings::color_noise_stddev, at_least(0.0), "colour noise sigma, 8-bit units"},
    {"seed", &CameraSettings::seed, any(), "noise seed"},
}};

constexpr std::array<Key<PhysicsSettings>, 6> kPhysicsKeys{{
    {"step_s", &PhysicsSettings::step_s, kStepRange, "fixed physics step, s"},
    {"max_wheel_speed_rad_s", &PhysicsSettings::max_wheel_speed_rad_s, above(0.0),
     "commands beyond this are clamped, rad/s (thesis MAX_SPEED)"},
    {"wheel_max_torque_nm", &PhysicsSettings::wheel_max_torque_nm, above(0.0), "velocity motor force limit, N m"},
    {"watchdog_s", &PhysicsSettings::watchdog_s, above(0.0), "a command older than this stops the wheels, sim s"},
    {"friction_mu", &PhysicsSettings::friction_mu, at_least(0.0), "Coulomb friction on contacts"},
    {"gravity_m_s2", &PhysicsSettings::gravity_m_s2, at_least(0.0), "downward gravity, m/s^2"},
}};

constexpr std::array<Key<ClutterSettings>, 6> kClutterKeys{{
    {"count", &ClutterSettings::count, kClutterCountRange, "how many obstacles to place"},
    {"seed", &ClutterSettings::seed, any(), "placement seed"},
    {"min_size_m", &ClutterSettings::min_size_m, above(0.0), "smallest footprint edge or diameter, m"},
    {"max_size_m", &ClutterSettings::max_size_m, above(0.0), "largest footprint edge or diameter, m"},
    {"height_m", &ClutterSettings::height_m, above(0.0), "height of every placed obstacle, m"},
    {"clearance_m", &ClutterSettings::clearance_m, at_least(0.0), "minimum free gap to every other body, m"},
}};

}  // namespace

std::span<const Key<Scenario>> scenario_keys() { return kScenarioKeys; }
std::span<const Key<Arena>> arena_keys() { return kArenaKeys; }
std::span<const Key<Obstacle>> obstacle_keys() { return kObstacleKeys; }
std::span<const Key<Intruder>> intruder_keys() { return kIntruderKeys; }
std::span<const Key<IntruderMotion>> motion_keys() { return kMotionKeys; }
std::span<const Key<Lighting>> lighting_keys() { return kLightingKeys; }
std::span<const Key<SonarSettings>> sonar_keys() { return kSonarKeys; }
std::span<const Key<CameraSettings>> camera_keys() { return kCameraKeys; }
std::span<const Key<PhysicsSettings>> physics_keys() { return kPhysicsKeys; }
std::span<const Key<ClutterSettings>> clutter_keys() { return kClutterKeys; }
config::Range arena_size_range() { return kArenaSizeRange; }

std::optional<Problem> arena_relations(const Arena& arena, std::string_view section) {
  if (2.0 * arena.wall_thickness_m >= std::min(arena.size_x_m, arena.size_y_m)) {
    return Problem{join(section, "wall_thickness_m"),
                   "walls " + format_number(arena.wall_thickness_m) + " m thick leave no floor in an arena of " +
                       format_number(arena.size_x_m) + " x " + format_number(arena.size_y_m) + " m"};
  }
  return std::nullopt;
}

std::optional<Problem> sonar_relations(const SonarSettings& sonar, std::string_view section) {
  if (sonar.min_range_m >= sonar.max_range_m) {
    return Problem{join(section, "min_range_m"), "min_range_m " + format_number(sonar.min_range_m) +
                                                     " must be below max_range_m " + format_number(sonar.max_range_m)};
  }
  return std::nullopt;
}

std::optional<Problem> camera_relations(const CameraSettings& camera, std::string_view section) {
  if (camera.min_range_m >= camera.max_range_m) {
    return Problem{join(section, "min_range_m"), "min_range_m " + format_number(camera.min_range_m) +
                                                     " must be below max_range_m " + format_number(camera.max_range_m)};
  }
  if (static_cast<long long>(camera.width_px) * camera.height_px > kMaxCameraPixels) {
    return Problem{join(section, "height_px"),
                   std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px) +
                       " pixels is more than the Kinect v1's 640x480 (" + std::to_string(kMaxCameraPixels) +
                       "): every robot's image is rendered each period"};
  }
  return std::nullopt;
}

std::optional<Problem> clutter_relations(const ClutterSettings& clutter, std::string_view section) {
  if (clutter.max_size_m < clutter.min_size_m) {
    return Problem{join(section, "max_size_m"), "max_size_m " + format_number(clutter.max_size_m) +
                                                    " is below min_size_m " + format_number(clutter.min_size_m)};
  }
  if (!(clutter.region_max.x_m > clutter.region_min.x_m && clutter.region_max.y_m > clutter.region_min.y_m)) {
    return Problem{join(section, "region_max"), "region_max must be above and right of region_min"};
  }
  return std::nullopt;
}

std::optional<Problem> period_relations(const Scenario& scenario) {
  const double step_s = scenario.physics.step_s;
  if (scenario.sonar.period_s < step_s) {
    return Problem{"sonar.period_s", "the sonar period " + format_number(scenario.sonar.period_s) +
                                         " s is shorter than the physics step " + format_number(step_s) + " s"};
  }
  if (scenario.camera.enabled && scenario.camera.period_s < step_s) {
    return Problem{"camera.period_s", "the camera period " + format_number(scenario.camera.period_s) +
                                          " s is shorter than the physics step " + format_number(step_s) + " s"};
  }
  return std::nullopt;
}

}  // namespace picket::scenario

namespace picket::scenario {
namespace {

// the first table or relation problem of `value` in `section`
template <typename S>
std::optional<Problem> check_section(std::span<const Key<S>> table, const S& value, std::string_view section) {
  return config::check_keys(table, value, section);
}

}  // namespace

void validate(const Scenario& scenario) {
  std::optional<Problem> problem = check_section(scenario_keys(), scenario, "");
  const auto keep_first = [&](std::optional<Problem> next) {
    if (!problem) problem = std::move(next);
  };
  const config::Range size_range = arena_size_range();
  if (!size_range.contains(scenario.arena.size_x_m) || !size_range.contains(scenario.arena.size_y_m)) {
    keep_first(Problem{"arena.size", "expected numbers " + size_range.text() + ", got " +
                                         config::format_number(scenario.arena.size_x_m) + " x " +
                                         config::format_number(scenario.arena.size_y_m) + ": " +
                                         std::string(size_range.reason)});
  }
  keep_first(check_section(arena_keys(), scenario.arena, "arena"));
  keep_first(arena_relations(scenario.arena, "arena"));
  // a body's problem names the body too: a list index alone is hard to find in code
  const auto named = [](std::optional<Problem> found, const std::string& label) {
    if (found) found->message = label + ": " + found->message;
    return found;
  };
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& obstacle = scenario.obstacles[i];
    keep_first(named(check_section(obstacle_keys(), obstacle, "obstacles[" + std::to_string(i) + "]"),
                     "obstacle '" + obstacle.name + "'"));
  }
  for (std::size_t i = 0; i < scenario.intruders.size(); ++i) {
    const std::string section = "intruders[" + std::to_string(i) + "]";
    const std::string label = "intruder '" + scenario.intruders[i].name + "'";
    keep_first(named(check_section(intruder_keys(), scenario.intruders[i], section), label));
    keep_first(named(check_section(motion_keys(), scenario.intruders[i].motion, section + ".motion"), label));
  }
  keep_first(check_section(lighting_keys(), scenario.lighting, "lighting"));
  keep_first(check_section(sonar_keys(), scenario.sonar, "sonar"));
  keep_first(sonar_relations(scenario.sonar, "sonar"));
  keep_first(check_section(camera_keys(), scenario.camera, "camera"));
  keep_first(camera_relations(scenario.camera, "camera"));
  keep_first(check_section(physics_keys(), scenario.physics, "physics"));
  keep_first(period_relations(scenario));
  if (scenario.clutter.count > 0) {
    keep_first(check_section(clutter_keys(), scenario.clutter, "clutter"));
    keep_first(clutter_relations(scenario.clutter, "clutter"));
  }
  if (problem) throw ScenarioError(scenario.source_file, 0, problem->key, problem->message);
}

}  // namespace picket::scenario
