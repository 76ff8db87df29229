#include <cmath>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "picket/monitor/report.hpp"

namespace picket::monitor {
namespace {

using nlohmann::json;

// sets o[key] only for a finite number: in metrics.json an absent key means "not measured"
void put(json& o, const std::string& key, double v) {
  if (std::isfinite(v)) o[key] = v;
}

void put(json& o, const std::string& key, const std::optional<double>& v) {
  if (v && std::isfinite(*v)) o[key] = *v;
}

// a time-series value: rounded to 0.1 mm / 0.1 ms (keeps the file small), null when unknown
json ts(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e4) / 1e4;
}

json ts_array(const std::vector<double>& values) {
  json a = json::array();
  for (const double v : values) a.push_back(ts(v));
  return a;
}

json color_json(const scenario::Color& c) { return json::array({c.r, c.g, c.b}); }

std::string key(std::uint32_t id) { return std::to_string(id); }

json latency_json(const LatencyStats& l) {
  json o = {{"samples", l.samples}};
  put(o, "p50", l.p50_ms);
  put(o, "p99", l.p99_ms);
  put(o, "max", l.max_ms);
  return o;
}

json selection_json(const SelectionCounts& s) {
  json o = {{"compared", s.compared},   {"agreeing", s.agreeing},
            {"strict_agreeing", s.strict_agreeing}, {"contested", s.contested},
            {"contested_agreeing", s.contested_agreeing}, {"unmatched", s.unmatched},
            {"unattributed", s.unattributed}};
  put(o, "fraction", s.fraction());
  put(o, "strict_fraction", s.strict_fraction());
  put(o, "contested_fraction", s.contested_fraction());
  return o;
}

json choice_json(const ChoiceSnapshot& c) {
  json o = {{"frame", c.frame}, {"t_s", c.t_s},       {"target", c.target},
            {"nearest", c.nearest}, {"agrees", c.agrees}, {"true_distance_m", json::object()},
            {"measured_distance_m", json::object()}};
  for (const auto& [name, d] : c.true_distance_m) put(o["true_distance_m"], name, d);
  for (const auto& [name, d] : c.measured_distance_m) put(o["measured_distance_m"], name, d);
  return o;
}

}  // namespace

json metrics_json(const RunSummary& s, const RunMetrics& m, bool partial) {
  json out;
  out["partial"] = partial;
  out["scenario"] = s.scenario;
  out["frames"] = s.frames;
  out["frames_missed"] = s.frames_missed;
  // one segment per simulator the monitor believed: a restart begins a new one, on one timeline
  json segments = json::array();
  for (const TruthSegment& g : s.segments) {
    segments.push_back({{"index", g.index}, {"first_frame", g.first_frame}, {"start_s", g.start_t_s},
                        {"frame_offset", g.frame_offset}, {"time_offset_s", g.time_offset_s}});
  }
  out["segments"] = segments;
  out["truth_refused"] = s.truth_refused;
  json sim = json::object();
  put(sim, "first_s", s.first_t_s);
  put(sim, "last_s", s.last_t_s);
  out["sim_time_s"] = sim;
  put(out, "rtf", s.rtf);

  json col = {{"total", s.collisions.total()}};
  for (std::size_t i = 0; i < kCollisionTypes; ++i) {
    col[collision_type_name(static_cast<CollisionType>(i))] = s.collisions.by_type[i];
  }
  json episodes = json::array();
  for (const auto& e : s.collisions.episodes) {
    episodes.push_back({{"a", e.a}, {"b", e.b}, {"type", collision_type_name(e.type)}, {"start_s", e.start_s},
                        {"end_s", e.end_s}, {"frames", e.last_frame - e.first_frame + 1}});
  }
  col["episodes"] = episodes;
  out["collisions"] = col;

  json cov = {{"intruders", json::object()},
              {"followed", {{"intruders", json::object()}}},
              {"min_visible_pixels", m.config().min_visible_pixels}};
  put(cov, "mean", s.coverage_mean);
  put(cov["followed"], "mean", s.followed_mean);
  json first = json::object();
  json first_followed = json::object();
  json intruders = json::object();
  for (const auto& [name, i] : s.intruders) {
    put(cov["intruders"], name, i.seen_fraction);
    put(cov["followed"]["intruders"], name, i.followed_fraction);
    put(first, name, i.first_seen_s);
    put(first_followed, name, i.first_followed_s);
    json o = {{"seen_frames", i.seen_frames}, {"followed_frames", i.followed_frames}, {"path_m", i.path_m}};
    put(o, "moving_since_s", i.moving_since_s);
    intruders[name] = o;
  }
  out["coverage"] = cov;
  out["first_detection_s"] = first;
  out["first_followed_s"] = first_followed;
  out["intruders"] = intruders;

  json lat = latency_json(s.latency);
  lat["robots"] = json::object();
  json centering = json::object();
  json sel = selection_json(s.selection);
  sel["tie_m"] = m.config().selection_tie_m;
  sel["robots"] = json::object();
  json follow = json::object();
  json dropped = json::object();
  json clearance = json::object();
  json robots = json::object();
  for (const auto& [id, r] : s.robots) {
    const std::string k = key(id);
    lat["robots"][k] = latency_json(r.latency);

    json c = {{"samples", r.centring.samples}};
    put(c, "first_s", r.centring.first_s);
    put(c, "last_s", r.centring.last_s);
    put(c, "mean_abs_offset_m", r.centring.mean_abs_offset_m);
    put(c, "max_abs_offset_m", r.centring.max_abs_offset_m);
    put(c, "mean_gap_m", r.centring.mean_gap_m);
    put(c, "min_gap_m", r.centring.min_gap_m);
    put(c, "max_gap_m", r.centring.max_gap_m);
    centering[k] = c;

    json rs = selection_json(r.selection);
    if (r.first_choice) rs["first_choice"] = choice_json(*r.first_choice);
    if (r.last_choice) rs["last_choice"] = choice_json(*r.last_choice);
    sel["robots"][k] = rs;

    json f = {{"samples", r.follow.samples}, {"by_target", r.follow.samples_by_target}};
    put(f, "mean_gap_m", r.follow.mean_gap_m);
    put(f, "min_gap_m", r.follow.min_gap_m);
    put(f, "max_gap_m", r.follow.max_gap_m);
    put(f, "mean_centre_m", r.follow.mean_centre_m);
    put(f, "min_centre_m", r.follow.min_centre_m);
    put(f, "max_centre_m", r.follow.max_centre_m);
    put(f, "mean_abs_estimate_error_m", r.follow.mean_abs_estimate_error_m);
    follow[k] = f;

    dropped[k] = r.process.frames_dropped;
    json cl = json::object();
    put(cl, "min_m", r.clearance.min_m);
    if (std::isfinite(r.clearance.min_m)) cl["nearest"] = r.clearance.nearest;
    put(cl, "at_s", r.clearance.at_s);
    clearance[k] = cl;

    robots[k] = {{"online", r.process.online},
                 {"frames_published", r.process.frames_published},
                 {"frames_answered", r.process.frames_answered},
                 {"frames_dropped", r.process.frames_dropped},
                 {"frames_late", r.process.frames_late},
                 {"commands_rejected", r.process.commands_rejected},
                 {"commands_clamped", r.process.commands_clamped},
                 {"watchdog_frames", r.process.watchdog_frames},
                 {"sessions", r.process.sessions},
                 {"claims", r.claims},
                 {"modes", r.modes}};
  }
  out["latency_ms"] = lat;
  out["decision_us"] = latency_json(s.decision_us);
  out["centering"] = centering;
  out["selection_agreement"] = sel;
  out["follow"] = follow;
  out["frames_dropped"] = dropped;
  out["min_clearance_m"] = clearance;
  out["robots"] = robots;

  json tables = json::array();
  for (const auto& t : s.follow_tables) {
    json rows = json::array();
    for (const auto& row : t.rows) {
      json gap = json::object();
      json centre = json::object();
      for (const auto& [id, d] : row.gap_m) put(gap, key(id), d);
      for (const auto& [id, d] : row.centre_m) put(centre, key(id), d);
      rows.push_back({{"t_s", row.t_s}, {"moved_m", row.moved_m}, {"gap_m", gap}, {"centre_m", centre}});
    }
    tables.push_back({{"intruder", t.intruder}, {"start_s", t.start_s}, {"robots", t.robots}, {"rows", rows}});
  }
  out["follow_tables"] = tables;

  std::size_t total_events = 0;
  for (const auto& [kind, n] : s.event_counts) total_events += n;
  out["events"] = {{"total", total_events}, {"counts", s.event_counts}};
  // the per-metric accumulators add their own keys (claims, coverage detail, contact time, stuck)
  for (const auto& metric : m.metrics()) metric->to_json(out);
  return out;
}

json timeseries_json(const RunMetrics& m) {
  const scenario::Scenario& sc = m.scenario();
  json arena = {{"size_x_m", sc.arena.size_x_m},
                {"size_y_m", sc.arena.size_y_m},
                {"wall_thickness_m", sc.arena.wall_thickness_m},
                {"wall_color", color_json(sc.arena.wall_color)}};
  json obstacles = json::array();
  for (const auto& o : sc.obstacles) {
    obstacles.push_back({{"name", o.name},
                         {"shape", o.shape == scenario::Shape::kCylinder ? "cylinder" : "box"},
                         {"x_m", o.pose.x_m},
                         {"y_m", o.pose.y_m},
                         {"yaw_rad", o.pose.yaw_rad},
                         {"size_x_m", o.size_x_m},
                         {"size_y_m", o.size_y_m},
                         {"radius_m", o.radius_m},
                         {"color", color_json(o.color)},
                         {"moving", !o.waypoints.empty()}});
  }
  arena["obstacles"] = obstacles;
  json intruders = json::object();
  for (const auto& i : sc.intruders) {
    intruders[i.name] = {{"color", color_json(i.color)}, {"start", {i.start.x_m, i.start.y_m}}};
  }
  arena["intruders"] = intruders;

  json robots = json::object();
  for (const auto& [id, r] : m.robot_series()) {
    json follow = {{"t_s", json::array()},      {"mode", json::array()},      {"target", json::array()},
                   {"following", json::array()}, {"centre_m", json::array()}, {"gap_m", json::array()},
                   {"claimed_m", json::array()}};
    for (const auto& p : r.follow) {
      follow["t_s"].push_back(ts(p.t_s));
      follow["mode"].push_back(p.mode);
      follow["target"].push_back(p.target);
      follow["following"].push_back(p.following);
      follow["centre_m"].push_back(ts(p.centre_distance_m));
      follow["gap_m"].push_back(ts(p.camera_gap_m));
      follow["claimed_m"].push_back(ts(p.claimed_distance_m));
    }
    robots[key(id)] = {{"t_s", ts_array(r.t_s)},
                       {"x_m", ts_array(r.x_m)},
                       {"y_m", ts_array(r.y_m)},
                       {"yaw_rad", ts_array(r.yaw_rad)},
                       {"clearance_m", ts_array(r.clearance_m)},
                       {"passage", {{"t_s", ts_array(r.passage_t_s)},
                                    {"left_m", ts_array(r.left_m)},
                                    {"right_m", ts_array(r.right_m)}}},
                       {"follow", follow}};
  }

  json bodies = json::object();
  for (const auto& [name, b] : m.body_series()) {
    json o = {{"kind", b.kind == BodyKind::kIntruder ? "intruder" : "obstacle"},
              {"t_s", ts_array(b.t_s)},
              {"x_m", ts_array(b.x_m)},
              {"y_m", ts_array(b.y_m)},
              {"path_m", ts_array(b.path_m)}};
    if (b.moving_since_s) o["moving_since_s"] = *b.moving_since_s;
    bodies[name] = o;
  }

  json detection = {{"t_s", json::array()}, {"mean_detected", json::array()}, {"mean_followed", json::array()},
                    {"all_followed", json::array()}};
  for (const auto& row : m.coverage().series()) {
    detection["t_s"].push_back(ts(row[0]));
    detection["mean_detected"].push_back(ts(row[1]));
    detection["mean_followed"].push_back(ts(row[2]));
    detection["all_followed"].push_back(ts(row[3]));
  }
  json wedged = json::object();
  for (const auto& [id, changes] : m.stuck().wedged_changes()) {
    json rows = json::array();
    for (const auto& c : changes) rows.push_back({ts(c[0]), c[1] > 0.5});
    wedged[key(id)] = rows;
  }
  const CoverageSeries& c = m.coverage_series();
  json coverage = {{"t_s", ts_array(c.t_s)}, {"mean_seen", ts_array(c.mean_seen)}, {"seen", json::object()},
                   {"followed", json::object()}};
  for (const auto& [name, v] : c.seen) coverage["seen"][name] = ts_array(v);
  for (const auto& [name, v] : c.followed) coverage["followed"][name] = ts_array(v);

  json events = json::array();
  for (const auto& e : m.events()) {
    events.push_back({{"seq", e.seq}, {"t_s", ts(e.t_s)}, {"frame", e.frame}, {"kind", e.kind},
                      {"robot_id", e.robot_id}, {"subject", e.subject}, {"detail", e.detail}});
  }

  return {{"scenario", sc.name},
          {"frame_period_s", sc.sonar.period_s},
          {"passage_range_m", m.config().passage_range_m},
          {"arena", arena},
          {"robots", robots},
          {"bodies", bodies},
          {"coverage", coverage},
          {"detection", detection},
          {"wedged", wedged},
          {"events", events}};
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    f << text;
    f.flush();
    if (!f) {
      // a full disk: the cut temporary goes (it would hold the space the next write needs); the file
      // itself keeps what it had
      f.close();
      std::error_code rm;
      std::filesystem::remove(tmp, rm);
      throw std::runtime_error("cannot write " + tmp.string() + " (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void write_metrics_file(const std::filesystem::path& run_dir, const RunSummary& summary, const RunMetrics& metrics,
                        bool partial, const nlohmann::json& writes) {
  std::filesystem::create_directories(run_dir);
  nlohmann::json j = metrics_json(summary, metrics, partial);
  if (!writes.is_null()) j["writes"] = writes;
  write_file_atomic(run_dir / "metrics.json", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void write_data_files(const std::filesystem::path& run_dir, const RunSummary& summary, const RunMetrics& metrics,
                      const nlohmann::json& writes) {
  write_metrics_file(run_dir, summary, metrics, false, writes);
  write_file_atomic(run_dir / "timeseries.json", timeseries_json(metrics).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void write_report(const std::filesystem::path& run_dir, const RunSummary& summary, const RunMetrics& metrics,
                  const ReportContext& context) {
  std::filesystem::create_directories(run_dir);
  write_file_atomic(run_dir / "report.md", report_markdown(summary, metrics, context));
}

}  // namespace picket::monitor
