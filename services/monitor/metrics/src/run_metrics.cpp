#include "picket/monitor/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "picket/monitor/percentile.hpp"

namespace picket::monitor {
namespace {

// the most claims kept waiting for a truth frame that has not arrived yet
constexpr std::size_t kMaxPendingClaims = 4096;
// the most events kept for the report (counts are always complete)
constexpr std::size_t kMaxEventsKept = 20000;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

const BodySample* find_robot_body(const TruthFrame& t, std::uint32_t id) {
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kRobot && b.robot_id == id) return &b;
  }
  return nullptr;
}

const BodySample* find_body(const TruthFrame& t, const std::string& name) {
  for (const auto& b : t.bodies) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

// running min / max / mean of finite values
struct Stat {
  std::size_t n{0};
  double sum{0.0};
  double min{kNaN};
  double max{kNaN};
  void add(double v) {
    if (!std::isfinite(v)) return;
    min = n == 0 ? v : std::min(min, v);
    max = n == 0 ? v : std::max(max, v);
    sum += v;
    ++n;
  }
  double mean() const { return n == 0 ? kNaN : sum / static_cast<double>(n); }
};

LatencyStats latency_of(const std::vector<double>& samples) {
  LatencyStats s;
  s.samples = samples.size();
  if (samples.empty()) return s;
  s.p50_ms = percentile(samples, 50.0);
  s.p99_ms = percentile(samples, 99.0);
  s.max_ms = *std::max_element(samples.begin(), samples.end());
  return s;
}

void add_counts(SelectionCounts& into, const SelectionCounts& c) {
  into.compared += c.compared;
  into.agreeing += c.agreeing;
  into.strict_agreeing += c.strict_agreeing;
  into.contested += c.contested;
  into.contested_agreeing += c.contested_agreeing;
  into.unmatched += c.unmatched;
  into.unattributed += c.unattributed;
}

// the value of a series at time t: its last sample at or before t (the first sample before it)
double value_at(const std::vector<double>& t_s, const std::vector<double>& v, double t) {
  if (t_s.empty()) return kNaN;
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const std::size_t i = it == t_s.begin() ? 0 : static_cast<std::size_t>(it - t_s.begin()) - 1;
  return v[i];
}

}  // namespace

std::uint32_t scaled_visibility_pixels(int width_px, int height_px) {
  const double pixels = static_cast<double>(std::max(width_px, 0)) * std::max(height_px, 0);
  const double scaled = std::ceil(kThesisSearchPixels * pixels / kThesisImagePixels);
  return static_cast<std::uint32_t>(std::max(scaled, 1.0));
}

MetricsConfig metrics_config_for(const scenario::Scenario& sc) {
  MetricsConfig c;
  c.min_visible_pixels = scaled_visibility_pixels(sc.camera.width_px, sc.camera.height_px);
  c.camera_forward_m = sc.camera.mount_forward_m;
  return c;
}

const char* collision_type_name(CollisionType type) {
  switch (type) {
    case CollisionType::kRobotObstacle: return "robot_obstacle";
    case CollisionType::kRobotWall: return "robot_wall";
    case CollisionType::kRobotRobot: return "robot_robot";
    case CollisionType::kRobotIntruder: return "robot_intruder";
    case CollisionType::kOther: return "other";
  }
  return "other";
}

std::size_t CollisionSummary::total() const {
  return count(CollisionType::kRobotObstacle) + count(CollisionType::kRobotWall) +
         count(CollisionType::kRobotRobot) + count(CollisionType::kRobotIntruder);
}

RunMetrics::RunMetrics(const scenario::Scenario& sc) : RunMetrics(sc, metrics_config_for(sc)) {}

RunMetrics::RunMetrics(const scenario::Scenario& sc, const MetricsConfig& config)
    : scenario_(sc), config_(config), floor_(make_floor_map(sc)), classes_(sc) {
  register_metrics();
  for (const auto& f : floor_.static_bodies) known_kinds_[f.name] = f.kind;
  for (const auto& f : floor_.moving_bodies) known_kinds_[f.name] = f.kind;
  for (const auto& name : floor_.intruders) {
    known_kinds_[name] = BodyKind::kIntruder;
    intruder_names_.push_back(name);
    intruders_[name];
    coverage_.seen[name];
    coverage_.followed[name];
  }
}

void RunMetrics::register_metrics() {
  // each metric: one file and one line here
  auto claims = std::make_unique<ClaimCountMetric>();
  claim_count_ = claims.get();
  metrics_.push_back(std::move(claims));

  CoverageSettings cov;
  cov.min_visible_pixels = config_.min_visible_pixels;
  cov.claim_stale_frames = config_.claim_stale_frames;
  cov.camera_forward_m = config_.camera_forward_m;
  auto coverage = std::make_unique<CoverageMetric>(scenario_, cov);
  coverage_metric_ = coverage.get();
  metrics_.push_back(std::move(coverage));

  std::vector<std::string> types;
  for (std::size_t i = 0; i < kCollisionTypes; ++i) types.emplace_back(collision_type_name(static_cast<CollisionType>(i)));
  auto stuck = std::make_unique<StuckMetric>(
      StuckSettings{}, [this](const std::string& a, const std::string& b) { return static_cast<std::size_t>(classify(a, b)); },
      types);
  stuck_ = stuck.get();
  metrics_.push_back(std::move(stuck));
}

void RunMetrics::add_refused_claim(std::uint32_t robot_id, const std::string& reason) {
  claim_count_->add_refused(robot_id, reason);
}

BodyKind RunMetrics::kind_of(const std::string& name) const {
  if (const auto it = known_kinds_.find(name); it != known_kinds_.end()) return it->second;
  if (starts_with(name, "robot_")) return BodyKind::kRobot;
  if (starts_with(name, "wall")) return BodyKind::kWall;
  return BodyKind::kObstacle;
}

CollisionType RunMetrics::classify(const std::string& a, const std::string& b) const {
  BodyKind ka = kind_of(a);
  BodyKind kb = kind_of(b);
  if (ka != BodyKind::kRobot) std::swap(ka, kb);
  if (ka != BodyKind::kRobot) return CollisionType::kOther;
  switch (kb) {
    case BodyKind::kRobot: return CollisionType::kRobotRobot;
    case BodyKind::kIntruder: return CollisionType::kRobotIntruder;
    case BodyKind::kWall: return CollisionType::kRobotWall;
    case BodyKind::kObstacle: return CollisionType::kRobotObstacle;
  }
  return CollisionType::kOther;
}

double RunMetrics::intruder_half_length(const std::string& name) const {
  for (const auto& i : scenario_.intruders) {
    if (i.name == name) return 0.5 * i.length_m;
  }
  return 0.5 * scenario::kPioneerLength_m;
}

double RunMetrics::intruder_half_width(const std::string& name) const {
  for (const auto& i : scenario_.intruders) {
    if (i.name == name) return 0.5 * i.width_m;
  }
  return 0.5 * scenario::kPioneerWidth_m;
}

void RunMetrics::add_truth(const TruthFrame& t) {
  if (last_frame_ && t.frame <= *last_frame_) return;  // duplicate or out of order: counted once only
  if (last_frame_ && t.frame > *last_frame_ + 1) frames_missed_ += t.frame - *last_frame_ - 1;
  last_frame_ = t.frame;
  ++frames_;
  if (!std::isfinite(first_t_s_)) first_t_s_ = t.t_s;
  last_t_s_ = t.t_s;
  if (std::isfinite(t.rtf)) rtf_ = t.rtf;
  for (const auto& b : t.bodies) {
    if (!known_kinds_.contains(b.name)) known_kinds_[b.name] = b.kind;
  }

  add_process(t);
  add_collisions(t);
  add_bodies(t);
  add_robot_geometry(t);
  add_coverage(t);
  for (const auto& m : metrics_) m->add_truth(t);

  window_.push_back(t);
  while (window_.size() > std::max<std::size_t>(config_.window_frames, 1)) window_.pop_front();

  // claims that arrived before their truth frame
  std::deque<ClaimSample> still_pending;
  for (auto& c : pending_claims_) {
    if (c.frame > t.frame) {
      still_pending.push_back(std::move(c));
    } else if (const TruthFrame* match = window_frame(c.frame)) {
      evaluate_claim(c, *match);
    } else {
      ++selection_[c.robot_id].counts.unmatched;
    }
  }
  pending_claims_ = std::move(still_pending);
}

void RunMetrics::add_process(const TruthFrame& t) {
  for (const auto& r : t.robots) {
    latest_robots_[r.robot_id] = r;
    if (r.session != 0) sessions_[r.robot_id].insert(r.session);
    if (r.watchdog_stopped) ++watchdog_frames_[r.robot_id];
    if (r.frames_answered == 0 || !std::isfinite(r.last_latency_ms)) continue;
    const auto last = latency_last_frame_.find(r.robot_id);
    if (last != latency_last_frame_.end() && last->second == r.last_answered_frame) continue;
    latency_last_frame_[r.robot_id] = r.last_answered_frame;
    latency_samples_[r.robot_id].push_back(r.last_latency_ms);
  }
}

void RunMetrics::add_collisions(const TruthFrame& t) {
  std::map<Pair, std::size_t> now;
  for (const auto& c : t.contacts) {
    if (c.a.empty() || c.b.empty() || c.a == c.b) continue;
    Pair p = c.a < c.b ? Pair{c.a, c.b} : Pair{c.b, c.a};
    if (now.contains(p)) continue;
    if (const auto it = ongoing_.find(p); it != ongoing_.end()) {
      auto& e = collisions_.episodes[it->second];
      e.last_frame = t.frame;
      e.end_s = t.t_s;
      now.emplace(std::move(p), it->second);
      continue;
    }
    CollisionEpisode e;
    e.a = p.a;
    e.b = p.b;
    e.type = classify(p.a, p.b);
    e.first_frame = e.last_frame = t.frame;
    e.start_s = e.end_s = t.t_s;
    ++collisions_.by_type[static_cast<std::size_t>(e.type)];
    collisions_.episodes.push_back(std::move(e));
    now.emplace(std::move(p), collisions_.episodes.size() - 1);
  }
  ongoing_ = std::move(now);
}

void RunMetrics::add_bodies(const TruthFrame& t) {
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kRobot || b.kind == BodyKind::kWall) continue;
    if (b.kind == BodyKind::kObstacle &&
        std::none_of(floor_.moving_bodies.begin(), floor_.moving_bodies.end(),
                     [&](const Footprint& f) { return f.name == b.name; })) {
      continue;  // a static obstacle (the sim may list them once): the scenario has it
    }
    if (b.kind == BodyKind::kIntruder && !intruders_.contains(b.name)) {
      // an intruder the scenario did not name: coverage counts it from now on, zero before
      intruder_names_.push_back(b.name);
      intruders_[b.name];
      coverage_.seen[b.name].assign(coverage_.t_s.size(), 0.0);
      coverage_.followed[b.name].assign(coverage_.t_s.size(), 0.0);
    }
    auto& s = body_series_[b.name];
    s.kind = b.kind;
    const double step = s.x_m.empty() ? 0.0 : std::hypot(b.x_m - s.x_m.back(), b.y_m - s.y_m.back());
    s.path_m.push_back((s.path_m.empty() ? 0.0 : s.path_m.back()) + step);
    s.t_s.push_back(t.t_s);
    s.x_m.push_back(b.x_m);
    s.y_m.push_back(b.y_m);
    if (!s.moving_since_s && b.speed_m_s() > config_.moving_speed_m_s) s.moving_since_s = t.t_s;
  }
}

void RunMetrics::add_robot_geometry(const TruthFrame& t) {
  // moving obstacles where the truth puts them now
  std::vector<Footprint> moving;
  for (const auto& f : floor_.moving_bodies) {
    if (const BodySample* b = find_body(t, f.name)) {
      Footprint now = f;
      now.x_m = b->x_m;
      now.y_m = b->y_m;
      now.yaw_rad = b->yaw_rad;
      moving.push_back(std::move(now));
    }
  }
  const double r = config_.footprint_radius_m;
  for (const auto& robot : t.bodies) {
    if (robot.kind != BodyKind::kRobot) continue;
    auto& s = robot_series_[robot.robot_id];
    s.t_s.push_back(t.t_s);
    s.x_m.push_back(robot.x_m);
    s.y_m.push_back(robot.y_m);
    s.yaw_rad.push_back(robot.yaw_rad);

    double best = std::numeric_limits<double>::infinity();
    std::string nearest;
    auto consider = [&](double d, const std::string& name) {
      if (d < best) {
        best = d;
        nearest = name;
      }
    };
    for (const auto& f : floor_.static_bodies) consider(distance_to_footprint(f, robot.x_m, robot.y_m) - r, f.name);
    for (const auto& f : moving) consider(distance_to_footprint(f, robot.x_m, robot.y_m) - r, f.name);
    for (const auto& other : t.bodies) {
      if (other.kind != BodyKind::kRobot || other.robot_id == robot.robot_id) continue;
      consider(std::hypot(other.x_m - robot.x_m, other.y_m - robot.y_m) - 2.0 * r, other.name);
    }
    s.clearance_m.push_back(std::isfinite(best) ? best : kNaN);
    auto& c = clearance_[robot.robot_id];
    if (best < c.min_m) {
      c.min_m = best;
      c.nearest = nearest;
      c.at_s = t.t_s;
    }

    // passage centring: the nearest static surface square to the heading on each side
    std::optional<double> left;
    std::optional<double> right;
    const double half_pi = 0.5 * std::numbers::pi;
    for (const auto& f : floor_.static_bodies) {
      const auto l = ray_distance(f, robot.x_m, robot.y_m, robot.yaw_rad + half_pi, config_.passage_range_m);
      if (l && (!left || *l < *left)) left = l;
      const auto rr = ray_distance(f, robot.x_m, robot.y_m, robot.yaw_rad - half_pi, config_.passage_range_m);
      if (rr && (!right || *rr < *right)) right = rr;
    }
    if (left && right) {
      s.passage_t_s.push_back(t.t_s);
      s.left_m.push_back(*left);
      s.right_m.push_back(*right);
    }
  }
}

bool RunMetrics::claim_current(std::uint32_t robot_id, std::uint64_t frame) const {
  const auto c = latest_claims_.find(robot_id);
  if (c == latest_claims_.end()) return false;
  if (c->second.frame + config_.claim_stale_frames < frame) return false;
  const auto r = latest_robots_.find(robot_id);
  return r == latest_robots_.end() || r->second.online;
}

void RunMetrics::add_coverage(const TruthFrame& t) {
  coverage_.t_s.push_back(t.t_s);
  const double n = static_cast<double>(frames_);
  double sum = 0.0;
  for (const auto& name : intruder_names_) {
    auto& s = intruders_[name];
    const bool seen = std::any_of(t.views.begin(), t.views.end(), [&](const ViewSample& v) {
      return v.intruder == name && v.pixels >= config_.min_visible_pixels;
    });
    bool followed = false;
    for (const auto& [id, claim] : latest_claims_) {
      if (claim.target == name && claim_current(id, t.frame)) followed = true;
    }
    if (seen) {
      ++s.seen_frames;
      if (!s.first_seen_s) s.first_seen_s = t.t_s;
    }
    if (followed) {
      ++s.followed_frames;
      if (!s.first_followed_s) s.first_followed_s = t.t_s;
    }
    const double seen_fraction = static_cast<double>(s.seen_frames) / n;
    coverage_.seen[name].push_back(seen_fraction);
    coverage_.followed[name].push_back(static_cast<double>(s.followed_frames) / n);
    sum += seen_fraction;
  }
  coverage_.mean_seen.push_back(intruder_names_.empty() ? kNaN : sum / static_cast<double>(intruder_names_.size()));
}

double RunMetrics::coverage_so_far() const { return coverage_.mean_seen.empty() ? kNaN : coverage_.mean_seen.back(); }

const TruthFrame* RunMetrics::window_frame(std::uint64_t frame) const {
  if (window_.empty() || frame < window_.front().frame || frame > window_.back().frame) return nullptr;
  // frames are increasing; gaps possible, so search
  const auto it = std::lower_bound(window_.begin(), window_.end(), frame,
                                   [](const TruthFrame& t, std::uint64_t f) { return t.frame < f; });
  return it != window_.end() && it->frame == frame ? &*it : nullptr;
}

void RunMetrics::add_claim(const ClaimSample& c) {
  auto& latest = latest_claims_[c.robot_id];
  if (latest.session != c.session || c.frame >= latest.frame || latest.mode.empty()) latest = c;
  ++claim_counts_[c.robot_id];
  for (const auto& m : metrics_) m->add_claim(c);
  if (std::isfinite(c.decision_us)) decision_us_.push_back(c.decision_us);
  ++mode_counts_[c.robot_id][c.mode];
  if (!last_frame_ || c.frame > *last_frame_) {
    pending_claims_.push_back(c);
    if (pending_claims_.size() > kMaxPendingClaims) {
      ++selection_[pending_claims_.front().robot_id].counts.unmatched;
      pending_claims_.pop_front();
    }
    return;
  }
  if (const TruthFrame* match = window_frame(c.frame)) {
    evaluate_claim(c, *match);
  } else {
    ++selection_[c.robot_id].counts.unmatched;
  }
}

void RunMetrics::evaluate_claim(const ClaimSample& c, const TruthFrame& t) {
  for (const auto& m : metrics_) m->add_matched_claim(c, t);
  // the bodies the claim means, by geometry against this frame's truth
  const AttributedClaim attributed = attribute_claim(classes_, t, c, config_.camera_forward_m);
  const std::string target_body = attributed.target ? *attributed.target : std::string();
  FollowPoint p;
  p.t_s = t.t_s;
  p.frame = c.frame;
  p.mode = c.mode;
  p.target = target_body.empty() ? c.target : target_body;
  p.following = !c.target.empty() && (c.mode == "pursue" || c.mode == "stop");
  p.claimed_distance_m = c.target_distance_m;
  const BodySample* robot = find_robot_body(t, c.robot_id);
  const BodySample* target = target_body.empty() ? nullptr : find_body(t, target_body);
  if (robot != nullptr && target != nullptr) {
    p.centre_distance_m = std::hypot(target->x_m - robot->x_m, target->y_m - robot->y_m);
    Footprint body;
    body.shape = FootprintShape::kBox;
    body.x_m = target->x_m;
    body.y_m = target->y_m;
    body.yaw_rad = target->yaw_rad;
    body.half_x_m = intruder_half_length(c.target);
    body.half_y_m = intruder_half_width(c.target);
    const double cam_x = robot->x_m + config_.camera_forward_m * std::cos(robot->yaw_rad);
    const double cam_y = robot->y_m + config_.camera_forward_m * std::sin(robot->yaw_rad);
    p.camera_gap_m = distance_to_footprint(body, cam_x, cam_y);
  }
  robot_series_[c.robot_id].follow.push_back(p);

  if (c.target.empty()) return;
  if (target_body.empty()) {
    ++selection_[c.robot_id].counts.unattributed;  // its target matches no body of its class
    return;
  }
  // judged among the intruders this robot detected (its sightings, by body), truly in view
  std::set<std::string> detected(attributed.sighted.begin(), attributed.sighted.end());
  detected.insert(target_body);
  std::map<std::string, double> seen;
  for (const auto& v : t.views) {
    if (!c.sightings.empty() && !detected.contains(v.intruder)) continue;
    if (v.robot_id == c.robot_id && v.pixels >= config_.min_visible_pixels && std::isfinite(v.distance_m)) {
      const auto it = seen.find(v.intruder);
      if (it == seen.end() || v.distance_m < it->second) seen[v.intruder] = v.distance_m;
    }
  }
  if (seen.empty()) return;
  const auto nearest = std::min_element(seen.begin(), seen.end(),
                                        [](const auto& a, const auto& b) { return a.second < b.second; });
  const bool strict = target_body == nearest->first;
  const auto claimed = seen.find(target_body);
  const bool agrees =
      strict || (claimed != seen.end() && claimed->second - nearest->second <= config_.selection_tie_m);
  auto& sel = selection_[c.robot_id];
  ++sel.counts.compared;
  if (agrees) ++sel.counts.agreeing;
  if (strict) ++sel.counts.strict_agreeing;
  if (seen.size() < 2) return;
  ++sel.counts.contested;
  if (agrees) ++sel.counts.contested_agreeing;
  ChoiceSnapshot snap;
  snap.frame = c.frame;
  snap.t_s = t.t_s;
  snap.target = target_body;
  snap.nearest = nearest->first;
  snap.agrees = agrees;
  snap.true_distance_m = seen;
  for (const auto& s : c.sightings) {
    const auto body = attribute_sighting(classes_, t, c.robot_id, config_.camera_forward_m, s.intruder, s.bearing_rad,
                                         s.distance_m);
    if (body && std::isfinite(s.distance_m)) snap.measured_distance_m[*body] = s.distance_m;
  }
  if (!sel.first_choice) sel.first_choice = snap;
  sel.last_choice = std::move(snap);
}

void RunMetrics::begin_segment(const TruthSegment& segment) {
  segments_.push_back(segment);
  ongoing_.clear();  // the old world's contacts ended with it; the same pair touching again is a new one
}

void RunMetrics::add_event(const EventSample& e) {
  for (const auto& m : metrics_) m->add_event(e);
  ++event_counts_[e.kind];
  if (events_.size() < kMaxEventsKept) events_.push_back(e);
}

RunSummary RunMetrics::summary() const {
  RunSummary out;
  out.scenario = scenario_.name;
  out.frames = frames_;
  out.frames_missed = frames_missed_;
  out.first_t_s = first_t_s_;
  out.last_t_s = last_t_s_;
  out.rtf = rtf_;
  out.collisions = collisions_;
  out.event_counts = event_counts_;
  out.segments = segments_;
  out.truth_refused = truth_refused_;

  double seen_sum = 0.0;
  double followed_sum = 0.0;
  for (const auto& name : intruder_names_) {
    IntruderSummary s = intruders_.at(name);
    if (frames_ > 0) {
      s.seen_fraction = static_cast<double>(s.seen_frames) / static_cast<double>(frames_);
      s.followed_fraction = static_cast<double>(s.followed_frames) / static_cast<double>(frames_);
    }
    if (const auto b = body_series_.find(name); b != body_series_.end()) {
      s.moving_since_s = b->second.moving_since_s;
      s.path_m = b->second.path_m.empty() ? 0.0 : b->second.path_m.back();
    }
    seen_sum += s.seen_fraction;
    followed_sum += s.followed_fraction;
    out.intruders[name] = s;
  }
  if (!intruder_names_.empty() && frames_ > 0) {
    out.coverage_mean = seen_sum / static_cast<double>(intruder_names_.size());
    out.followed_mean = followed_sum / static_cast<double>(intruder_names_.size());
  }

  std::set<std::uint32_t> ids;
  for (const auto& [id, s] : robot_series_) ids.insert(id);
  for (const auto& [id, s] : latest_robots_) ids.insert(id);
  for (const auto& [id, s] : latest_claims_) ids.insert(id);
  std::vector<double> all_latency;
  for (const std::uint32_t id : ids) {
    RobotSummary& r = out.robots[id];
    if (const auto c = clearance_.find(id); c != clearance_.end()) r.clearance = c->second;
    if (const auto s = robot_series_.find(id); s != robot_series_.end()) {
      const RobotSeries& series = s->second;
      Stat offset;
      Stat gap;
      for (std::size_t i = 0; i < series.passage_t_s.size(); ++i) {
        offset.add(std::abs(series.left_m[i] - series.right_m[i]) / 2.0);
        gap.add(series.left_m[i] + series.right_m[i]);
      }
      r.centring.samples = series.passage_t_s.size();
      if (!series.passage_t_s.empty()) {
        r.centring.first_s = series.passage_t_s.front();
        r.centring.last_s = series.passage_t_s.back();
      }
      r.centring.mean_abs_offset_m = offset.mean();
      r.centring.max_abs_offset_m = offset.max;
      r.centring.mean_gap_m = gap.mean();
      r.centring.min_gap_m = gap.min;
      r.centring.max_gap_m = gap.max;

      Stat centre;
      Stat cam;
      Stat error;
      for (const auto& p : series.follow) {
        if (!p.following || !std::isfinite(p.centre_distance_m)) continue;
        ++r.follow.samples;
        ++r.follow.samples_by_target[p.target];
        centre.add(p.centre_distance_m);
        cam.add(p.camera_gap_m);
        if (std::isfinite(p.claimed_distance_m)) error.add(std::abs(p.claimed_distance_m - p.camera_gap_m));
      }
      r.follow.mean_centre_m = centre.mean();
      r.follow.min_centre_m = centre.min;
      r.follow.max_centre_m = centre.max;
      r.follow.mean_gap_m = cam.mean();
      r.follow.min_gap_m = cam.min;
      r.follow.max_gap_m = cam.max;
      r.follow.mean_abs_estimate_error_m = error.mean();
    }
    if (const auto s = selection_.find(id); s != selection_.end()) {
      r.selection = s->second.counts;
      r.first_choice = s->second.first_choice;
      r.last_choice = s->second.last_choice;
      add_counts(out.selection, s->second.counts);
    }
    if (const auto l = latency_samples_.find(id); l != latency_samples_.end()) {
      r.latency = latency_of(l->second);
      all_latency.insert(all_latency.end(), l->second.begin(), l->second.end());
    }
    if (const auto p = latest_robots_.find(id); p != latest_robots_.end()) {
      const RobotSample& s = p->second;
      r.process.online = s.online;
      r.process.frames_published = s.frames_published;
      r.process.frames_answered = s.frames_answered;
      r.process.frames_dropped = s.frames_published > s.frames_answered ? s.frames_published - s.frames_answered : 0;
      r.process.frames_late = s.frames_late;
      r.process.commands_rejected = s.commands_rejected;
      r.process.commands_clamped = s.commands_clamped;
    }
    if (const auto s = sessions_.find(id); s != sessions_.end()) r.process.sessions = s->second.size();
    if (const auto w = watchdog_frames_.find(id); w != watchdog_frames_.end()) r.process.watchdog_frames = w->second;
    if (const auto c = claim_counts_.find(id); c != claim_counts_.end()) r.claims = c->second;
    if (const auto m = mode_counts_.find(id); m != mode_counts_.end()) r.modes = m->second;
  }
  // claims still waiting for a truth frame that will never come
  for (const auto& c : pending_claims_) {
    ++out.robots[c.robot_id].selection.unmatched;
    ++out.selection.unmatched;
  }
  out.latency = latency_of(all_latency);
  out.decision_us = latency_of(decision_us_);

  // Table 4: per intruder, from when it starts moving (or is first followed)
  for (const auto& name : intruder_names_) {
    const auto b = body_series_.find(name);
    if (b == body_series_.end() || b->second.t_s.empty()) continue;
    const BodySeries& body = b->second;
    const IntruderSummary& is = out.intruders[name];
    const std::optional<double> start = body.moving_since_s ? body.moving_since_s : is.first_followed_s;
    if (!start) continue;
    FollowTable table;
    table.intruder = name;
    table.start_s = *start;
    const double path0 = value_at(body.t_s, body.path_m, *start);
    const double tolerance_s = 0.25 * config_.follow_table_step_s;
    std::set<std::uint32_t> followers;
    for (std::size_t k = 0; k < config_.follow_table_rows; ++k) {
      const double t = *start + static_cast<double>(k) * config_.follow_table_step_s;
      if (t > body.t_s.back() + 1e-9) break;
      FollowTableRow row;
      row.t_s = t;
      row.moved_m = value_at(body.t_s, body.path_m, t) - path0;
      for (const auto& [id, series] : robot_series_) {
        const FollowPoint* best = nullptr;
        for (const auto& p : series.follow) {
          if (!p.following || p.target != name || !std::isfinite(p.centre_distance_m)) continue;
          if (std::abs(p.t_s - t) > tolerance_s) continue;
          if (best == nullptr || std::abs(p.t_s - t) < std::abs(best->t_s - t)) best = &p;
        }
        if (best == nullptr) continue;
        row.gap_m[id] = best->camera_gap_m;
        row.centre_m[id] = best->centre_distance_m;
        followers.insert(id);
      }
      table.rows.push_back(std::move(row));
    }
    if (followers.empty()) continue;
    table.robots.assign(followers.begin(), followers.end());
    out.follow_tables.push_back(std::move(table));
  }
  return out;
}

std::vector<std::array<double, 3>> passage_samples(const RobotSeries& s, std::size_t count) {
  std::vector<std::array<double, 3>> out;
  const std::size_t n = s.passage_t_s.size();
  if (n == 0 || count == 0) return out;
  const std::size_t m = std::min(n, count);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = m == 1 ? 0 : k * (n - 1) / (m - 1);
    out.push_back({s.passage_t_s[i], s.left_m[i], s.right_m[i]});
  }
  return out;
}

}  // namespace picket::monitor
