#include "picket/monitor/coverage_metric.hpp"

#include <algorithm>
#include <cmath>

namespace picket::monitor {
namespace {

template <class Member>
double mean_of(const CoverageSummary& s, Member member) {
  if (s.intruders.empty() || s.frames == 0) return kNaN;
  double sum = 0.0;
  for (const auto& [name, c] : s.intruders) sum += s.fraction(c.*member);
  return sum / static_cast<double>(s.intruders.size());
}

}  // namespace

double CoverageSummary::mean_in_view() const { return mean_of(*this, &IntruderCoverage::in_view_frames); }
double CoverageSummary::mean_detected() const { return mean_of(*this, &IntruderCoverage::detected_frames); }
double CoverageSummary::mean_followed() const { return mean_of(*this, &IntruderCoverage::followed_frames); }
double CoverageSummary::mean_followed_measured() const {
  return mean_of(*this, &IntruderCoverage::followed_measured_frames);
}

CoverageMetric::CoverageMetric(const scenario::Scenario& sc, const CoverageSettings& settings)
    : settings_(settings) {
  for (const auto& i : sc.intruders) {
    names_.push_back(i.name);
    settled_.intruders[i.name];
  }
}

void CoverageMetric::add_truth(const TruthFrame& t) {
  Pending p;
  p.frame = t.frame;
  p.t_s = t.t_s;
  for (const auto& b : t.bodies) {
    if (b.kind == BodyKind::kIntruder && !settled_.intruders.contains(b.name)) {
      names_.push_back(b.name);  // one the scenario did not name: counted from now on, zero before
      settled_.intruders[b.name];
    }
  }
  for (const auto& v : t.views) {
    if (v.pixels >= settings_.min_visible_pixels) p.in_view.insert(v.intruder);
  }
  for (const auto& r : t.robots) {
    (r.online ? p.online : p.offline).insert(r.robot_id);
  }
  // in view needs no claims: counted now
  ++frames_now_;
  cumulative_.t_s.push_back(t.t_s);
  double sum = 0.0;
  for (const auto& name : names_) {
    std::size_t& n = in_view_now_[name];
    if (p.in_view.contains(name)) ++n;
    auto& seen = cumulative_.seen[name];
    seen.resize(cumulative_.t_s.size() - 1, 0.0);  // one the truth added late: zero before
    const double fraction = static_cast<double>(n) / static_cast<double>(frames_now_);
    seen.push_back(fraction);
    sum += fraction;
  }
  cumulative_.mean_seen.push_back(names_.empty() ? kNaN : sum / static_cast<double>(names_.size()));
  pending_.push_back(std::move(p));
  while (!pending_.empty() && pending_.front().frame + settings_.settle_frames <= t.frame &&
         (claims_in_for(pending_.front()) || pending_.front().frame + settings_.max_settle_frames <= t.frame)) {
    settle(pending_.front(), settled_);
    series_.push_back({pending_.front().t_s, settled_.mean_detected(), settled_.mean_followed(), settled_.all_followed()});
    for (const auto& name : names_) {
      auto& followed = cumulative_.followed[name];
      followed.resize(series_.size() - 1, 0.0);
      followed.push_back(settled_.fraction(settled_.intruders[name].followed_frames));
    }
    pending_.pop_front();
  }
  prune_claims();
}

void CoverageMetric::add_matched_claim(const ClaimSample& c, const TruthFrame& /*truth*/, const AttributedClaim& a) {
  auto& list = claims_[c.robot_id];
  Attributed entry{c.frame, a.target, a.target && std::isfinite(c.target_distance_m), a.sighted};
  const auto at = std::upper_bound(list.begin(), list.end(), c.frame,
                                   [](std::uint64_t f, const Attributed& x) { return f < x.frame; });
  list.insert(at, std::move(entry));
}

bool CoverageMetric::claims_in_for(const Pending& p) const {
  for (std::uint32_t id : p.online) {
    const auto it = claims_.find(id);
    if (it == claims_.end() || it->second.empty() || it->second.back().frame < p.frame) return false;
  }
  return true;
}

void CoverageMetric::prune_claims() {
  if (pending_.empty()) return;
  const std::uint64_t oldest = pending_.front().frame;
  for (auto& [id, list] : claims_) {
    // keep the newest claim at or before the oldest unsettled frame: it may still count for it
    while (list.size() > 1 && list[1].frame <= oldest) list.pop_front();
  }
}

void CoverageMetric::settle(const Pending& p, CoverageSummary& into) const {
  ++into.frames;
  std::set<std::string> detected;
  std::set<std::string> followed;
  std::set<std::string> measured;
  for (const auto& [id, list] : claims_) {
    if (p.offline.contains(id)) continue;
    // this robot's newest claim at or before the frame, if still fresh
    const auto after = std::upper_bound(list.begin(), list.end(), p.frame,
                                        [](std::uint64_t f, const Attributed& x) { return f < x.frame; });
    if (after == list.begin()) continue;
    const Attributed& c = *std::prev(after);
    if (c.frame + settings_.claim_stale_frames < p.frame) continue;
    detected.insert(c.sighted.begin(), c.sighted.end());
    if (c.target) followed.insert(*c.target);
    if (c.target && c.target_measured) measured.insert(*c.target);
  }
  bool all = !names_.empty();
  bool all_measured = all;
  for (const auto& name : names_) {
    IntruderCoverage& ic = into.intruders[name];
    if (p.in_view.contains(name)) {
      ++ic.in_view_frames;
      if (!ic.first_in_view_s) ic.first_in_view_s = p.t_s;
    }
    if (detected.contains(name)) {
      ++ic.detected_frames;
      if (!ic.first_detected_s) ic.first_detected_s = p.t_s;
    }
    if (followed.contains(name)) {
      ++ic.followed_frames;
      if (!ic.first_followed_s) ic.first_followed_s = p.t_s;
    } else {
      all = false;
    }
    if (measured.contains(name)) {
      ++ic.followed_measured_frames;
    } else {
      all_measured = false;
    }
  }
  if (all) ++into.all_followed_frames;
  if (all_measured) ++into.all_followed_measured_frames;
}

double CoverageMetric::mean_in_view_so_far() const {
  return cumulative_.mean_seen.empty() ? kNaN : cumulative_.mean_seen.back();
}

CoverageSeries CoverageMetric::cumulative_series() const {
  CoverageSeries out = cumulative_;
  CoverageSummary s = settled_;
  std::size_t n = series_.size();
  for (const auto& p : pending_) {
    settle(p, s);
    ++n;
    for (const auto& name : names_) {
      auto& followed = out.followed[name];
      followed.resize(n - 1, 0.0);
      followed.push_back(s.fraction(s.intruders[name].followed_frames));
    }
  }
  return out;
}

void CoverageMetric::summarise(RunSummary& into) const {
  const CoverageSummary s = summary();
  for (const auto& name : names_) {
    const IntruderCoverage& c = s.intruders.at(name);
    IntruderSummary& i = into.intruders[name];
    i.seen_frames = c.in_view_frames;
    i.followed_frames = c.followed_frames;
    i.seen_fraction = s.fraction(c.in_view_frames);
    i.followed_fraction = s.fraction(c.followed_frames);
    i.first_seen_s = c.first_in_view_s;
    i.first_followed_s = c.first_followed_s;
  }
  into.coverage_mean = s.mean_in_view();
  into.followed_mean = s.mean_followed();
}

CoverageSummary CoverageMetric::summary() const {
  CoverageSummary s = settled_;
  for (const auto& p : pending_) settle(p, s);
  return s;
}

void CoverageMetric::to_json(nlohmann::json& out) const {
  const CoverageSummary s = summary();
  auto put = [](nlohmann::json& o, const char* key, double v) {
    if (std::isfinite(v)) o[key] = v;
  };
  auto put_opt = [](nlohmann::json& o, const std::string& key, const std::optional<double>& v) {
    if (v) o[key] = *v;
  };
  nlohmann::json& cov = out["coverage"];
  cov["frames"] = s.frames;
  cov["in_view_is"] = "truth pixels: at least min_visible_pixels of the intruder in some robot's camera image";
  nlohmann::json per = nlohmann::json::object();
  nlohmann::json first_detected = nlohmann::json::object();
  for (const auto& [name, c] : s.intruders) {
    nlohmann::json o = {{"in_view_frames", c.in_view_frames},
                        {"detected_frames", c.detected_frames},
                        {"followed_frames", c.followed_frames},
                        {"followed_measured_frames", c.followed_measured_frames}};
    put(o, "in_view", s.fraction(c.in_view_frames));
    put(o, "detected", s.fraction(c.detected_frames));
    put(o, "followed", s.fraction(c.followed_frames));
    put(o, "followed_measured", s.fraction(c.followed_measured_frames));
    put_opt(o, "first_in_view_s", c.first_in_view_s);
    put_opt(o, "first_detected_s", c.first_detected_s);
    put_opt(o, "first_followed_s", c.first_followed_s);
    per[name] = o;
    put_opt(first_detected, name, c.first_detected_s);
  }
  cov["per_intruder"] = per;
  nlohmann::json mean = nlohmann::json::object();
  put(mean, "in_view", s.mean_in_view());
  put(mean, "detected", s.mean_detected());
  put(mean, "followed", s.mean_followed());
  put(mean, "followed_measured", s.mean_followed_measured());
  cov["means"] = mean;
  put(cov, "all_followed", s.all_followed());
  cov["all_followed_frames"] = s.all_followed_frames;
  put(cov, "all_followed_measured", s.all_followed_measured());
  cov["all_followed_measured_frames"] = s.all_followed_measured_frames;
  cov["followed_measured_is"] = "followed by a claim that measured its target's distance (depth reading), not "
                                "only its bearing (driving toward it from beyond depth range)";
  out["first_detection_s"] = first_detected;
  // the names earlier reports used for in view (truth pixels), kept for their readers
  cov["min_visible_pixels"] = settings_.min_visible_pixels;
  put(cov, "mean", s.mean_in_view());
  nlohmann::json in_view = nlohmann::json::object();
  nlohmann::json first_followed = nlohmann::json::object();
  for (const auto& [name, c] : s.intruders) {
    put(in_view, name.c_str(), s.fraction(c.in_view_frames));
    put_opt(first_followed, name, c.first_followed_s);
  }
  cov["intruders"] = in_view;
  out["first_followed_s"] = first_followed;
}

}  // namespace picket::monitor
