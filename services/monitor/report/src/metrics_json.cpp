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

  // per intruder: its track (how far, moving since) and the frames in view / followed by body (coverage)
  json intruders = json::object();
  for (const auto& [name, i] : s.intruders) {
    json o = {{"seen_frames", i.seen_frames}, {"followed_frames", i.followed_frames}, {"path_m", i.path_m}};
    put(o, "moving_since_s", i.moving_since_s);
    intruders[name] = o;
  }
  out["intruders"] = intruders;

  std::size_t total_events = 0;
  for (const auto& [kind, n] : s.event_counts) total_events += n;
  out["events"] = {{"total", total_events}, {"counts", s.event_counts}};
  // the per-metric accumulators add their own keys (claims, collisions, clearance, centring, latency and
  // processes, selection, follow, coverage, contact time, stuck)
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
  const CoverageSeries c = m.coverage_series();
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
