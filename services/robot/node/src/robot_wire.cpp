// conversions between picket's wire samples and the robot brain's types
#include "picket/robot/robot_wire.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "picket/robot/policy_config.hpp"
#include "picket/wire/sample.hpp"

// the loaders keep names within the wire bounds (fleet.idl): a legal config never fails a write
static_assert(picket::robot::kMaxColourNameLength == picket_msg_MAX_NAME_LENGTH);
static_assert(sizeof(picket_msg_Claim::target) == picket_msg_MAX_NAME_LENGTH + 1);

namespace picket::robot {
namespace {
constexpr double kNsPerS = 1e9;
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

bool finite_pose(bool has, double x, double y, double yaw) {
  return has && std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw);
}
}  // namespace

double sim_seconds(std::int64_t sim_time_ns) { return static_cast<double>(sim_time_ns) / kNsPerS; }

SonarScan scan_from_wire(const picket_msg_SonarScan& s) {
  SonarScan scan;
  for (std::size_t i = 0; i < kSonarCount; ++i) scan.range_m[i] = s.range_m[i];
  scan.frame = s.frame;
  scan.sim_time_s = sim_seconds(s.sim_time_ns);
  scan.has_odom = finite_pose(s.has_odom, s.odom_x_m, s.odom_y_m, s.odom_yaw_rad);
  scan.odom_x_m = s.odom_x_m;
  scan.odom_y_m = s.odom_y_m;
  scan.odom_yaw_rad = s.odom_yaw_rad;
  return scan;
}

ImageView view_from_wire(const picket_msg_RgbdFrame& f) {
  ImageView v;
  const long n = static_cast<long>(f.intrinsics.width_px) * f.intrinsics.height_px;
  const auto color = wire::view(f.color);
  const auto depth = wire::view(f.depth_mm);
  if (n <= 0 || color.size() != static_cast<std::size_t>(n * 3)) return v;
  v.width_px = static_cast<int>(f.intrinsics.width_px);
  v.height_px = static_cast<int>(f.intrinsics.height_px);
  v.rgb = color.data();
  v.depth_mm = depth.size() == static_cast<std::size_t>(n) ? depth.data() : nullptr;
  v.fx_px = std::isfinite(f.intrinsics.fx_px) && f.intrinsics.fx_px > 0.0F ? f.intrinsics.fx_px : 0.0;
  v.cx_px = std::isfinite(f.intrinsics.cx_px) ? f.intrinsics.cx_px : 0.0;
  return v;
}

PeerClaim peer_from_wire(const picket_msg_Claim& c) {
  PeerClaim p;
  p.robot_id = c.robot_id;
  p.sim_time_s = sim_seconds(c.sim_time_ns);
  p.has_pose = finite_pose(c.has_pose, c.x_m, c.y_m, c.yaw_rad);
  p.x_m = c.x_m;
  p.y_m = c.y_m;
  p.yaw_rad = c.yaw_rad;
  p.active = c.mode != picket_msg_MODE_FAILSAFE;
  p.following = c.mode == picket_msg_MODE_PURSUE || c.mode == picket_msg_MODE_STOP;
  p.target = std::string(wire::view(c.target));
  p.target_distance_m = c.target_distance_m;
  p.target_bearing_rad = c.target_bearing_rad;
  const auto sightings = wire::view(c.sightings);
  p.sightings.reserve(sightings.size());
  for (const picket_msg_Sighting& s : sightings) {
    p.sightings.push_back({std::string(wire::view(s.intruder)), s.distance_m, s.bearing_rad});
  }
  return p;
}

ClaimGist gist_of(const picket_msg_Claim& c) {
  ClaimGist g;
  g.mode = static_cast<int>(c.mode);
  g.target = std::string(wire::view(c.target));
  g.has_pose = finite_pose(c.has_pose, c.x_m, c.y_m, c.yaw_rad);
  for (const picket_msg_Sighting& s : wire::view(c.sightings)) g.seen.emplace_back(wire::view(s.intruder));
  std::sort(g.seen.begin(), g.seen.end());
  return g;
}

std::optional<std::string> claim_malformed(const picket_msg_Claim& c, std::span<const std::string> classes) {
  if (c.frame > kMaxClaimFrame) return "frame " + std::to_string(c.frame) + " is absurd";
  if (c.sim_time_ns < 0 || c.sim_time_ns > kMaxClaimSimTimeNs) {
    return "sim time " + std::to_string(c.sim_time_ns) + " ns is absurd";
  }
  if (c.mode < picket_msg_MODE_NAVIGATE || c.mode > picket_msg_MODE_FAILSAFE) {
    return "mode " + std::to_string(static_cast<long long>(c.mode)) + " is unknown";
  }
  if (const std::uint32_t n = wire::length(c.sightings);
      n > picket_msg_MAX_SIGHTINGS || wire::view(c.sightings).size() != n) {
    return std::to_string(n) + " sightings (at most " + std::to_string(picket_msg_MAX_SIGHTINGS) + ")";
  }
  if (classes.empty()) return std::nullopt;
  auto known = [&](std::string_view name) {
    return std::find(classes.begin(), classes.end(), name) != classes.end();
  };
  const std::string_view target = wire::view(c.target);
  if (!target.empty() && !known(target)) return "target '" + std::string(target) + "' is not a colour class here";
  for (const picket_msg_Sighting& s : wire::view(c.sightings)) {
    const std::string_view name = wire::view(s.intruder);
    if (!known(name)) return "sighting '" + std::string(name) + "' is not a colour class here";
  }
  return std::nullopt;
}

picket_msg_ClaimMode wire_mode(Mode m) {
  switch (m) {
    case Mode::kNavigate: return picket_msg_MODE_NAVIGATE;
    case Mode::kPursue: return picket_msg_MODE_PURSUE;
    case Mode::kSearch: return picket_msg_MODE_SEARCH;
    case Mode::kStop: return picket_msg_MODE_STOP;
    case Mode::kEscape: return picket_msg_MODE_ESCAPE;
    case Mode::kFailsafe: return picket_msg_MODE_FAILSAFE;
  }
  return picket_msg_MODE_NAVIGATE;
}

ClaimSample::ClaimSample(const Decision& d, const SonarScan& scan, const ImageView& view, const ClaimContext& ctx) {
  std::vector<const ColourSighting*> shown;
  shown.reserve(d.sightings.size());
  for (const ColourSighting& s : d.sightings) {
    if (s.visible()) shown.push_back(&s);
  }
  // the wire carries at most MAX_SIGHTINGS (fleet.idl): a noisy image with more blobs sends its largest
  if (shown.size() > picket_msg_MAX_SIGHTINGS) {
    std::stable_sort(shown.begin(), shown.end(), [](const ColourSighting* a, const ColourSighting* b) {
      return a->pixels_left + a->pixels_right > b->pixels_left + b->pixels_right;
    });
    shown.resize(picket_msg_MAX_SIGHTINGS);
  }
  sightings_.reserve(shown.size());
  for (const ColourSighting* s : shown) {
    picket_msg_Sighting m{};
    wire::assign(m.intruder, s->name);
    m.pixels_left = static_cast<std::uint32_t>(s->pixels_left);
    m.pixels_right = static_cast<std::uint32_t>(s->pixels_right);
    m.distance_m = s->distance_m ? static_cast<float>(*s->distance_m) : kNaNf;
    m.bearing_rad = static_cast<float>(view.bearing_of_column(s->centroid_x_px));
    sightings_.push_back(m);
  }
  sample_.robot_id = ctx.robot_id;
  sample_.session = ctx.session;
  sample_.seq = ctx.seq;
  sample_.frame = d.frame;
  sample_.sim_time_ns = static_cast<std::int64_t>(std::llround(d.sim_time_s * kNsPerS));
  sample_.mode = wire_mode(ctx.mode);
  wire::assign(sample_.target, d.target.value_or(""));
  sample_.target_distance_m = d.target_distance_m ? static_cast<float>(*d.target_distance_m) : kNaNf;
  sample_.target_bearing_rad = d.target_bearing_rad ? static_cast<float>(*d.target_bearing_rad) : kNaNf;
  sample_.has_pose = scan.has_odom;
  sample_.x_m = scan.odom_x_m;
  sample_.y_m = scan.odom_y_m;
  sample_.yaw_rad = scan.odom_yaw_rad;
  sample_.sightings = wire::borrow_seq(sightings_);
  sample_.left_rad_s = ctx.wheels.left_rad_s;
  sample_.right_rad_s = ctx.wheels.right_rad_s;
  sample_.decision_us = ctx.decision_us;
  sample_.stale_frames = ctx.stale_frames;
  sample_.refused = ctx.refused;
}

PresenceSample::PresenceSample(std::uint32_t robot_id, std::uint64_t session, std::uint32_t pid, std::string policy,
                               const std::optional<scenario::Pose2>& pose) {
  sample_.robot_id = robot_id;
  sample_.session = session;
  sample_.pid = pid;
  wire::assign(sample_.policy, policy);
  if (pose) {
    sample_.has_pose = true;
    sample_.x_m = pose->x_m;
    sample_.y_m = pose->y_m;
    sample_.yaw_rad = pose->yaw_rad;
  }
}

}  // namespace picket::robot
