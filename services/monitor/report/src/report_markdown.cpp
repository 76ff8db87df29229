#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "picket/monitor/report.hpp"
#include "picket/monitor/thesis_tables.hpp"

namespace picket::monitor {
namespace {

// rows of our Table 1 per robot (the thesis sampled 12 instants)
constexpr std::size_t kTable1Samples = 12;
// the most collision episodes and events listed in full
constexpr std::size_t kMaxListedEpisodes = 40;
constexpr std::size_t kMaxListedEvents = 80;

// a number with `digits` decimals, "-" when unknown
std::string num(double v, int digits = 2) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string num(const std::optional<double>& v, int digits = 2) { return v ? num(*v, digits) : std::string("-"); }

std::string pct(double fraction) { return std::isfinite(fraction) ? num(100.0 * fraction, 1) + " %" : "-"; }

std::string plot_if(const ReportContext& ctx, const std::string& file, const std::string& caption) {
  if (std::find(ctx.plots.begin(), ctx.plots.end(), file) == ctx.plots.end()) return {};
  return "![" + caption + "](" + file + ")\n\n";
}

// min-max of an array, "a-b"
template <class It>
std::string range_of(It first, It last) {
  if (first == last) return "-";
  const auto [lo, hi] = std::minmax_element(first, last);
  return num(*lo) + "-" + num(*hi);
}

std::string md_escape(std::string s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

void section_summary(std::ostringstream& o, const RunSummary& s, const RunMetrics& m, const ReportContext& ctx) {
  const ClaimCounts claims = m.claim_counts().total();
  const CoverageSummary cov = m.coverage().summary();
  o << "| | |\n|---|---|\n";
  if (claims.missed() > 0) {
    o << "| **claims missed** | **" << claims.missed() << " of " << claims.published
      << " published claims never reached the monitor: claim-based numbers below are incomplete** |\n";
  }
  if (s.frames_missed > 0) {
    o << "| **truth frames missed** | **" << s.frames_missed << " of the simulator's frames never reached the monitor "
      << "(gaps in its frame numbers; e.g. a participant lease that ran out on a starved machine): truth-based "
         "numbers below leave them out** |\n";
  }
  if (m.claim_counts().refused_total() > 0) {
    o << "| **claims refused** | **" << m.claim_counts().refused_total()
      << " claims were not credited (forged or out of bounds; see Robot processes)** |\n";
  }
  if (m.claim_counts().refused_by_robots_total() > 0) {
    o << "| **refused by robots** | **" << m.claim_counts().refused_by_robots_total()
      << " samples the robots refused themselves (frames, events or teammates' claims not from their owner; see "
         "Robot processes)** |\n";
  }
  o << "| scenario | `" << s.scenario << "` (" << md_escape(ctx.scenario_file) << ") |\n";
  if (s.frames == 0) {
    o << "| truth frames | none received (is the sim running, with the same PICKET_DDS_TAG?) |\n";
  } else {
    o << "| truth frames | " << s.frames << " (" << s.frames_missed << " missed), sim time " << num(s.first_t_s, 1)
      << "-" << num(s.last_t_s, 1) << " s |\n";
  }
  if (s.segments.size() > 1) {
    o << "| **simulator restarted** | **" << s.segments.size() - 1 << "x: the run has " << s.segments.size()
      << " segments, each restarted world put after the previous one on one timeline (starts at sim time";
    for (std::size_t i = 1; i < s.segments.size(); ++i) o << (i > 1 ? "," : "") << " " << num(s.segments[i].start_t_s, 1) << " s";
    o << ")** |\n";
  }
  if (s.truth_refused > 0) {
    o << "| **truth refused** | **" << s.truth_refused
      << " truth samples from a writer other than the simulator the monitor believed (a stranger or a second sim "
         "on this tag) were not counted** |\n";
  }
  o << "| real-time factor (last truth) | " << num(s.rtf) << " |\n";
  o << "| monitor ended | " << md_escape(ctx.end_reason) << " after " << num(ctx.wall_duration_s, 1) << " s wall |\n";
  o << "| collisions involving a robot | " << s.collisions.total() << " |\n";
  o << "| claims received / published | " << claims.received << " / " << claims.published << " |\n";
  o << "| detected (mean fraction of frames some robot's claim sees each intruder) | " << pct(cov.mean_detected())
    << " |\n";
  o << "| followed (mean fraction of frames some live robot follows each intruder, by body) | "
    << pct(cov.mean_followed()) << " |\n";
  o << "| all followed (fraction of frames every intruder is followed at once) | " << pct(cov.all_followed()) << " |\n";
  o << "| all followed, each at a measured distance (not only driven toward from beyond depth range) | "
    << pct(cov.all_followed_measured()) << " |\n";
  o << "| in view (truth pixels: mean fraction of frames some camera shows each intruder) | " << pct(s.coverage_mean)
    << " |\n";
  o << "| wedged robots (moved < 0.3 m in 10 s, online, not at a standoff) | "
    << m.stuck().wedged_robots() << " |\n";
  o << "| target choice agrees with truth | " << pct(s.selection.fraction()) << " of " << s.selection.compared
    << " claims (strict " << pct(s.selection.strict_fraction()) << "; with two or more in view "
    << pct(s.selection.contested_fraction()) << " of " << s.selection.contested << ") |\n";
  o << "| decision latency p50 / p99 | " << num(s.latency.p50_ms) << " / " << num(s.latency.p99_ms) << " ms ("
    << s.latency.samples << " answers) |\n";
  o << "| visibility threshold | " << m.config().min_visible_pixels << " pixels (the thesis's "
    << kThesisSearchPixels << " of " << kThesisImagePixels << ", scaled to the " << m.scenario().camera.width_px
    << "x" << m.scenario().camera.height_px << " camera) |\n\n";
}

void section_table1(std::ostringstream& o, const RunSummary& s, const RunMetrics& m, const ReportContext& ctx) {
  o << "## Table 1: centring in the passage\n\n";
  o << "**Thesis** (its 4.2, Table 1, as printed; metres, sonar readings; a side seeing nothing reads 5 m): "
       "every robot stays near the midpoint between left and right obstacles (gaps 1.2-5.5 m), with no "
       "collision reported.\n\n";
  o << "| robot | quantity |";
  for (const double t : kThesisTable1Times_s) o << " " << num(t, 0) << " s |";
  o << "\n|---|---|";
  for (std::size_t i = 0; i < kThesisTable1Times_s.size(); ++i) o << "---|";
  o << "\n";
  for (const auto& r : thesis_table1()) {
    const std::pair<const char*, const std::array<double, 12>*> rows[] = {
        {"left (m)", &r.left_m}, {"right (m)", &r.right_m}, {"total (m)", &r.total_m}, {"suggested (m)", &r.suggested_m}};
    for (const auto& [label, values] : rows) {
      o << "| " << r.robot << " | " << label << " |";
      for (const double v : *values) o << " " << num(v) << " |";
      o << "\n";
    }
  }
  o << "\n(The thesis's totals and suggested positions are printed as it rounded them; e.g. robot 2 at 3 s "
       "reads 1.79 + 1.01 = 2.80 but prints 2.79.)\n\n";

  o << "**Side by side.** Offset from the midpoint = (left - right) / 2 (positive: right of the midpoint). "
       "Ours is measured from ground truth: rays at +-90 deg from the robot origin against the static "
       "obstacle and wall footprints, counted while both sides are within "
    << num(m.config().passage_range_m, 1) << " m (the thesis's P < 3.2 m).\n\n";
  o << "| robot | thesis mean \\|offset\\| | thesis max \\|offset\\| | thesis gap | ours mean \\|offset\\| | "
       "ours max \\|offset\\| | ours gap | ours frames in passage (sim time) | ours min clearance |\n";
  o << "|---|---|---|---|---|---|---|---|---|\n";
  std::set<std::uint32_t> ids;
  for (const auto& [id, r] : s.robots) ids.insert(id);
  for (const auto& r : thesis_table1()) ids.insert(static_cast<std::uint32_t>(r.robot));
  for (const std::uint32_t id : ids) {
    o << "| " << id << " |";
    const auto t = std::find_if(thesis_table1().begin(), thesis_table1().end(),
                                [&](const ThesisCentringRow& r) { return static_cast<std::uint32_t>(r.robot) == id; });
    if (t != thesis_table1().end()) {
      double sum = 0.0;
      double mx = 0.0;
      for (std::size_t i = 0; i < t->left_m.size(); ++i) {
        const double off = std::abs(t->left_m[i] - t->right_m[i]) / 2.0;
        sum += off;
        mx = std::max(mx, off);
      }
      o << " " << num(sum / static_cast<double>(t->left_m.size())) << " | " << num(mx) << " | "
        << range_of(t->total_m.begin(), t->total_m.end()) << " |";
    } else {
      o << " - | - | - |";
    }
    const auto r = s.robots.find(id);
    if (r == s.robots.end()) {
      o << " - | - | - | - | - |\n";
      continue;
    }
    const CentringStats& c = r->second.centring;
    o << " " << num(c.mean_abs_offset_m) << " | " << num(c.max_abs_offset_m) << " | " << num(c.min_gap_m) << "-"
      << num(c.max_gap_m) << " | " << c.samples << " (" << num(c.first_s, 1) << "-" << num(c.last_s, 1) << " s) | "
      << num(r->second.clearance.min_m) << " m"
      << (std::isfinite(r->second.clearance.min_m) ? " to " + r->second.clearance.nearest : std::string()) << " |\n";
  }
  o << "\nCollisions: thesis none reported; ours " << s.collisions.total() << " (robot-obstacle "
    << s.collisions.count(CollisionType::kRobotObstacle) << ", robot-wall " << s.collisions.count(CollisionType::kRobotWall)
    << ", robot-robot " << s.collisions.count(CollisionType::kRobotRobot) << ", robot-intruder "
    << s.collisions.count(CollisionType::kRobotIntruder) << ").\n\n";

  o << "**Ours, sampled like the thesis** (12 instants evenly over each robot's frames in the passage; "
       "total = left + right, midpoint = total / 2 as the thesis's suggested position):\n\n";
  for (const auto& [id, series] : m.robot_series()) {
    const auto samples = passage_samples(series, kTable1Samples);
    if (samples.empty()) {
      o << "- robot " << id << ": never inside the passage region.\n";
      continue;
    }
    o << "| robot " << id << " | ";
    for (const auto& smp : samples) o << num(smp[0], 1) << " s | ";
    o << "\n|---|";
    for (std::size_t i = 0; i < samples.size(); ++i) o << "---|";
    o << "\n| left (m) |";
    for (const auto& smp : samples) o << " " << num(smp[1]) << " |";
    o << "\n| right (m) |";
    for (const auto& smp : samples) o << " " << num(smp[2]) << " |";
    o << "\n| total (m) |";
    for (const auto& smp : samples) o << " " << num(smp[1] + smp[2]) << " |";
    o << "\n| midpoint (m) |";
    for (const auto& smp : samples) o << " " << num((smp[1] + smp[2]) / 2.0) << " |";
    o << "\n| offset (m) |";
    for (const auto& smp : samples) o << " " << num((smp[1] - smp[2]) / 2.0) << " |";
    o << "\n\n";
  }
  for (const auto& [id, series] : m.robot_series()) {
    o << plot_if(ctx, "centering_robot_" + std::to_string(id) + ".png",
                 "robot " + std::to_string(id) + ": left/right clearance and midpoint offset (like the thesis's Fig. 23-26)");
  }
  o << plot_if(ctx, "clearance.png", "each robot's clearance to the nearest obstacle, wall or robot");
}

void choice_table(std::ostringstream& o, const char* title, const std::vector<ThesisChoiceRow>& rows) {
  o << "| " << title << " | blue (m) | green (m) | nearer by its numbers | follows (its text) |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    o << "| " << r.label << " | " << num(r.blue_m) << " | " << num(r.green_m) << " | "
      << (r.blue_m < r.green_m ? "blue" : "green") << " | " << r.follows << " |\n";
  }
  o << "\n";
}

void our_choice_table(std::ostringstream& o, const RunSummary& s, const RunMetrics& m, bool first) {
  std::vector<std::string> names = m.floor().intruders;
  o << "| robot | sim time (s) |";
  for (const auto& n : names) o << " " << n << " true (m) | " << n << " measured (m) |";
  o << " claims | truly nearest | agrees |\n|---|---|";
  for (std::size_t i = 0; i < names.size(); ++i) o << "---|---|";
  o << "---|---|---|\n";
  for (const auto& [id, r] : s.robots) {
    const auto& snap = first ? r.first_choice : r.last_choice;
    if (!snap) {
      o << "| " << id << " | never saw two intruders at once |";
      for (std::size_t i = 0; i < names.size(); ++i) o << " | |";
      o << " | | |\n";
      continue;
    }
    o << "| " << id << " | " << num(snap->t_s, 1) << " |";
    for (const auto& n : names) {
      const auto t = snap->true_distance_m.find(n);
      const auto me = snap->measured_distance_m.find(n);
      o << " " << (t != snap->true_distance_m.end() ? num(t->second) : "-") << " | "
        << (me != snap->measured_distance_m.end() ? num(me->second) : "-") << " |";
    }
    o << " " << snap->target << " | " << snap->nearest << " | " << (snap->agrees ? "yes" : "**no**") << " |\n";
  }
  o << "\n";
}

void section_tables23(std::ostringstream& o, const RunSummary& s, const RunMetrics& m) {
  o << "## Tables 2-3: target choice\n\n";
  o << "**Thesis** (its 4.3): each robot measures its distance to both intruders with the range finder "
       "(max 10 m) and follows the nearer; in the layout of Table 2, 1 robot followed blue and 3 green.\n\n";
  choice_table(o, "Table 2", thesis_table2());
  choice_table(o, "Table 3", thesis_table3());
  o << "(As printed: Table 3's fourth row is labelled \"Robot 3\" (it is robot 4), and by its own numbers "
       "that robot's nearer intruder is green (5.25 m < 7.29 m) although the text says robots 3 and 4 follow "
       "blue; Table 3 also has a 4.99 m reading, under the 5-8.5 m of Table 2.)\n\n";
  o << "**Ours**: every claim with a target is compared with the intruder the robot's camera truly sees "
       "nearest (true distance camera to intruder centre, views with at least "
    << m.config().min_visible_pixels << " pixels); true distances within " << num(m.config().selection_tie_m)
    << " m count as a tie (the robot measures to the nearest surface, the truth to the centre). "
       "Our Table 2 is each robot's first claim with two or more intruders truly in view; our Table 3 its last.\n\n";
  o << "*First choice (our Table 2):*\n\n";
  our_choice_table(o, s, m, true);
  o << "*Last choice (our Table 3):*\n\n";
  our_choice_table(o, s, m, false);
  std::map<std::string, std::size_t> first_counts;
  for (const auto& [id, r] : s.robots) {
    if (r.first_choice) ++first_counts[r.first_choice->target];
  }
  o << "Who followed whom at the first choice: ";
  if (first_counts.empty()) o << "no robot ever had two intruders in view";
  bool sep = false;
  for (const auto& [name, n] : first_counts) {
    o << (sep ? ", " : "") << n << " robot" << (n == 1 ? "" : "s") << " " << name;
    sep = true;
  }
  o << " (thesis Table 2: 1 robot blue, 3 green).\n\n";
  o << "| robot | claims compared | agree | strict | with two or more in view | agree there | unmatched claims |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& [id, r] : s.robots) {
    const SelectionCounts& c = r.selection;
    o << "| " << id << " | " << c.compared << " | " << pct(c.fraction()) << " | " << pct(c.strict_fraction()) << " | "
      << c.contested << " | " << pct(c.contested_fraction()) << " | " << c.unmatched << " |\n";
  }
  const SelectionCounts& c = s.selection;
  o << "| all | " << c.compared << " | " << pct(c.fraction()) << " | " << pct(c.strict_fraction()) << " | " << c.contested
    << " | " << pct(c.contested_fraction()) << " | " << c.unmatched << " |\n\n";
}

void section_table4(std::ostringstream& o, const RunSummary& s, const ReportContext& ctx) {
  o << "## Table 4: following a moving intruder\n\n";
  o << "**Thesis** (its 4.3, Table 4): while green moved 1.45 m in 12 s, robots 3 and 4 held 1.79-1.84 m "
       "from it (range-finder distance).\n\n";
  o << "| time (s) | distance moved by intruder (m) | intruder - robot 3 (m) | intruder - robot 4 (m) |\n|---|---|---|---|\n";
  for (const auto& r : thesis_table4()) {
    o << "| " << num(r.t_s, 0) << " | " << num(r.moved_m) << " | " << num(r.robot3_m) << " | " << num(r.robot4_m) << " |\n";
  }
  o << "\n**Ours**: from the moment each intruder starts moving (or is first followed, if it never moves), "
       "every 4 s; per follower the true gap from its camera to the intruder's body (what a range finder "
       "reads), the centre-to-centre distance in brackets; only robots claiming that intruder in pursue or "
       "stop mode at that instant.\n\n";
  if (s.follow_tables.empty()) o << "No intruder was followed during the run.\n\n";
  for (const auto& t : s.follow_tables) {
    if (t.rows.empty()) continue;
    o << "*" << t.intruder << "* (from " << num(t.start_s, 1) << " s):\n\n| time (s) | moved (m) |";
    for (const auto id : t.robots) o << " robot " << id << " (m) |";
    o << "\n|---|---|";
    for (std::size_t i = 0; i < t.robots.size(); ++i) o << "---|";
    o << "\n";
    double lo = INFINITY;
    double hi = -INFINITY;
    for (const auto& row : t.rows) {
      o << "| " << num(row.t_s, 1) << " | " << num(row.moved_m) << " |";
      for (const auto id : t.robots) {
        const auto g = row.gap_m.find(id);
        if (g == row.gap_m.end()) {
          o << " - |";
          continue;
        }
        lo = std::min(lo, g->second);
        hi = std::max(hi, g->second);
        o << " " << num(g->second) << " (" << num(row.centre_m.at(id)) << ") |";
      }
      o << "\n";
    }
    const auto& last = t.rows.back();
    o << "\nWhile " << t.intruder << " moved " << num(last.moved_m) << " m in " << num(last.t_s - t.start_s, 0) << " s, "
      << t.robots.size() << " robot" << (t.robots.size() == 1 ? "" : "s") << " held " << num(lo) << "-" << num(hi)
      << " m from it (thesis: 1.45 m in 12 s, 2 robots, 1.79-1.84 m).\n\n";
  }
  o << "| robot | follow samples | gap mean / min / max (m) | centre mean / min / max (m) | "
       "\\|estimate - true gap\\| mean (m) | followed |\n|---|---|---|---|---|---|\n";
  for (const auto& [id, r] : s.robots) {
    const FollowStats& f = r.follow;
    std::string by;
    for (const auto& [name, n] : f.samples_by_target) by += (by.empty() ? "" : ", ") + name + " " + std::to_string(n);
    o << "| " << id << " | " << f.samples << " | " << num(f.mean_gap_m) << " / " << num(f.min_gap_m) << " / "
      << num(f.max_gap_m) << " | " << num(f.mean_centre_m) << " / " << num(f.min_centre_m) << " / " << num(f.max_centre_m)
      << " | " << num(f.mean_abs_estimate_error_m) << " | " << (by.empty() ? "-" : by) << " |\n";
  }
  o << "\n" << plot_if(ctx, "follow_distance.png", "distance to the followed intruder over time (like the thesis's Fig. 31)");
}

void section_coverage(std::ostringstream& o, const RunSummary& s, const RunMetrics& m, const ReportContext& ctx) {
  const CoverageSummary cov = m.coverage().summary();
  o << "## Coverage (Parker's CMOMMT)\n\n";
  o << "Per intruder body, the fraction of truth frames in which: *in view* - some robot's camera image holds at "
       "least " << m.config().min_visible_pixels << " of its pixels (truth, what the renderer drew, whether or not "
       "a robot noticed); *detected* - some live robot's current claim has a sighting matched to that body; "
       "*followed* - some live robot's current claim has that body as its target (*measured*: with a depth "
       "reading of it, not only a bearing: a robot driving toward an intruder seen beyond depth range names it "
       "with its bearing alone). Sightings and targets are "
       "matched to bodies by geometry (bearing and depth from the robot's true pose), not by colour name. "
       "*All followed*: every intruder followed at once. The thesis leaves \"each intruder followed by at least "
       "one robot\" open; this is that measure.\n\n";
  o << "| intruder | in view (truth) | detected | followed | followed, measured | first in view (s) | first detection "
       "(s) | first followed (s) | starts moving (s) | path (m) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, c] : cov.intruders) {
    const auto i = s.intruders.find(name);
    o << "| " << name << " | " << pct(cov.fraction(c.in_view_frames)) << " | " << pct(cov.fraction(c.detected_frames))
      << " | " << pct(cov.fraction(c.followed_frames)) << " | " << pct(cov.fraction(c.followed_measured_frames))
      << " | " << num(c.first_in_view_s, 1) << " | "
      << num(c.first_detected_s, 1) << " | " << num(c.first_followed_s, 1) << " | "
      << (i != s.intruders.end() ? num(i->second.moving_since_s, 1) : "-") << " | "
      << (i != s.intruders.end() ? num(i->second.path_m) : "-") << " |\n";
  }
  o << "| mean | " << pct(cov.mean_in_view()) << " | " << pct(cov.mean_detected()) << " | " << pct(cov.mean_followed())
    << " | " << pct(cov.mean_followed_measured()) << " | | | | | |\n\n";
  o << "All followed: " << pct(cov.all_followed()) << " of " << cov.frames << " frames; each at a measured distance: "
    << pct(cov.all_followed_measured()) << ".\n\n";
  o << plot_if(ctx, "coverage.png", "coverage over time");
}

void section_collisions(std::ostringstream& o, const RunSummary& s, const RunMetrics& m, const ReportContext& ctx) {
  o << "## Collisions, contact time and stuck robots\n\n";
  o << "A collision is one contact episode: a pair of bodies touching over consecutive truth frames; contact "
       "time is the seconds of touching, summed over pairs.\n\n";
  o << "| type | episodes | contact (s) |\n|---|---|---|\n";
  double contact_total = 0.0;
  for (std::size_t i = 0; i < kCollisionTypes; ++i) {
    const double c = m.stuck().contact_s()[i];
    if (static_cast<CollisionType>(i) != CollisionType::kOther) contact_total += c;
    o << "| " << collision_type_name(static_cast<CollisionType>(i)) << " | " << s.collisions.by_type[i] << " | "
      << num(c, 1) << " |\n";
  }
  o << "| **total (involving a robot)** | " << s.collisions.total() << " | " << num(contact_total, 1) << " |\n\n";
  o << "A robot is *wedged* while, over a 10 s window, it stays within 0.3 m, online and not holding at a "
       "standoff (claim mode stop with a target). " << m.stuck().wedged_robots() << " robot"
    << (m.stuck().wedged_robots() == 1 ? " was" : "s were") << " wedged at least once.\n\n";
  if (m.stuck().wedged_robots() > 0) {
    o << "| robot | wedged (s) | stretches | first from (s) |\n|---|---|---|---|\n";
    for (const auto& [id, r] : m.stuck().robots()) {
      if (r.wedged_s <= 0.0) continue;
      o << "| " << id << " | " << num(r.wedged_s, 1) << " | " << r.episodes << " | " << num(r.first_wedged_s, 1) << " |\n";
    }
    o << "\n";
  }
  o << plot_if(ctx, "stuck.png", "contact time per type and each robot's wedged stretches");
  if (!s.collisions.episodes.empty()) {
    o << "| # | bodies | type | from (s) | to (s) |\n|---|---|---|---|---|\n";
    std::size_t k = 0;
    for (const auto& e : s.collisions.episodes) {
      if (++k > kMaxListedEpisodes) {
        o << "| ... | " << s.collisions.episodes.size() - kMaxListedEpisodes << " more in metrics.json | | | |\n";
        break;
      }
      o << "| " << k << " | " << md_escape(e.a) << " - " << md_escape(e.b) << " | " << collision_type_name(e.type) << " | "
        << num(e.start_s) << " | " << num(e.end_s) << " |\n";
    }
    o << "\n";
  }
  o << "| robot | min clearance (m) | to | at (s) |\n|---|---|---|---|\n";
  for (const auto& [id, r] : s.robots) {
    o << "| " << id << " | " << num(r.clearance.min_m) << " | "
      << (std::isfinite(r.clearance.min_m) ? r.clearance.nearest : "-") << " | " << num(r.clearance.at_s, 1) << " |\n";
  }
  o << "\n";
}

void section_processes(std::ostringstream& o, const RunSummary& s, const RunMetrics& m) {
  o << "## Robot processes\n\n";
  const auto counts = m.claim_counts().per_robot();
  o << "Claims: published is counted from each session's claim sequence numbers (highest + 1), received is what "
       "the monitor credited.\n\n| robot | claims published | received | missed |\n|---|---|---|---|\n";
  for (const auto& [id, c] : counts) {
    o << "| " << id << " | " << c.published << " | " << c.received << " | "
      << (c.missed() > 0 ? "**" + std::to_string(c.missed()) + "**" : std::string("0")) << " |\n";
  }
  const ClaimCounts total = m.claim_counts().total();
  o << "| all | " << total.published << " | " << total.received << " | " << total.missed() << " |\n\n";
  if (m.claim_counts().refused_total() > 0) {
    o << "Claims refused (not from the participant that owns the robot's presence, or out of bounds):\n\n"
         "| reason | claims |\n|---|---|\n";
    for (const auto& [reason, n] : m.claim_counts().refused_by_reason()) o << "| " << md_escape(reason) << " | " << n << " |\n";
    o << "\n| robot id claimed | refused |\n|---|---|\n";
    for (const auto& [id, n] : m.claim_counts().refused_by_robot()) o << "| " << id << " | " << n << " |\n";
    o << "\n";
  } else {
    o << "No claim was refused.\n\n";
  }
  if (m.claim_counts().refused_by_robots_total() > 0) {
    o << "Refused by the robots themselves (counts their claims carry: sensor frames and simulator events not from "
         "the simulator that spawned them, teammates' claims not from the participant that owns that teammate's "
         "presence):\n\n| robot | reason | refused |\n|---|---|---|\n";
    for (const auto& [id, reasons] : m.claim_counts().refused_by_robots()) {
      for (const auto& [reason, n] : reasons) o << "| " << id << " | " << md_escape(reason) << " | " << n << " |\n";
    }
    o << "\n";
  }
  o << "| robot | online at end | sessions | frames published | answered | dropped | late | rejected | clamped | "
       "watchdog frames | latency p50 / p99 (ms) | claims | modes |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [id, r] : s.robots) {
    const ProcessStats& p = r.process;
    std::string modes;
    for (const auto& [mode, n] : r.modes) modes += (modes.empty() ? "" : ", ") + (mode.empty() ? "?" : mode) + " " + std::to_string(n);
    o << "| " << id << " | " << (p.online ? "yes" : "no") << " | " << p.sessions << " | " << p.frames_published << " | "
      << p.frames_answered << " | " << p.frames_dropped << " | " << p.frames_late << " | " << p.commands_rejected << " | "
      << p.commands_clamped << " | " << p.watchdog_frames << " | " << num(r.latency.p50_ms) << " / "
      << num(r.latency.p99_ms) << " | " << r.claims << " | " << (modes.empty() ? "-" : modes) << " |\n";
  }
  o << "\n";
}

void section_events(std::ostringstream& o, const RunSummary& s, const RunMetrics& m) {
  o << "## Events\n\n";
  if (s.event_counts.empty()) {
    o << "No simulator events were received.\n\n";
    return;
  }
  o << "| kind | count |\n|---|---|\n";
  for (const auto& [kind, n] : s.event_counts) o << "| " << kind << " | " << n << " |\n";
  o << "\n| sim time (s) | kind | robot | subject | detail |\n|---|---|---|---|---|\n";
  std::size_t k = 0;
  for (const auto& e : m.events()) {
    if (++k > kMaxListedEvents) {
      o << "| ... | " << m.events().size() - kMaxListedEvents << " more in timeseries.json | | | |\n";
      break;
    }
    o << "| " << num(e.t_s) << " | " << e.kind << " | " << (e.robot_id == 0 ? std::string("-") : std::to_string(e.robot_id))
      << " | " << md_escape(e.subject) << " | " << md_escape(e.detail) << " |\n";
  }
  o << "\n";
}

}  // namespace

std::string report_markdown(const RunSummary& s, const RunMetrics& m, const ReportContext& ctx) {
  std::ostringstream o;
  o << "# picket run report: " << s.scenario << "\n\n";
  if (ctx.partial) {
    o << "**Partial report**: written while the run was going (sim time " << num(s.last_t_s, 1)
      << " s); the monitor has not written its end. If it stays like this, the monitor was stopped or killed "
         "before the run ended.\n\n";
  }
  if (!ctx.writes_note.empty()) o << "**Writes failed**: " << md_escape(ctx.writes_note) << ".\n\n";
  section_summary(o, s, m, ctx);
  o << plot_if(ctx, "trajectories.png", "top-down trajectories: arena, obstacles, robots' and intruders' paths");
  if (ctx.plots.empty()) o << "*No plots: " << (ctx.plot_note.empty() ? "the plot script wrote none" : ctx.plot_note) << ".*\n\n";
  else if (!ctx.plot_note.empty()) o << "*Plots: " << ctx.plot_note << ".*\n\n";
  if (ctx.video_file) o << "Top-down video: [" << *ctx.video_file << "](" << *ctx.video_file << ")";
  else o << "No video";
  o << (ctx.video_note.empty() ? "" : " (" + ctx.video_note + ")") << ".\n\n";
  if (!ctx.mask_note.empty()) o << "Mask tiles: " << md_escape(ctx.mask_note) << ".\n\n";
  section_table1(o, s, m, ctx);
  section_tables23(o, s, m);
  section_table4(o, s, ctx);
  section_coverage(o, s, m, ctx);
  section_collisions(o, s, m, ctx);
  section_processes(o, s, m);
  section_events(o, s, m);
  o << "## How these are measured\n\n"
       "All from ground truth (sim/truth), never from what the robots say about themselves, except where a "
       "claim is what is judged. Numbers in metrics.json that could not be measured are left out.\n\n"
       "- clearance: footprint circle of radius " << num(m.config().footprint_radius_m) << " m around the robot origin to the "
       "nearest wall, obstacle or other robot footprint, exactly (point-to-box, point-to-circle); negative = overlap.\n"
       "- follow distance: claims with a target in mode pursue or stop, matched to the truth of the claim's frame.\n"
       "- followed: a robot's newest claim counts while it is at most " << m.config().claim_stale_frames
    << " frames old and the sim calls the robot online.\n"
       "- latency: each robot's last_latency_ms (the sim's sensor publish to the answer's write, by the write's source time), one sample per answered "
       "frame seen in the truth.\n"
       "- frames dropped: frames published to a robot minus frames it answered, as the sim last reported.\n";
  return o.str();
}

}  // namespace picket::monitor
