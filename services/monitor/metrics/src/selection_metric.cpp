#include "picket/monitor/selection_metric.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace picket::monitor {
namespace {

void add_counts(SelectionCounts& into, const SelectionCounts& c) {
  into.compared += c.compared;
  into.agreeing += c.agreeing;
  into.strict_agreeing += c.strict_agreeing;
  into.contested += c.contested;
  into.contested_agreeing += c.contested_agreeing;
  into.unmatched += c.unmatched;
  into.unattributed += c.unattributed;
}

void put(nlohmann::json& o, const std::string& key, double v) {
  if (std::isfinite(v)) o[key] = v;
}

nlohmann::json selection_json(const SelectionCounts& s) {
  nlohmann::json o = {{"compared", s.compared},   {"agreeing", s.agreeing},
                      {"strict_agreeing", s.strict_agreeing}, {"contested", s.contested},
                      {"contested_agreeing", s.contested_agreeing}, {"unmatched", s.unmatched},
                      {"unattributed", s.unattributed}};
  put(o, "fraction", s.fraction());
  put(o, "strict_fraction", s.strict_fraction());
  put(o, "contested_fraction", s.contested_fraction());
  return o;
}

nlohmann::json choice_json(const ChoiceSnapshot& c) {
  nlohmann::json o = {{"frame", c.frame}, {"t_s", c.t_s},       {"target", c.target},
                      {"nearest", c.nearest}, {"agrees", c.agrees}, {"true_distance_m", nlohmann::json::object()},
                      {"measured_distance_m", nlohmann::json::object()}};
  for (const auto& [name, d] : c.true_distance_m) put(o["true_distance_m"], name, d);
  for (const auto& [name, d] : c.measured_distance_m) put(o["measured_distance_m"], name, d);
  return o;
}

}  // namespace

SelectionMetric::SelectionMetric(const scenario::Scenario& /*sc*/, const SelectionSettings& settings)
    : settings_(settings) {}

void SelectionMetric::add_claim(const ClaimSample& c) {
  ids_.add(c);
  ++robots_[c.robot_id].received;
}

void SelectionMetric::add_matched_claim(const ClaimSample& c, const TruthFrame& t, const AttributedClaim& attributed) {
  auto& sel = robots_[c.robot_id];
  ++sel.matched;
  if (c.target.empty()) return;
  if (!attributed.target) {
    ++sel.counts.unattributed;  // its target matches no body of its class
    return;
  }
  const std::string& target_body = *attributed.target;
  // judged among the intruders this robot detected (its sightings, by body), truly in view
  std::set<std::string> detected(attributed.sighted.begin(), attributed.sighted.end());
  detected.insert(target_body);
  std::map<std::string, double> seen;
  for (const auto& v : t.views) {
    if (!c.sightings.empty() && !detected.contains(v.intruder)) continue;
    if (v.robot_id == c.robot_id && v.pixels >= settings_.min_visible_pixels && std::isfinite(v.distance_m)) {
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
      strict || (claimed != seen.end() && claimed->second - nearest->second <= settings_.selection_tie_m);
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
  for (std::size_t k = 0; k < c.sightings.size() && k < attributed.sightings.size(); ++k) {
    const auto& body = attributed.sightings[k];
    if (body && std::isfinite(c.sightings[k].distance_m)) snap.measured_distance_m[*body] = c.sightings[k].distance_m;
  }
  if (!sel.first_choice) sel.first_choice = snap;
  sel.last_choice = std::move(snap);
}

SelectionCounts SelectionMetric::counts_of(const State& s) const {
  SelectionCounts c = s.counts;
  // a claim whose truth frame never arrived, came too late for the window or is still awaited
  c.unmatched = s.received > s.matched ? s.received - s.matched : 0;
  return c;
}

void SelectionMetric::summarise(RunSummary& into) const {
  for (const auto& [id, s] : robots_) {
    RobotSummary& r = into.robots[id];
    r.selection = counts_of(s);
    r.first_choice = s.first_choice;
    r.last_choice = s.last_choice;
    add_counts(into.selection, r.selection);
  }
}

void SelectionMetric::to_json(nlohmann::json& out) const {
  SelectionCounts total;
  nlohmann::json robots = nlohmann::json::object();
  for (const std::uint32_t id : ids_.ids()) {
    const auto it = robots_.find(id);
    if (it == robots_.end()) {
      robots[std::to_string(id)] = selection_json(SelectionCounts{});
      continue;
    }
    const SelectionCounts c = counts_of(it->second);
    add_counts(total, c);
    nlohmann::json rs = selection_json(c);
    if (it->second.first_choice) rs["first_choice"] = choice_json(*it->second.first_choice);
    if (it->second.last_choice) rs["last_choice"] = choice_json(*it->second.last_choice);
    robots[std::to_string(id)] = rs;
  }
  nlohmann::json sel = selection_json(total);
  sel["tie_m"] = settings_.selection_tie_m;
  sel["robots"] = robots;
  out["selection_agreement"] = sel;
}

}  // namespace picket::monitor
