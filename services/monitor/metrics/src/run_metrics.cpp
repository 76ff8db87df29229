#include "picket/monitor/run_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "picket/monitor/centring_metric.hpp"
#include "picket/monitor/clearance_metric.hpp"
#include "picket/monitor/collision_metric.hpp"
#include "picket/monitor/follow_metric.hpp"
#include "picket/monitor/process_metric.hpp"
#include "picket/monitor/selection_metric.hpp"

namespace picket::monitor {
namespace {

// the most claims kept waiting for a truth frame that has not arrived yet
constexpr std::size_t kMaxPendingClaims = 4096;
// the most events kept for the report (counts are always complete)
constexpr std::size_t kMaxEventsKept = 20000;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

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
    : config_(config), core_(std::make_unique<Core>(Core{sc, make_floor_map(sc), {}, {}, IntruderClasses(sc)})) {
  for (const auto& f : core_->floor.static_bodies) core_->known_kinds[f.name] = f.kind;
  for (const auto& f : core_->floor.moving_bodies) core_->known_kinds[f.name] = f.kind;
  for (const auto& name : core_->floor.intruders) core_->known_kinds[name] = BodyKind::kIntruder;
  register_metrics();
}

void RunMetrics::register_metrics() {
  // each metric: one file and one entry here; metrics.json gets their keys in this order (a later one
  // merges into a key an earlier one made: stuck adds collisions.contact_s)
  Core* core = core_.get();
  auto claims = std::make_unique<ClaimCountMetric>();
  claim_count_ = claims.get();
  metrics_.push_back(std::move(claims));

  metrics_.push_back(std::make_unique<CollisionMetric>(
      [core](const std::string& a, const std::string& b) { return core->classify(a, b); }));
  metrics_.push_back(std::make_unique<ClearanceMetric>(core->floor, config_.footprint_radius_m, &core->series));
  metrics_.push_back(std::make_unique<CentringMetric>(core->floor, config_.passage_range_m, &core->series));
  metrics_.push_back(std::make_unique<ProcessMetric>());

  SelectionSettings sel;
  sel.min_visible_pixels = config_.min_visible_pixels;
  sel.selection_tie_m = config_.selection_tie_m;
  sel.camera_forward_m = config_.camera_forward_m;
  metrics_.push_back(std::make_unique<SelectionMetric>(core->scenario, sel));

  FollowSettings fol;
  fol.camera_forward_m = config_.camera_forward_m;
  fol.table_step_s = config_.follow_table_step_s;
  fol.table_rows = config_.follow_table_rows;
  metrics_.push_back(std::make_unique<FollowMetric>(core->scenario, fol, &core->series));

  CoverageSettings cov;
  cov.min_visible_pixels = config_.min_visible_pixels;
  cov.claim_stale_frames = config_.claim_stale_frames;
  cov.camera_forward_m = config_.camera_forward_m;
  auto coverage = std::make_unique<CoverageMetric>(core->scenario, cov);
  coverage_metric_ = coverage.get();
  metrics_.push_back(std::move(coverage));

  std::vector<std::string> types;
  for (std::size_t i = 0; i < kCollisionTypes; ++i) types.emplace_back(collision_type_name(static_cast<CollisionType>(i)));
  auto stuck = std::make_unique<StuckMetric>(
      StuckSettings{},
      [core](const std::string& a, const std::string& b) { return static_cast<std::size_t>(core->classify(a, b)); },
      types);
  stuck_ = stuck.get();
  metrics_.push_back(std::move(stuck));
}

void RunMetrics::add_refused_claim(std::uint32_t robot_id, const std::string& reason) {
  claim_count_->add_refused(robot_id, reason);
}

BodyKind RunMetrics::Core::kind_of(const std::string& name) const {
  if (const auto it = known_kinds.find(name); it != known_kinds.end()) return it->second;
  if (starts_with(name, "robot_")) return BodyKind::kRobot;
  if (starts_with(name, "wall")) return BodyKind::kWall;
  return BodyKind::kObstacle;
}

CollisionType RunMetrics::Core::classify(const std::string& a, const std::string& b) const {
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

void RunMetrics::add_truth(const TruthFrame& t) {
  if (last_frame_ && t.frame <= *last_frame_) return;  // duplicate or out of order: counted once only
  if (last_frame_ && t.frame > *last_frame_ + 1) frames_missed_ += t.frame - *last_frame_ - 1;
  last_frame_ = t.frame;
  ++frames_;
  if (!std::isfinite(first_t_s_)) first_t_s_ = t.t_s;
  last_t_s_ = t.t_s;
  if (std::isfinite(t.rtf)) rtf_ = t.rtf;
  for (const auto& b : t.bodies) {
    if (!core_->known_kinds.contains(b.name)) core_->known_kinds[b.name] = b.kind;
  }
  for (const auto& r : t.robots) latest_robots_[r.robot_id] = r;

  add_tracks(t);  // before the metrics: they add their columns beside the tracks
  for (const auto& m : metrics_) m->add_truth(t);

  window_.push_back(t);
  while (window_.size() > std::max<std::size_t>(config_.window_frames, 1)) window_.pop_front();

  // claims that arrived before their truth frame (one whose frame is missing is never matched)
  std::deque<ClaimSample> still_pending;
  for (auto& c : pending_claims_) {
    if (c.frame > t.frame) {
      still_pending.push_back(std::move(c));
    } else if (const TruthFrame* found = window_frame(c.frame)) {
      match(c, *found);
    }
  }
  pending_claims_ = std::move(still_pending);
}

void RunMetrics::add_tracks(const TruthFrame& t) {
  RunSeries& series = core_->series;
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kRobot) {
      auto& s = series.robots[b.robot_id];
      s.t_s.push_back(t.t_s);
      s.x_m.push_back(b.x_m);
      s.y_m.push_back(b.y_m);
      s.yaw_rad.push_back(b.yaw_rad);
      continue;
    }
    if (b.kind == BodyKind::kWall) continue;
    const auto& moving = core_->floor.moving_bodies;
    if (b.kind == BodyKind::kObstacle &&
        std::none_of(moving.begin(), moving.end(), [&](const Footprint& f) { return f.name == b.name; })) {
      continue;  // a static obstacle (the sim may list them once): the scenario has it
    }
    auto& s = series.bodies[b.name];
    s.kind = b.kind;
    const double step = s.x_m.empty() ? 0.0 : std::hypot(b.x_m - s.x_m.back(), b.y_m - s.y_m.back());
    s.path_m.push_back((s.path_m.empty() ? 0.0 : s.path_m.back()) + step);
    s.t_s.push_back(t.t_s);
    s.x_m.push_back(b.x_m);
    s.y_m.push_back(b.y_m);
    if (!s.moving_since_s && b.speed_m_s() > config_.moving_speed_m_s) s.moving_since_s = t.t_s;
  }
}

bool RunMetrics::claim_current(std::uint32_t robot_id, std::uint64_t frame) const {
  const auto c = latest_claims_.find(robot_id);
  if (c == latest_claims_.end()) return false;
  if (c->second.frame + config_.claim_stale_frames < frame) return false;
  const auto r = latest_robots_.find(robot_id);
  return r == latest_robots_.end() || r->second.online;
}

const TruthFrame* RunMetrics::window_frame(std::uint64_t frame) const {
  if (window_.empty() || frame < window_.front().frame || frame > window_.back().frame) return nullptr;
  // frames are increasing; gaps possible, so search
  const auto it = std::lower_bound(window_.begin(), window_.end(), frame,
                                   [](const TruthFrame& t, std::uint64_t f) { return t.frame < f; });
  return it != window_.end() && it->frame == frame ? &*it : nullptr;
}

void RunMetrics::add_claim(const ClaimSample& c) {
  if (claim_count_->seen(c)) {
    // the same claim again (robot, session and seq: DDS hands a transient-local claim over again when a
    // participant is rediscovered): the claim counts note a duplicate, no other metric sees it twice
    claim_count_->add_claim(c);
    return;
  }
  auto& latest = latest_claims_[c.robot_id];
  if (latest.session != c.session || c.frame >= latest.frame || latest.mode.empty()) latest = c;
  for (const auto& m : metrics_) m->add_claim(c);
  if (!last_frame_ || c.frame > *last_frame_) {
    pending_claims_.push_back(c);
    // the oldest waiting claim is given up (never matched: the selection counts it unmatched)
    if (pending_claims_.size() > kMaxPendingClaims) pending_claims_.pop_front();
    return;
  }
  if (const TruthFrame* found = window_frame(c.frame)) match(c, *found);
}

void RunMetrics::match(const ClaimSample& c, const TruthFrame& t) {
  // by geometry against this frame's truth, once for every metric that credits bodies
  const AttributedClaim attributed = attribute_claim(core_->classes, t, c, config_.camera_forward_m);
  ++claims_attributed_;
  for (const auto& m : metrics_) m->add_matched_claim(c, t, attributed);
}

void RunMetrics::begin_segment(const TruthSegment& segment) {
  segments_.push_back(segment);
  for (const auto& m : metrics_) m->begin_segment(segment);
}

void RunMetrics::add_event(const EventSample& e) {
  for (const auto& m : metrics_) m->add_event(e);
  ++event_counts_[e.kind];
  if (events_.size() < kMaxEventsKept) events_.push_back(e);
}

RunSummary RunMetrics::summary() const {
  RunSummary out;
  out.scenario = core_->scenario.name;
  out.frames = frames_;
  out.frames_missed = frames_missed_;
  out.first_t_s = first_t_s_;
  out.last_t_s = last_t_s_;
  out.rtf = rtf_;
  out.event_counts = event_counts_;
  out.segments = segments_;
  out.truth_refused = truth_refused_;
  for (const auto& m : metrics_) m->summarise(out);
  // how far each intruder went and when it started moving (its track)
  for (auto& [name, s] : out.intruders) {
    if (const auto b = core_->series.bodies.find(name); b != core_->series.bodies.end()) {
      s.moving_since_s = b->second.moving_since_s;
      s.path_m = b->second.path_m.empty() ? 0.0 : b->second.path_m.back();
    }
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
