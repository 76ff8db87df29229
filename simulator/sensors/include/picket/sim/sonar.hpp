// the eight front sonars of a Pioneer 3-DX, cast as cones of ODE rays against the world's geoms;
// a ray echoes only from a surface it meets within max_incidence_deg of the normal
#pragma once

#include <picket/scenario/pioneer.hpp>
#include <picket/scenario/scenario.hpp>
#include <picket/sim/ode_handles.hpp>
#include <picket/sim/random.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

namespace picket::sim {

class World;

inline constexpr std::size_t kSonarCount = 8;
// one reading per sonar, so0..so7, in metres; +inf = no echo within range
using SonarScan = std::array<double, kSonarCount>;

// where the sonars sit on the robot: the scenario library's table (the ROS 2 bridge publishes the same)
using scenario::SonarMount;
using scenario::kPioneerSonars;
using scenario::kSonarHeight_m;

// Angular offsets of a cone's rays: `rays` spread evenly over +-half_angle (one ray: on the axis).
std::vector<double> cone_ray_offsets_rad(int rays, double half_angle_deg);

// True if a ray along `ray_dir` hitting a surface of normal `normal` comes back (both unit
// vectors, either normal sign): the angle between the ray and the normal is <= max_incidence_deg.
bool echo_returns(const std::array<double, 3>& ray_dir, const std::array<double, 3>& normal,
                  double max_incidence_deg);

// Casts the sonars of any robot of a world; owns its ray geoms (allocated once).
class Sonar {
 public:
  // Builds the rays for `settings` (rays_per_cone below 1 counts as 1).
  explicit Sonar(const scenario::SonarSettings& settings);

  // Reads robot `robot_id`'s eight sonars now: the nearest echoing ray of each cone, clamped up to
  // min_range_m, noisy if enabled (seeded per robot); all +inf if there is no such robot.
  SonarScan scan(const World& world, std::uint32_t robot_id);
  // The same reading with the robot's noise drawn from `noise` (a stream held by the caller, made by
  // noise_stream()): one Sonar per thread can then read any robot and give the bits a single one gives.
  // Call refresh_geoms() once after the world last moved, before scans run on several threads.
  SonarScan scan(const World& world, std::uint32_t robot_id, RandomStream& noise);
  // Robot `robot_id`'s fresh noise stream (the one scan(world, id) starts from).
  RandomStream noise_stream(std::uint32_t robot_id) const;
  // Brings every sensed geom's pose and bounding box up to date: ODE computes them lazily on first
  // read after a step, a write that must not happen on several threads at once.
  static void refresh_geoms(const World& world);

  // The settings in use.
  const scenario::SonarSettings& settings() const { return settings_; }

 private:
  struct Candidate {
    dGeomID geom;
    double min_x, min_y, max_x, max_y;  // its bounding box in the floor plane
  };

  OdeLibrary library_;
  scenario::SonarSettings settings_;
  std::vector<double> offsets_rad_;
  std::vector<OdeGeom> rays_;  // one per sonar and cone ray
  std::map<std::uint32_t, RandomStream> noise_;
  std::vector<Candidate> candidates_;  // scratch, kept to avoid allocating per scan
};

}  // namespace picket::sim
