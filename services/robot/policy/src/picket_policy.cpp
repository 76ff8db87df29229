// the picket policy's frame: perceive, place, merge, assign, choose a goal, avoid, drive
#include "picket/robot/picket_policy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "picket/robot/assignment.hpp"
#include "picket/robot/far_blob.hpp"

namespace picket::robot {
namespace {

constexpr double kPi = std::numbers::pi;
// a claim stamped this far ahead of our own frame comes from another run of the sim: ignored
constexpr double kFutureClaimS = 1.0;
// a frame this far behind the previous one comes from a restarted sim (its clock starts at 0 again)
constexpr double kClockRestartS = 2.0;
constexpr int kTeammatePoints = 8;  // points on a teammate's circle

// Webots' Pioneer 3-DX sample (pioneer3dx_collision_avoidance.c): weights of so0..so7 on the
// left wheel (first four) and on the right wheel (last four), a sensor counts below 1 m, a wheel
// weight above 100 turns the robot on the spot at 0.7 MAX_SPEED
constexpr std::array<double, kSonarCount> kBraitenbergLeft{150, 200, 300, 600, 0, 0, 0, 0};
constexpr std::array<double, kSonarCount> kBraitenbergRight{0, 0, 0, 0, 600, 300, 200, 150};
constexpr double kBraitenbergMinDistanceM = 1.0;
constexpr double kBraitenbergThreshold = 100.0;
constexpr double kBraitenbergTurnFraction = 0.7;

// true when a live teammate stands within 2 m straight ahead (inside a lane of +-0.6 m)
bool teammate_ahead(const std::vector<PeerClaim>& peers, bool has_pose, const Pose& pose) {
  if (!has_pose) return false;
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  for (const PeerClaim& p : peers) {
    if (!p.has_pose) continue;
    const double dx = p.x_m - pose.x_m;
    const double dy = p.y_m - pose.y_m;
    const double ahead = c * dx + s * dy;
    const double side = -s * dx + c * dy;
    if (ahead > 0.0 && ahead < 2.0 && std::abs(side) < 0.6) return true;
  }
  return false;
}

const PolicyConfig& validated(const PolicyConfig& config) {
  validate(config);
  return config;
}

PicketParams validated(PicketParams params) {
  validate_picket(params);
  return params;
}

}  // namespace

std::vector<ColourClass> hsv_colour_classes(const std::vector<ColourClass>& classes) {
  std::vector<ColourClass> out = classes;
  // the default (the thesis's blue and green) also looks for yellow, the third intruder colour of
  // the worlds; red is left out: the friendly robots are red
  const std::vector<ColourClass> thesis = thesis_colour_classes();
  const bool is_default = classes.size() == thesis.size() &&
                          std::equal(classes.begin(), classes.end(), thesis.begin(), [](const auto& a, const auto& b) {
                            return a.name == b.name && a.method == b.method;
                          });
  if (is_default) out.push_back(preset_colour_class("yellow", ColourMethod::kHsv));
  for (ColourClass& c : out) {
    if (c.method != ColourMethod::kThesisRgb) continue;
    if (const auto hsv = hsv_preset(c.name)) {
      c.method = ColourMethod::kHsv;
      c.hsv = *hsv;
    }
  }
  return out;
}

PicketPolicy::PicketPolicy(const PolicyConfig& config, PicketParams params, Avoidance avoidance)
    : config_(validated(config)),
      params_(validated(params)),
      avoidance_(avoidance),
      detector_(hsv_colour_classes(config_.perception.colour_classes),
                [&] {
                  BlobDetectorConfig b = params.blobs;
                  b.produce_masks = b.produce_masks || config_.perception.produce_masks;
                  return b;
                }()),
      board_(params.board),
      obstacles_(params.planner, params.body),
      escape_(params.escape),
      explorer_(params.explorer),
      mover_watch_(params.movers),
      footsteps_(params.footsteps),
      route_(params.footsteps) {}

void PicketPolicy::observe_fleet(std::uint32_t self_id, std::span<const PeerClaim> claims) {
  self_id_ = self_id;
  claims_.assign(claims.begin(), claims.end());
}

std::vector<PeerClaim> PicketPolicy::live_peers(double now_s) const {
  std::vector<PeerClaim> out;
  for (const PeerClaim& c : claims_) {
    if (c.robot_id == self_id_) continue;
    const double age = now_s - c.sim_time_s;
    if (age > params_.claim_expiry_s || age < -kFutureClaimS) continue;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const PeerClaim& a, const PeerClaim& b) { return a.robot_id < b.robot_id; });
  return out;
}

void PicketPolicy::start_over() {
  board_ = TargetBoard(params_.board);
  obstacles_ = ObstacleMemory(params_.planner, params_.body);
  escape_ = WedgeEscape(params_.escape);
  explorer_ = Explorer(params_.explorer);
  mover_watch_ = MoverWatch(params_.movers);
  footsteps_ = Footsteps(params_.footsteps);
  route_ = FootstepRoute(params_.footsteps);
  movers_now_.clear();
  yield_side_ = 0;
  yield_at_s_ = -1e9;
  depth_points_.clear();
  assigned_id_ = 0;
  role_ = Role{};
  last_heading_rad_ = 0.0;
  lost_side_ = 1.0;
  last_bearing_rad_ = 0.0;
  far_lead_.reset();
  holding_watch_ = false;
  braitenberg_state_ = BraitenbergState::kForward;
}

Decision PicketPolicy::decide(const SonarScan& sonar, const ImageView& image) {
  Decision out;
  out.frame = sonar.frame;
  out.sim_time_s = sonar.sim_time_s;
  const double now = sonar.sim_time_s;
  // tracks, memory, timers and teammates' claims are in the old sim's time: they would hold for as long
  // as the old run had lasted
  if (last_now_s_ && std::isfinite(now) && now < *last_now_s_ - kClockRestartS) start_over();
  if (std::isfinite(now)) last_now_s_ = now;
  const PursuitParams& pursuit = params_.pursuit;
  const bool has_pose = sonar.has_odom && std::isfinite(sonar.odom_x_m) && std::isfinite(sonar.odom_y_m) &&
                        std::isfinite(sonar.odom_yaw_rad);
  const Pose pose{sonar.odom_x_m, sonar.odom_y_m, sonar.odom_yaw_rad};

  // 1. perception: one sighting per blob
  out.segmented = true;
  out.image_valid = detector_.detect(image, out.sightings);
  if (!out.image_valid) ++bad_frames_;
  std::vector<double> bearings(out.sightings.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<SeenIntruder> own;
  std::vector<std::size_t> own_sighting;
  for (std::size_t i = 0; i < out.sightings.size(); ++i) {
    const ColourSighting& s = out.sightings[i];
    if (image.has_intrinsics()) bearings[i] = image.bearing_of_column(s.centroid_x_px);
    if (!has_pose || !s.distance_m) continue;
    if (auto at = place_sighting(pose.x_m, pose.y_m, pose.yaw_rad, *s.distance_m, bearings[i], pursuit.camera_forward_m,
                                 pursuit.centre_offset_m)) {
      own.push_back({s.name, *at, now, self_id_});
      own_sighting.push_back(i);
    }
  }

  // 2. teammates' sightings into the board; 3. the shared assignment rule
  const std::vector<PeerClaim> peers = live_peers(now);
  std::vector<SeenIntruder> peer_seen;
  for (std::size_t p = 0; p < peers.size(); ++p) {
    const PeerClaim& c = peers[p];
    if (!c.has_pose) continue;
    footsteps_.record(c.robot_id, c.sim_time_s, {c.x_m, c.y_m});
    for (const PeerSighting& s : c.sightings) {
      if (auto at = place_sighting(c.x_m, c.y_m, c.yaw_rad, s.distance_m, s.bearing_rad, pursuit.camera_forward_m,
                                   pursuit.centre_offset_m)) {
        peer_seen.push_back({s.colour, *at, c.sim_time_s, c.robot_id});
      }
    }
  }
  const std::optional<WorldPoint> assigned_before = [&]() -> std::optional<WorldPoint> {
    for (const Track& t : board_.tracks()) {
      if (t.id == assigned_id_) return t.predicted(now, 1.0);
    }
    return std::nullopt;
  }();
  const std::vector<std::size_t> own_tracks = board_.update(now, own, peer_seen);
  const std::vector<Track>& tracks = board_.tracks();

  Role role;
  std::vector<WorldPoint> targets;
  std::optional<WorldPoint> follower_of_mine;  // where the follower of a backup's target stands
  std::uint32_t follower_id = 0;               // and who it is
  if (has_pose) {
    targets.reserve(tracks.size());
    for (const Track& t : tracks) targets.push_back(t.predicted(now, 1.0));
    std::vector<Agent> agents;
    Agent self;
    self.id = self_id_;
    self.at = {pose.x_m, pose.y_m};
    self.following = assigned_before;
    self.sees = own_tracks;
    agents.push_back(std::move(self));
    for (std::size_t p = 0; p < peers.size(); ++p) {
      const PeerClaim& c = peers[p];
      if (!c.has_pose || !c.active) continue;
      Agent a;
      a.id = c.robot_id;
      a.at = {c.x_m, c.y_m};
      if (!c.target.empty()) {
        a.following = place_sighting(c.x_m, c.y_m, c.yaw_rad, c.target_distance_m, c.target_bearing_rad,
                                     pursuit.camera_forward_m, pursuit.centre_offset_m);
      }
      for (const SeenIntruder& s : peer_seen) {
        if (s.seer != c.robot_id) continue;
        const int t = board_.find(s.colour, s.at);
        if (t >= 0) a.sees.push_back(static_cast<std::size_t>(t));
      }
      agents.push_back(std::move(a));
    }
    const std::vector<Role> roles = assign_roles(agents, targets, params_.assignment);
    role = roles[0];
    if (role.backup) {
      for (std::size_t k = 1; k < roles.size(); ++k) {
        if (roles[k].target == role.target && !roles[k].backup) {
          follower_of_mine = agents[k].at;
          follower_id = agents[k].id;
        }
      }
    }
  }
  // without a pose there is no shared frame and no track: the blob branch below approaches
  const std::optional<std::size_t> mine = role.target;
  role_ = role;
  assigned_id_ = mine ? tracks[*mine].id : 0;
  if (!role.backup) holding_watch_ = false;

  // 4. obstacles: sonar, depth image, teammates
  obstacles_.begin_frame(now, has_pose, pose);
  obstacles_.add_sonar(sonar);
  depth_obstacle_points(image, params_.depth, depth_points_);
  for (const DepthPoint& d : depth_points_) obstacles_.add_local({d.x_m, d.y_m});
  if (has_pose) {
    const double c = std::cos(pose.yaw_rad);
    const double s = std::sin(pose.yaw_rad);
    for (const PeerClaim& p : peers) {
      if (!p.has_pose) continue;
      const double dx = p.x_m - pose.x_m;
      const double dy = p.y_m - pose.y_m;
      if (std::hypot(dx, dy) > params_.teammate_horizon_m) continue;
      for (int k = 0; k < kTeammatePoints; ++k) {
        const double a = 2.0 * kPi * k / kTeammatePoints;
        const double wx = dx + params_.teammate_radius_m * std::cos(a);
        const double wy = dy + params_.teammate_radius_m * std::sin(a);
        obstacles_.add_transient({c * wx + s * wy, -s * wx + c * wy});
      }
    }
  }
  const std::vector<LocalPoint>& points = obstacles_.points();
  // bodies closing on the robot faster than a static surface could; teammates and intruders are
  // kept clear of by their own rules (their positions are known), so a mover at one of them is it
  movers_now_.clear();
  if (params_.movers.clearance_m > 0.0) mover_watch_.update(now, has_pose, pose, sonar, params_.body);
  if (has_pose && params_.movers.clearance_m > 0.0) {
    for (const PeerClaim& p : peers) {
      if (p.has_pose) mover_watch_.forget_near(p.x_m, p.y_m, params_.movers.exclude_m);
    }
    for (const WorldPoint& t : targets) mover_watch_.forget_near(t.x_m, t.y_m, params_.movers.exclude_m);
    movers_now_ = mover_watch_.movers(pose);
  }

  // 5. the goal: pursue, follow by prediction through a dropout, search, or explore
  Goal goal;
  Mode mode = Mode::kNavigate;
  auto pursue = [&](double bearing, double distance, const Track* track) {
    const double err = distance - pursuit.standoff_m;
    double radial = 0.0;
    if (track != nullptr && has_pose) {
      radial = track->vx_m_s * std::cos(pose.yaw_rad + bearing) + track->vy_m_s * std::sin(pose.yaw_rad + bearing);
    }
    goal.heading_rad = bearing;
    goal.speed_m_s = std::clamp(pursuit.feedforward * radial + pursuit.gain_per_s * err, -params_.planner.max_reverse_m_s,
                                pursuit.max_speed_m_s);
    mode = std::abs(err) <= pursuit.hold_band_m ? Mode::kStop : Mode::kPursue;
    out.target_distance_m = distance;
    out.target_bearing_rad = bearing;
  };
  // this robot's own nearest blob of track `track`, if it sees it
  auto own_blob = [&](std::size_t track) {
    std::optional<std::size_t> blob;
    for (std::size_t k = 0; k < own_tracks.size(); ++k) {
      if (own_tracks[k] != track) continue;
      const std::size_t i = own_sighting[k];
      if (!blob || *out.sightings[i].distance_m < *out.sightings[*blob].distance_m) blob = i;
    }
    return blob;
  };
  // the way to a place: straight while that gets nearer; stalled (a wall across the straight way,
  // the L of a bend), along the footsteps of `guide` (a teammate that saw the place from their end)
  bool routed = false;
  auto route_to = [&](std::uint64_t errand, const WorldPoint& place, std::uint32_t guide, double until_s) {
    routed = true;
    const bool has_guide = guide != 0 && guide != self_id_;
    const std::span<const Step> trail = has_guide ? footsteps_.trail(guide) : std::span<const Step>{};
    const std::size_t end = has_guide ? footsteps_.steps_until(guide, until_s) : 0;
    const WorldPoint to = route_.update(now, errand, {pose.x_m, pose.y_m}, place, guide, trail, end);
    return wrap_angle(std::atan2(to.y_m - pose.y_m, to.x_m - pose.x_m) - pose.yaw_rad);
  };
  constexpr std::uint64_t kSearchErrand = 1ULL << 32;
  constexpr std::uint64_t kWatchErrand = 2ULL << 32;
  // a blob seen only from beyond depth range that no known track explains (own or teammates'
  // sightings, by bearing): a robot without a follower's role (a spare, or a backup, whose watch
  // list then cannot explain it either) drives toward it until depth places it and the rule
  // hands it out, and a spare on along its last world bearing for a while when it drops out of
  // view. A follower never detours.
  std::optional<double> far_heading;  // robot frame: toward the unexplained far blob, seen or remembered
  if (!has_pose || (mine && !role.backup) || now < (far_lead_ ? far_lead_->t_s : now)) far_lead_.reset();
  if (has_pose && (!mine || role.backup)) {
    std::vector<FarBlob> far_blobs;
    for (std::size_t i = 0; i < out.sightings.size(); ++i) {
      const ColourSighting& s = out.sightings[i];
      if (s.distance_m || !std::isfinite(bearings[i]) || !s.visible()) continue;
      double half = 0.0;
      if (image.has_intrinsics() && s.box.width > 0) {
        half = 0.5 * std::abs(image.bearing_of_column(s.box.x) - image.bearing_of_column(s.box.x + s.box.width - 1));
      }
      far_blobs.push_back({s.name, bearings[i], half, s.total_pixels()});
    }
    std::vector<KnownTarget> known;
    known.reserve(tracks.size());
    for (std::size_t k = 0; k < tracks.size(); ++k) known.push_back({tracks[k].colour, targets[k]});
    const WorldPoint camera{pose.x_m + pursuit.camera_forward_m * std::cos(pose.yaw_rad),
                            pose.y_m + pursuit.camera_forward_m * std::sin(pose.yaw_rad)};
    // teammates driving toward far blobs: their claims name the blob with a bearing and no distance
    std::vector<FarClaim> far_claims;
    for (const PeerClaim& c : peers) {
      if (!c.has_pose || !c.active || c.target.empty() || std::isfinite(c.target_distance_m) ||
          !std::isfinite(c.target_bearing_rad)) {
        continue;
      }
      far_claims.push_back({c.robot_id, c.target,
                            {c.x_m + pursuit.camera_forward_m * std::cos(c.yaw_rad),
                             c.y_m + pursuit.camera_forward_m * std::sin(c.yaw_rad)},
                            c.yaw_rad + c.target_bearing_rad});
    }
    if (auto pick = far_blob_to_approach(far_blobs, camera, pose.yaw_rad, known, params_.far_blob, self_id_,
                                         far_claims)) {
      far_heading = far_blobs[*pick].bearing_rad;
      far_lead_ = FarLead{far_blobs[*pick].colour, wrap_angle(pose.yaw_rad + far_blobs[*pick].bearing_rad),
                          far_blobs[*pick].half_width_rad, now};
    } else if (far_lead_ && !mine && now - far_lead_->t_s <= params_.far_blob.memory_s) {
      // out of view (avoidance or an escape turned the camera away): a far blob's direction
      // barely changes over a few metres, so its last world bearing still leads a spare to it,
      // until a track explains it. A backup goes back to its watch at once (its watch is what
      // makes a takeover fast; only a blob in view is worth leaving it for).
      const FarBlob remembered{far_lead_->colour, wrap_angle(far_lead_->world_bearing_rad - pose.yaw_rad),
                               far_lead_->half_width_rad, 0};
      if (far_blob_explained(remembered, camera, pose.yaw_rad, known, params_.far_blob) ||
          far_blob_yielded(remembered, camera, pose.yaw_rad, self_id_, far_claims, params_.far_blob)) {
        far_lead_.reset();
      } else {
        far_heading = remembered.bearing_rad;
      }
    } else {
      far_lead_.reset();
    }
  }
  if (far_heading) holding_watch_ = false;

  if (mine && role.backup && !far_heading) {
    // a backup: stand where every watched target is in view, its follower clear of the line of sight
    const Track& t = tracks[*mine];
    out.target = t.colour;
    const std::optional<std::size_t> blob = own_blob(*mine);
    if (blob && std::isfinite(bearings[*blob])) {
      out.target_distance_m = *out.sightings[*blob].distance_m;
      out.target_bearing_rad = bearings[*blob];
    } else {
      const WorldPoint p = targets[*mine];
      out.target_distance_m = std::max(0.0, std::hypot(p.x_m - pose.x_m, p.y_m - pose.y_m) - pursuit.centre_offset_m -
                                                pursuit.camera_forward_m);
      out.target_bearing_rad = wrap_angle(std::atan2(p.y_m - pose.y_m, p.x_m - pose.x_m) - pose.yaw_rad);
    }
    std::vector<WorldPoint> watched;
    for (std::size_t w : role.watch) watched.push_back(targets[w]);
    const WatchGoal watch = watch_goal({pose.x_m, pose.y_m}, watched, follower_of_mine, params_.watch);
    const double dx = watch.stand.x_m - pose.x_m;
    const double dy = watch.stand.y_m - pose.y_m;
    const double away = std::hypot(dx, dy);
    holding_watch_ = away <= (holding_watch_ ? params_.watch.leave_m : params_.watch.arrive_m);
    if (holding_watch_) {
      // holding on purpose (the monitor's "stop with a target"), facing the watched targets
      goal = {wrap_angle(std::atan2(watch.look_at.y_m - pose.y_m, watch.look_at.x_m - pose.x_m) - pose.yaw_rad), 0.0};
      mode = Mode::kStop;
    } else {
      // its follower's footsteps lead near the target when the straight way is walled off
      goal = {route_to(kWatchErrand | t.id, watch.stand, follower_id, now), std::min(params_.watch.speed_m_s, 0.6 * away)};
      mode = Mode::kNavigate;
    }
  } else if (mine && !role.backup) {
    const Track& t = tracks[*mine];
    out.target = t.colour;
    const std::optional<std::size_t> blob = own_blob(*mine);
    if (blob && std::isfinite(bearings[*blob])) {
      last_bearing_rad_ = bearings[*blob];
      lost_side_ = last_bearing_rad_ >= 0.0 ? 1.0 : -1.0;
      pursue(bearings[*blob], *out.sightings[*blob].distance_m, &t);
    } else {
      const WorldPoint p = t.predicted(now, 2.0);
      const double dx = p.x_m - pose.x_m;
      const double dy = p.y_m - pose.y_m;
      const double heading = wrap_angle(std::atan2(dy, dx) - pose.yaw_rad);
      const double centre = std::hypot(dx, dy);
      const double face = std::max(0.0, centre - pursuit.centre_offset_m - pursuit.camera_forward_m);
      if (t.self_last_seen_s >= 0.0 && now - t.self_last_seen_s <= pursuit.dropout_s) {
        pursue(heading, face, &t);  // a dropout, not a loss
      } else {
        mode = Mode::kSearch;
        out.target_distance_m = face;
        out.target_bearing_rad = heading;
        if (centre > pursuit.arrive_radius_m) {
          // straight to where it was; stalled, along the footsteps of the teammate that saw it last,
          // up to where that teammate stood when it saw it
          goal = {route_to(kSearchErrand | t.id, p, t.seer, t.last_seen_s), pursuit.search_speed_m_s};
        } else {
          goal = {lost_side_ * 0.5 * kPi, 0.0};  // where it was: turn toward the side it left
        }
      }
    }
  } else {
    // nothing assigned (or a backup drawn by an unexplained far blob). Without odometry: the
    // nearest measured blob, by its own bearing and depth, else the largest far blob. With it:
    // the unexplained far blob. Else explore.
    std::optional<std::size_t> near;
    std::optional<std::size_t> far;
    for (std::size_t i = 0; i < out.sightings.size(); ++i) {
      if (!std::isfinite(bearings[i])) continue;
      if (out.sightings[i].distance_m) {
        if (!near || *out.sightings[i].distance_m < *out.sightings[*near].distance_m) near = i;
      } else if (!far || out.sightings[i].total_pixels() > out.sightings[*far].total_pixels()) {
        far = i;
      }
    }
    if (!has_pose && near) {
      out.target = out.sightings[*near].name;
      lost_side_ = bearings[*near] >= 0.0 ? 1.0 : -1.0;
      pursue(bearings[*near], *out.sightings[*near].distance_m, nullptr);
    } else if (has_pose && far_heading) {
      // on the way to follow it: the claim names it (bearing, no distance: beyond depth range), so
      // teammates that see it too leave it to the nearer of us and the fleet spreads over the intruders
      goal = {*far_heading, pursuit.search_speed_m_s};
      mode = Mode::kSearch;
      out.target = far_lead_->colour;
      out.target_bearing_rad = *far_heading;
    } else if (far && !has_pose) {
      goal = {bearings[*far], pursuit.search_speed_m_s};
      mode = Mode::kSearch;
    } else {
      goal = {explorer_.goal_heading(now, has_pose, pose, points, params_.body, params_.planner),
              params_.explorer.speed_m_s};
      mode = Mode::kNavigate;
      // a teammate just ahead blocks the way (a file of robots in a passage): wait, do not turn back
      if (std::abs(goal.heading_rad) > 0.5 * kPi && teammate_ahead(peers, has_pose, pose)) goal = {0.0, 0.0};
    }
  }

  if (!routed) route_.reset();

  // 6. the wheels
  const double max_wheel = config_.drive.max_wheel_speed_rad_s;
  if (avoidance_ == Avoidance::kPlanner) {
    double v = 0.0;
    double w = 0.0;
    if (auto esc = escape_.update(now, has_pose, pose, sonar, points, goal.heading_rad, params_.body, params_.planner)) {
      mode = Mode::kEscape;
      v = esc->speed_m_s;
      w = esc->turn_rad_s;
      explorer_.reset_commitment();
    } else {
      const PlannedMotion m = plan_motion(points, goal.heading_rad, goal.speed_m_s, last_heading_rad_, params_.body,
                                          params_.planner);
      last_heading_rad_ = m.heading_rad;
      v = m.speed_m_s;
      w = m.turn_rad_s;
      if (!movers_now_.empty()) {
        // a body moving toward the robot: the speed along its axis that lets it pass (on, slower,
        // stopped or backing), within the room the static obstacles leave ahead and behind
        const PlannerConfig& pc = params_.planner;
        auto room = [&](double clear) {
          return std::clamp((clear - pc.stop_clearance_m) / (pc.slow_clearance_m - pc.stop_clearance_m), 0.0, 1.0);
        };
        const double ahead = pc.max_speed_m_s * room(m.ahead_clearance_m);
        const double behind = pc.max_reverse_m_s * room(clearance_along(points, kPi, params_.body, pc, true));
        const int prefer = now - yield_at_s_ <= params_.movers.commit_s ? yield_side_ : 0;
        const double yielded = yield_speed(movers_now_, v, -behind, ahead, params_.movers, prefer);
        if (yielded != v) {
          yield_side_ = yielded > v ? 1 : -1;
          yield_at_s_ = now;
          v = yielded;
          ++yields_;
        }
      }
    }
    escape_.commanded(v, w);
    out.wheels = wheels_for(v, w, params_.body, max_wheel);
  } else {
    out.wheels = braitenberg(sonar, goal, mode);
  }
  if (has_pose) explorer_.visit(pose);
  out.mode = mode;
  return out;
}

WheelCommand PicketPolicy::braitenberg(const SonarScan& sonar, const Goal& goal, Mode& mode) {
  const double max_speed = config_.drive.max_wheel_speed_rad_s;
  double left = 0.0;
  double right = 0.0;
  for (std::size_t i = 0; i < kSonarCount; ++i) {
    const double d = sonar.range_m[i];
    if (!std::isfinite(d) || d >= kBraitenbergMinDistanceM) continue;  // no echo or far: no weight
    const double modifier = 1.0 - std::max(d, 0.0) / kBraitenbergMinDistanceM;
    left += kBraitenbergLeft[i] * modifier;
    right += kBraitenbergRight[i] * modifier;
  }
  const bool left_blocked = left > kBraitenbergThreshold;
  const bool right_blocked = right > kBraitenbergThreshold;
  switch (braitenberg_state_) {
    case BraitenbergState::kForward:
      if (left_blocked) {
        braitenberg_state_ = BraitenbergState::kLeft;
      } else if (right_blocked) {
        braitenberg_state_ = BraitenbergState::kRight;
      }
      break;
    case BraitenbergState::kLeft:
    case BraitenbergState::kRight:
      if (!left_blocked && !right_blocked) braitenberg_state_ = BraitenbergState::kForward;
      break;
  }
  const double turn = kBraitenbergTurnFraction * max_speed;
  if (braitenberg_state_ == BraitenbergState::kLeft) {
    mode = Mode::kNavigate;
    return {turn, -turn};  // obstacle on the left: spin right
  }
  if (braitenberg_state_ == BraitenbergState::kRight) {
    mode = Mode::kNavigate;
    return {-turn, turn};
  }
  // free: the pursuit's goal, steered directly
  const PlannerConfig& p = params_.planner;
  const double w = std::clamp(p.turn_gain * wrap_angle(goal.heading_rad), -p.max_turn_rad_s, p.max_turn_rad_s);
  const double alignment = std::clamp(1.0 - std::abs(goal.heading_rad) / p.turn_in_place_rad, 0.0, 1.0);
  const double v = goal.speed_m_s >= 0.0 ? std::min(goal.speed_m_s, p.max_speed_m_s) * alignment
                                         : std::max(goal.speed_m_s, -p.max_reverse_m_s);
  return wheels_for(v, w, params_.body, max_speed);
}

}  // namespace picket::robot
