// the scenario: a world description loaded from YAML; plain structs whose in-class defaults are the
// defaults of every field a file does not name
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "picket/config/error.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::scenario {

// the longest body name a scenario may give (an intruder's name travels in the wire's bounded strings:
// IntruderOverride.name, and as a robot's colour class in claims, string<64> in idl/types)
inline constexpr std::size_t kMaxBodyNameLength = 64;

// a point on the floor, world frame: x east, y north, origin at the arena's south-west corner
struct Vec2 {
  double x_m{0.0};  // x coordinate
  double y_m{0.0};  // y coordinate
};

// a planar pose: position on the floor and heading (0 = +x, counter-clockwise positive)
struct Pose2 {
  double x_m{0.0};      // x coordinate
  double y_m{0.0};      // y coordinate
  double yaw_rad{0.0};  // heading; YAML gives it as yaw_deg
};

// an 8-bit sRGB colour as it is painted on a body (before lighting)
struct Color {
  std::uint8_t r{128};  // red
  std::uint8_t g{128};  // green
  std::uint8_t b{128};  // blue
};

// the arena: a rectangle of floor with boundary walls along its edges (walls are inside the rectangle)
struct Arena {
  double size_x_m{20.0};             // extent along x
  double size_y_m{20.0};             // extent along y
  double wall_height_m{1.0};         // boundary wall height
  double wall_thickness_m{0.2};      // boundary wall thickness
  Color wall_color{170, 160, 150};   // boundary walls
  Color floor_color{110, 110, 110};  // floor
};

enum class Shape { kBox, kCylinder };

// a static or moving obstacle standing on the floor
struct Obstacle {
  std::string name;            // unique among all bodies; generated ("obstacle_3") when absent
  Shape shape{Shape::kBox};    // box or cylinder
  Pose2 pose;                  // centre of the footprint and yaw (yaw ignored for cylinders)
  double size_x_m{1.0};        // box: footprint along its own x
  double size_y_m{1.0};        // box: footprint along its own y
  double radius_m{0.5};        // cylinder radius
  double height_m{1.0};        // height above the floor
  Color color{150, 120, 90};   // painted colour
  // motion of a dynamic obstacle; empty waypoints = static
  std::vector<Vec2> waypoints;  // visited in order starting from pose
  bool loop{true};              // after the last waypoint go back to the first (else stop there)
  double speed_m_s{0.2};        // speed along the waypoint path
};

// a friendly robot named in the scenario, spawned when a process announces that id
struct RobotSpec {
  std::uint32_t id{0};  // the robot's number, as in robot/<id>/...
  Pose2 start;          // where its body starts
};

enum class MotionKind { kStill, kStraight, kWaypoints, kWander };

// how an intruder moves when no person overrides it
struct IntruderMotion {
  MotionKind kind{MotionKind::kStill};  // still | straight | waypoints | wander
  double heading_rad{0.0};              // straight: direction of travel; YAML gives heading_deg
  double speed_m_s{thesis::kIntruderSpeed_m_s};  // straight, waypoints, wander: ground speed
  double start_time_s{0.0};             // sim time at which motion begins
  std::vector<Vec2> waypoints;          // waypoints: the path
  bool loop{true};                      // waypoints: loop back to the first
  std::uint64_t seed{1};                // wander: its own random stream
  double turn_period_s{4.0};            // wander: mean time between heading changes
};

// an intruder: a body the same shape as a Pioneer, painted one colour
struct Intruder {
  std::string name;                // unique; also its topic name intruder/<name>/wheels
  Color color{0, 0, 255};          // the colour robots look for
  Pose2 start;                     // starting pose
  IntruderMotion motion;           // scripted motion
  double length_m{thesis::kPioneerLength_m};  // body footprint along its heading (a Pioneer's)
  double width_m{thesis::kPioneerWidth_m};    // body footprint across
  double height_m{0.70};           // body height: makes the thesis stop rule fire at its ~1.8 m standoff (DECISIONS.md)
};

// scene lighting used by the camera renderer
struct Lighting {
  double ambient{0.45};                 // ambient intensity, 0..2
  double directional_intensity{0.65};   // directional light intensity, 0..4
  Color directional_color{255, 255, 255};  // directional light colour
  double direction_azimuth_deg{225.0};  // direction the light comes *from*, azimuth in the floor plane
  double direction_elevation_deg{50.0}; // and its elevation above the floor
};

// the eight front sonars
struct SonarSettings {
  double period_s{thesis::kTimeStep_s};  // publish period, sim time (thesis TIME_STEP)
  double max_range_m{thesis::kSonarRange_m};  // beyond this: no echo
  double min_range_m{0.1};          // closer readings clamp to this
  double cone_half_angle_deg{7.5};  // half-width of the beam cone
  int rays_per_cone{5};             // rays spread across the cone
  double max_incidence_deg{thesis::kSonarMaxIncidence_deg};  // no echo beyond this from the normal
  bool noise{false};                // Gaussian range noise on/off
  double noise_stddev_fraction{0.01};  // noise sigma as a fraction of the range (Webots: 1 %)
  std::uint64_t seed{7};            // noise seed
};

// the Kinect-like RGB-D camera on every robot
struct CameraSettings {
  bool enabled{true};               // render and publish robot/<id>/rgbd
  int width_px{160};                // image width
  int height_px{120};               // image height
  double hfov_deg{57.0};            // horizontal field of view (Kinect v1)
  double vfov_deg{43.0};            // vertical field of view (Kinect v1)
  double period_s{thesis::kTimeStep_s};  // publish period, sim time (default: the sonar's)
  double min_range_m{0.4};          // depth below this reads 0
  double max_range_m{thesis::kRangeFinderMax_m};  // depth beyond this reads 0
  double mount_height_m{0.32};      // optical centre above the floor (on top of the robot)
  double mount_forward_m{0.05};     // optical centre ahead of the robot origin
  bool depth_noise{false};          // Kinect-like noise, sigma growing with distance squared
  double depth_noise_coeff{0.0012};  // sigma_m = coeff * depth_m^2
  bool color_noise{false};          // per-pixel colour noise
  double color_noise_stddev{3.0};   // in 8-bit units
  std::uint64_t seed{11};           // noise seed
};

// physics and safety
struct PhysicsSettings {
  double step_s{0.004};                // fixed physics step
  double max_wheel_speed_rad_s{thesis::kMaxSpeed_rad_s};  // commands beyond this are clamped
  double wheel_max_torque_nm{10.0};    // velocity motor force limit
  double watchdog_s{0.5};              // a command older than this (sim time) stops the wheels
  double friction_mu{1.0};             // Coulomb friction on contacts
  double gravity_m_s2{9.81};           // downward gravity
};

// obstacles placed at load time from a seed (cluttered.yaml); the same seed gives the same world
struct ClutterSettings {
  int count{0};                 // how many obstacles to place
  std::uint64_t seed{1};        // placement seed
  Vec2 region_min;              // placement region, lower corner
  Vec2 region_max;              // placement region, upper corner
  double min_size_m{0.4};       // smallest footprint edge / diameter
  double max_size_m{1.2};       // largest footprint edge / diameter
  double height_m{0.8};         // height of every placed obstacle
  double clearance_m{0.8};      // minimum free gap to robots, spawn points, intruders and other bodies
};

// a whole world
struct Scenario {
  std::string name;                       // from the file, defaults to the file's stem
  std::string source_file;                // path it was loaded from (for messages)
  std::string description;                // free text
  double duration_s{90.0};                // how long `picket demo` runs it, sim time
  std::uint64_t seed{1};                  // master seed
  Arena arena;                            // floor and walls
  std::vector<Obstacle> obstacles;        // static and dynamic obstacles (expanded clutter included)
  ClutterSettings clutter;                // seeded extra obstacles (already expanded into obstacles)
  std::vector<RobotSpec> robots;          // friendly robots named by the scenario
  std::vector<Pose2> spawn_points;        // free poses for robots added later
  std::vector<Intruder> intruders;        // intruders
  Lighting lighting;                      // light for the camera
  SonarSettings sonar;                    // sonar settings
  CameraSettings camera;                  // camera settings
  PhysicsSettings physics;                // physics and safety
};

// Pioneer 3-DX geometry (SEED.md), shared by the physics and the sonar
inline constexpr double kPioneerLength_m = thesis::kPioneerLength_m;
inline constexpr double kPioneerWidth_m = thesis::kPioneerWidth_m;
inline constexpr double kPioneerHeight_m = thesis::kPioneerHeight_m;
inline constexpr double kPioneerMass_kg = thesis::kPioneerMass_kg;
inline constexpr double kPioneerWheelRadius_m = thesis::kPioneerWheelRadius_m;
inline constexpr double kPioneerAxleTrack_m = thesis::kPioneerAxleTrack_m;
// the footprint a robot needs, used by overlap checks: a circle around the robot origin
inline constexpr double kPioneerFootprintRadius_m = 0.30;

// a scenario that cannot be used: names the file, the line (1-based, 0 if unknown) and the key
using ScenarioError = config::ConfigError;

// Loads and validates a scenario file; throws ScenarioError naming file, line and key.
Scenario load_scenario(const std::filesystem::path& file);

// Parses and validates YAML text; `file_label` is used in error messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file_label);

// Checks every value of a scenario built in code against the ranges and rules the loader applies
// (one table per section); throws ScenarioError naming source_file and the key (line 0).
void validate(const Scenario& scenario);

// Finds the robot spec for `id`, if the scenario names it.
std::optional<RobotSpec> find_robot(const Scenario& scenario, std::uint32_t id);

}  // namespace picket::scenario
