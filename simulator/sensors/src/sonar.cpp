#include "picket/sim/sonar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "picket/sim/world.hpp"

namespace picket::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// the farthest a sonar sits from the robot origin, so candidates are gathered once per robot
constexpr double kSonarReach_m = 0.2;

// does the segment origin + t * dir, t in [0, length], cross the rectangle? (slab test)
bool segment_meets_box(double ox, double oy, double dx, double dy, double length, double min_x, double min_y,
                       double max_x, double max_y) {
  double t0 = 0.0;
  double t1 = length;
  const double origin[2] = {ox, oy};
  const double dir[2] = {dx, dy};
  const double lo[2] = {min_x, min_y};
  const double hi[2] = {max_x, max_y};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(dir[axis]) < 1e-12) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return false;
      continue;
    }
    double near_t = (lo[axis] - origin[axis]) / dir[axis];
    double far_t = (hi[axis] - origin[axis]) / dir[axis];
    if (near_t > far_t) std::swap(near_t, far_t);
    t0 = std::max(t0, near_t);
    t1 = std::min(t1, far_t);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

std::vector<double> cone_ray_offsets_rad(int rays, double half_angle_deg) {
  const int count = std::max(1, rays);
  std::vector<double> offsets(static_cast<std::size_t>(count), 0.0);
  if (count == 1) return offsets;
  for (int i = 0; i < count; ++i) {
    const double f = -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(count - 1);
    offsets[static_cast<std::size_t>(i)] = f * half_angle_deg * kDegToRad;
  }
  return offsets;
}

bool echo_returns(const std::array<double, 3>& ray_dir, const std::array<double, 3>& normal,
                  double max_incidence_deg) {
  const double cosine = std::abs(ray_dir[0] * normal[0] + ray_dir[1] * normal[1] + ray_dir[2] * normal[2]);
  // compare cosines with a hair of slack so a surface met exactly at the limit still echoes
  return cosine >= std::cos(max_incidence_deg * kDegToRad) - 1e-12;
}

Sonar::Sonar(const scenario::SonarSettings& settings)
    : settings_(settings), offsets_rad_(cone_ray_offsets_rad(settings.rays_per_cone, settings.cone_half_angle_deg)) {
  rays_.reserve(kSonarCount * offsets_rad_.size());
  for (std::size_t i = 0; i < kSonarCount * offsets_rad_.size(); ++i) {
    OdeGeom ray(ode_checked(dCreateRay(nullptr, settings_.max_range_m), "dCreateRay"));
    dGeomRaySetClosestHit(ray.get(), 1);
    rays_.push_back(std::move(ray));
  }
}

SonarScan Sonar::scan(const World& world, std::uint32_t robot_id) {
  RandomStream& noise = noise_.try_emplace(robot_id, noise_stream(robot_id)).first->second;
  return scan(world, robot_id, noise);
}

RandomStream Sonar::noise_stream(std::uint32_t robot_id) const {
  return RandomStream(derive_seed(settings_.seed, robot_id));
}

void Sonar::refresh_geoms(const World& world) {
  OdeLibrary::prepare_thread();
  for (const World::SensedGeom& sensed : world.sensed_geoms()) {
    dReal aabb[6];
    dGeomGetAABB(sensed.geom, aabb);
  }
}

SonarScan Sonar::scan(const World& world, std::uint32_t robot_id, RandomStream& noise) {
  SonarScan scan;
  scan.fill(kInfinity);
  const std::optional<std::size_t> self = world.robot_body_index(robot_id);
  const std::optional<Pose2> pose = world.robot_pose(robot_id);
  if (!self || !pose) return scan;
  OdeLibrary::prepare_thread();

  // everything that stands at sonar height within reach, but the robot itself
  const double reach = settings_.max_range_m + kSonarReach_m;
  candidates_.clear();
  for (const World::SensedGeom& sensed : world.sensed_geoms()) {
    if (sensed.body_index == *self) continue;
    dReal aabb[6];
    dGeomGetAABB(sensed.geom, aabb);
    if (aabb[4] > kSonarHeight_m || aabb[5] < kSonarHeight_m) continue;
    const double gap_x = std::max({aabb[0] - pose->x_m, 0.0, pose->x_m - aabb[1]});
    const double gap_y = std::max({aabb[2] - pose->y_m, 0.0, pose->y_m - aabb[3]});
    if (gap_x * gap_x + gap_y * gap_y > reach * reach) continue;
    candidates_.push_back(Candidate{sensed.geom, aabb[0], aabb[2], aabb[1], aabb[3]});
  }

  const double c = std::cos(pose->yaw_rad);
  const double s = std::sin(pose->yaw_rad);
  const double range = settings_.max_range_m;
  for (std::size_t sonar = 0; sonar < kSonarCount; ++sonar) {
    const SonarMount& mount = kPioneerSonars[sonar];
    const double ox = pose->x_m + c * mount.x_m - s * mount.y_m;
    const double oy = pose->y_m + s * mount.x_m + c * mount.y_m;
    double reading = kInfinity;
    for (std::size_t k = 0; k < offsets_rad_.size(); ++k) {
      const double angle = pose->yaw_rad + mount.angle_deg * kDegToRad + offsets_rad_[k];
      const std::array<double, 3> dir{std::cos(angle), std::sin(angle), 0.0};
      dGeomID ray = rays_[sonar * offsets_rad_.size() + k].get();
      dGeomRaySet(ray, ox, oy, kSonarHeight_m, dir[0], dir[1], dir[2]);
      // the nearest surface decides: one that does not echo still blocks what lies behind it
      double nearest = kInfinity;
      bool echoes = false;
      for (const Candidate& candidate : candidates_) {
        if (!segment_meets_box(ox, oy, dir[0], dir[1], range, candidate.min_x, candidate.min_y, candidate.max_x,
                               candidate.max_y)) {
          continue;
        }
        dContactGeom hit;
        if (dCollide(ray, candidate.geom, 1, &hit, sizeof hit) <= 0) continue;
        if (hit.depth < nearest) {
          nearest = hit.depth;
          echoes = echo_returns(dir, {hit.normal[0], hit.normal[1], hit.normal[2]}, settings_.max_incidence_deg);
        }
      }
      if (echoes && nearest <= range) reading = std::min(reading, nearest);
    }
    if (std::isfinite(reading) && settings_.noise) {
      reading = std::min(range, reading + noise.normal() * settings_.noise_stddev_fraction * reading);
    }
    if (std::isfinite(reading)) reading = std::max(reading, settings_.min_range_m);
    scan[sonar] = reading;
  }
  return scan;
}

}  // namespace picket::sim
