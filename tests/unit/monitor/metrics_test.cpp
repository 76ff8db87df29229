#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "monitor_test_support.hpp"
#include "picket/monitor/run_metrics.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;

TEST_CASE("a pair touching over consecutive frames is one collision episode", "[monitor][collisions]") {
  auto sc = arena_scenario();
  sc.obstacles = {box("crate", 10, 5, 2, 2)};
  RunMetrics m(sc);
  for (std::uint64_t k = 0; k < 10; ++k) {
    TruthFrame t = frame(k);
    if (k >= 2 && k <= 4) t.contacts.push_back({"robot_1", "crate"});
    if (k == 3) {
      t.contacts.push_back({"crate", "robot_1"});  // the same pair again, other order
      t.contacts.push_back({"blue", "crate"});     // an intruder's own bump: not the fleet's
    }
    if (k == 5) t.contacts.push_back({"robot_1", "robot_2"});
    if (k == 5 || k == 6) t.contacts.push_back({"wall_north", "robot_2"});
    if (k == 7) t.contacts.push_back({"robot_1", "crate"});  // a second episode
    if (k == 8) t.contacts.push_back({"robot_1", "blue"});
    m.add_truth(t);
  }
  const RunSummary s = m.summary();
  CHECK(s.collisions.count(CollisionType::kRobotObstacle) == 2);
  CHECK(s.collisions.count(CollisionType::kRobotRobot) == 1);
  CHECK(s.collisions.count(CollisionType::kRobotWall) == 1);
  CHECK(s.collisions.count(CollisionType::kRobotIntruder) == 1);
  CHECK(s.collisions.count(CollisionType::kOther) == 1);
  CHECK(s.collisions.total() == 5);
  REQUIRE(s.collisions.episodes.size() == 6);
  const auto& first = s.collisions.episodes.front();
  CHECK(first.a == "crate");
  CHECK(first.b == "robot_1");
  CHECK(first.first_frame == 2);
  CHECK(first.last_frame == 4);
  CHECK(first.end_s == Approx(4 * 0.064));
}

TEST_CASE("coverage counts frames in which some camera sees an intruder", "[monitor][coverage]") {
  RunMetrics m(arena_scenario());
  REQUIRE(m.config().min_visible_pixels == 6);  // 160 x 120 camera
  for (std::uint64_t k = 0; k < 10; ++k) {
    TruthFrame t = frame(k);
    if (k < 5) t.views.push_back({1, "blue", 50, 5.0});
    if (k >= 5 && k < 9) t.views.push_back({2, "green", 3, 8.0});  // too few pixels to count
    if (k == 9) t.views.push_back({2, "green", 10, 8.0});
    m.add_truth(t);
  }
  const RunSummary s = m.summary();
  CHECK(s.intruders.at("blue").seen_fraction == Approx(0.5));
  CHECK(s.intruders.at("green").seen_fraction == Approx(0.1));
  CHECK(s.coverage_mean == Approx(0.3));
  CHECK(*s.intruders.at("blue").first_seen_s == Approx(0.0));
  CHECK(*s.intruders.at("green").first_seen_s == Approx(9 * 0.064));
  const auto& series = m.coverage_series();
  REQUIRE(series.t_s.size() == 10);
  CHECK(series.seen.at("blue")[4] == Approx(1.0));
  CHECK(series.seen.at("blue").back() == Approx(0.5));
  CHECK(series.mean_seen.back() == Approx(0.3));
  CHECK(m.coverage_so_far() == Approx(0.3));
}

TEST_CASE("followed coverage counts fresh claims of online robots only", "[monitor][coverage]") {
  auto cfg = metrics_config_for(arena_scenario());
  cfg.claim_stale_frames = 3;
  RunMetrics m(arena_scenario(), cfg);
  m.add_claim(claim(1, 0, "blue"));
  m.add_claim(claim(2, 0, "green"));
  for (std::uint64_t k = 0; k < 10; ++k) {
    TruthFrame t = frame(k);
    t.robots = {online(1, k < 5), online(2)};
    m.add_truth(t);
    if (k < 6) m.add_claim(claim(1, k, "blue"));  // robot 1 keeps claiming, but goes offline at 5
  }
  const RunSummary s = m.summary();
  // blue: frames 0-4 (robot 1 offline from 5); green: frames 0-3 (the frame-0 claim is stale after 3)
  CHECK(s.intruders.at("blue").followed_fraction == Approx(0.5));
  CHECK(s.intruders.at("green").followed_fraction == Approx(0.4));
  CHECK(s.followed_mean == Approx(0.45));
  CHECK(*s.intruders.at("blue").first_followed_s == Approx(0.0));
}

TEST_CASE("clearance is measured from the footprint circle to exact surfaces", "[monitor][clearance]") {
  auto sc = arena_scenario();
  sc.obstacles = {box("crate", 10, 5, 2, 2)};  // faces at x = 9, 11 and y = 4, 6
  RunMetrics m(sc);
  TruthFrame t0 = frame(0);
  t0.bodies = {robot(1, 7, 5), robot(2, 8.5, 7.0)};
  m.add_truth(t0);
  TruthFrame t1 = frame(1);
  t1.bodies = {robot(1, 8.5, 5), robot(2, 8.5, 7.0)};
  m.add_truth(t1);
  const RunSummary s = m.summary();
  const auto& r1 = s.robots.at(1).clearance;
  CHECK(r1.min_m == Approx(0.5 - 0.3));
  CHECK(r1.nearest == "crate");
  CHECK(r1.at_s == Approx(0.064));
  CHECK(m.robot_series().at(1).clearance_m.front() == Approx(2.0 - 0.3));
  const auto& r2 = s.robots.at(2).clearance;
  CHECK(r2.min_m == Approx(std::hypot(0.5, 1.0) - 0.3));
  CHECK(r2.nearest == "crate");

  // two robots alone in the middle of a big arena: the other robot is the nearest surface
  auto open = arena_scenario();
  open.arena.size_x_m = 40;
  open.arena.size_y_m = 40;
  RunMetrics m2(open);
  TruthFrame t = frame(0);
  t.bodies = {robot(1, 20, 20), robot(2, 21, 20)};
  m2.add_truth(t);
  CHECK(m2.summary().robots.at(1).clearance.min_m == Approx(1.0 - 0.6));
  CHECK(m2.summary().robots.at(1).clearance.nearest == "robot_2");
  // walls: 0.2 m thick inside the arena
  TruthFrame near_wall = frame(1);
  near_wall.bodies = {robot(3, 1.0, 20)};
  m2.add_truth(near_wall);
  CHECK(m2.summary().robots.at(3).clearance.min_m == Approx(0.8 - 0.3));
  CHECK(m2.summary().robots.at(3).clearance.nearest == "wall_west");
}

TEST_CASE("centring: a robot on the centre line of a symmetric corridor has zero offset", "[monitor][centring]") {
  auto sc = arena_scenario();
  sc.obstacles = {box("north", 10, 7, 10, 2), box("south", 10, 3, 10, 2)};  // faces at y = 6 and y = 4
  RunMetrics m(sc);
  for (std::uint64_t k = 0; k < 5; ++k) {
    TruthFrame t = frame(k);
    t.bodies = {robot(1, 7.0 + 0.5 * static_cast<double>(k), 5.0)};
    m.add_truth(t);
  }
  const auto c = m.summary().robots.at(1).centring;
  CHECK(c.samples == 5);
  CHECK(c.mean_abs_offset_m == Approx(0.0).margin(1e-12));
  CHECK(c.max_abs_offset_m == Approx(0.0).margin(1e-12));
  CHECK(c.mean_gap_m == Approx(2.0));
  const auto& series = m.robot_series().at(1);
  CHECK(series.left_m.front() == Approx(1.0));
  CHECK(series.right_m.front() == Approx(1.0));
}

TEST_CASE("centring: an off-centre robot has the known offset, whichever way it faces", "[monitor][centring]") {
  auto sc = arena_scenario();
  sc.obstacles = {box("north", 10, 7, 10, 2), box("south", 10, 3, 10, 2)};
  RunMetrics m(sc);
  TruthFrame t0 = frame(0);
  t0.bodies = {robot(1, 10, 5.4, 0.0)};  // heading east: north is its left
  m.add_truth(t0);
  TruthFrame t1 = frame(1);
  t1.bodies = {robot(1, 10, 5.4, std::numbers::pi)};  // heading west: north is its right
  m.add_truth(t1);
  TruthFrame t2 = frame(2);
  t2.bodies = {robot(1, 10, 5.0, 0.0)};
  m.add_truth(t2);
  TruthFrame t3 = frame(3);
  t3.bodies = {robot(1, 2.0, 5.0, 0.0)};  // out of the corridor: walls 4.8 m away on each side
  m.add_truth(t3);
  const auto& series = m.robot_series().at(1);
  REQUIRE(series.passage_t_s.size() == 3);
  CHECK(series.left_m[0] == Approx(0.6));
  CHECK(series.right_m[0] == Approx(1.4));
  CHECK(series.left_m[1] == Approx(1.4));
  CHECK(series.right_m[1] == Approx(0.6));
  const auto c = m.summary().robots.at(1).centring;
  CHECK(c.mean_abs_offset_m == Approx(0.8 / 3.0));
  CHECK(c.max_abs_offset_m == Approx(0.4));
  CHECK(c.last_s == Approx(2 * 0.064));
}

TEST_CASE("passage_samples spreads our Table 1 over the time in the passage", "[monitor][centring]") {
  RobotSeries s;
  for (int i = 0; i < 100; ++i) {
    s.passage_t_s.push_back(i);
    s.left_m.push_back(1.0);
    s.right_m.push_back(2.0);
  }
  const auto rows = passage_samples(s, 12);
  REQUIRE(rows.size() == 12);
  CHECK(rows.front()[0] == 0.0);
  CHECK(rows.back()[0] == 99.0);
  CHECK(passage_samples(s, 200).size() == 100);
  CHECK(passage_samples(RobotSeries{}, 12).empty());
}

TEST_CASE("target choice is judged against the truly nearest intruder in view", "[monitor][selection]") {
  RunMetrics m(arena_scenario());
  auto seen = [](std::uint64_t k, double blue_m, double green_m) {
    TruthFrame t = frame(k);
    if (std::isfinite(blue_m)) t.views.push_back({1, "blue", 100, blue_m});
    if (std::isfinite(green_m)) t.views.push_back({1, "green", 100, green_m});
    return t;
  };
  m.add_truth(seen(0, 5.0, 6.0));
  m.add_claim(claim(1, 0, "blue"));  // right
  m.add_truth(seen(1, 5.0, 6.0));
  m.add_claim(claim(1, 1, "green"));  // wrong
  m.add_truth(seen(2, 5.0, 5.1));
  m.add_claim(claim(1, 2, "green"));  // a near-tie: right, but not strictly
  m.add_truth(seen(3, INFINITY, 6.0));
  m.add_claim(claim(1, 3, "blue"));  // claims one it does not see, while it sees another: wrong
  m.add_truth(seen(4, 5.0, 6.0));
  m.add_claim(claim(1, 4, ""));  // no target: not judged
  m.add_truth(seen(5, INFINITY, INFINITY));
  m.add_claim(claim(1, 5, "blue"));  // sees nothing: not judged
  // a claim that comes before its truth frame is judged when the frame arrives
  ClaimSample early = claim(1, 6, "blue");
  early.sightings = {{"blue", 40, 60, 4.8}, {"green", 10, 0, 6.2}};
  m.add_claim(early);
  m.add_truth(seen(6, 5.0, 6.0));
  // a claim for a frame the monitor never got
  m.add_truth(seen(8, 5.0, 6.0));
  m.add_claim(claim(1, 7, "blue"));

  const RunSummary s = m.summary();
  const SelectionCounts& c = s.robots.at(1).selection;
  CHECK(c.compared == 5);
  CHECK(c.agreeing == 3);
  CHECK(c.strict_agreeing == 2);
  CHECK(c.contested == 4);
  CHECK(c.contested_agreeing == 3);
  CHECK(c.unmatched == 1);
  CHECK(c.fraction() == Approx(0.6));
  CHECK(s.selection.fraction() == Approx(0.6));
  REQUIRE(s.robots.at(1).first_choice);
  CHECK(s.robots.at(1).first_choice->target == "blue");
  CHECK(s.robots.at(1).first_choice->agrees);
  REQUIRE(s.robots.at(1).last_choice);
  const ChoiceSnapshot& last = *s.robots.at(1).last_choice;
  CHECK(last.frame == 6);
  CHECK(last.true_distance_m.at("green") == Approx(6.0));
  CHECK(last.measured_distance_m.at("blue") == Approx(4.8));
  CHECK(s.frames_missed == 1);
}

TEST_CASE("follow distance is the true distance to the claimed target while pursuing", "[monitor][follow]") {
  RunMetrics m(arena_scenario());
  const double d[] = {2.0, 1.8, 1.6, 1.0};
  for (std::uint64_t k = 0; k < 4; ++k) {
    TruthFrame t = frame(k);
    t.bodies = {robot(1, 5, 5), intruder("blue", 5 + d[k], 5)};
    m.add_truth(t);
    ClaimSample c = claim(1, k, "blue", k == 3 ? "search" : "pursue");  // searching is not following
    c.target_distance_m = d[k] - 0.2;
    m.add_claim(c);
  }
  const FollowStats f = m.summary().robots.at(1).follow;
  CHECK(f.samples == 3);
  CHECK(f.mean_centre_m == Approx(1.8));
  CHECK(f.min_centre_m == Approx(1.6));
  CHECK(f.max_centre_m == Approx(2.0));
  // camera 0.05 m ahead of the origin, the intruder's back face 0.225 m behind its centre
  CHECK(f.mean_gap_m == Approx(1.8 - 0.05 - 0.225));
  CHECK(f.mean_abs_estimate_error_m == Approx(0.05 + 0.225 - 0.2));
  CHECK(f.samples_by_target.at("blue") == 3);
  CHECK(m.robot_series().at(1).follow.size() == 4);
}

TEST_CASE("Table 4: rows from when the intruder starts moving", "[monitor][follow]") {
  RunMetrics m(arena_scenario());
  // blue still for 1 s, then 0.1 m/s east for 9 s; robot 1 follows 1.8 m behind from 1 s on
  for (std::uint64_t k = 0; k <= 156; ++k) {
    TruthFrame t = frame(k);
    const double moving = std::max(t.t_s - 1.0, 0.0);
    const bool started = t.t_s > 1.0;
    t.bodies = {robot(1, 5 + 0.1 * moving - 1.8, 5), intruder("blue", 5 + 0.1 * moving, 5, started ? 0.1 : 0.0)};
    m.add_truth(t);
    if (t.t_s >= 1.0) m.add_claim(claim(1, k, "blue"));
  }
  const RunSummary s = m.summary();
  REQUIRE(s.follow_tables.size() == 1);
  const FollowTable& tab = s.follow_tables.front();
  CHECK(tab.intruder == "blue");
  CHECK(tab.start_s == Approx(1.024));  // first frame after 1 s
  REQUIRE(tab.rows.size() == 3);        // 1, 5, 9 s (the run ends at 9.98 s)
  CHECK(tab.rows[0].moved_m == Approx(0.0));
  CHECK(tab.rows[1].moved_m == Approx(0.4).margin(0.01));
  CHECK(tab.rows[2].moved_m == Approx(0.8).margin(0.01));
  CHECK(tab.rows[1].centre_m.at(1) == Approx(1.8));
  CHECK(tab.robots == std::vector<std::uint32_t>{1});
  CHECK(*s.intruders.at("blue").moving_since_s == Approx(1.024));
}

TEST_CASE("latency percentiles take one sample per answered frame", "[monitor][latency]") {
  RunMetrics m(arena_scenario());
  const double latency[] = {1.0, 1.0, 2.0, 3.0, 4.0};
  const std::uint64_t answered[] = {0, 0, 1, 2, 3};  // frame 0 reported twice: one sample
  for (std::uint64_t k = 0; k < 5; ++k) {
    TruthFrame t = frame(k);
    RobotSample r = online(1);
    r.frames_published = k + 1;
    r.frames_answered = answered[k] + 1;
    r.last_answered_frame = answered[k];
    r.last_latency_ms = latency[k];
    RobotSample quiet = online(2);
    quiet.frames_published = k + 1;  // never answers: no latency samples
    t.robots = {r, quiet};
    m.add_truth(t);
  }
  const RunSummary s = m.summary();
  CHECK(s.latency.samples == 4);
  CHECK(s.latency.p50_ms == Approx(2.5));
  CHECK(s.latency.p99_ms == Approx(3.97));
  CHECK(s.latency.max_ms == Approx(4.0));
  CHECK(s.robots.at(1).process.frames_dropped == 1);
  CHECK(s.robots.at(2).process.frames_dropped == 5);
  CHECK(s.robots.at(2).latency.samples == 0);
  CHECK(std::isnan(s.robots.at(2).latency.p50_ms));
  CHECK(s.rtf == Approx(1.0));
}

TEST_CASE("an intruder the scenario does not name is counted from when it appears", "[monitor][coverage]") {
  RunMetrics m(arena_scenario());
  for (std::uint64_t k = 0; k < 4; ++k) {
    TruthFrame t = frame(k);
    if (k >= 2) {
      t.bodies = {intruder("red", 3, 3)};
      t.views = {{1, "red", 20, 4.0}};
    }
    m.add_truth(t);
  }
  const RunSummary s = m.summary();
  CHECK(s.intruders.at("red").seen_fraction == Approx(0.5));
  CHECK(m.coverage_series().seen.at("red").size() == 4);
  CHECK(s.coverage_mean == Approx(0.5 / 3));
}

TEST_CASE("duplicate and out-of-order truth frames are ignored", "[monitor]") {
  RunMetrics m(arena_scenario());
  m.add_truth(frame(3));
  m.add_truth(frame(3));
  m.add_truth(frame(2));
  m.add_truth(frame(4));
  CHECK(m.frames() == 2);
  CHECK(m.summary().frames_missed == 0);
}

TEST_CASE("events are counted by kind", "[monitor]") {
  RunMetrics m(arena_scenario());
  m.add_event({0, 0.0, 0, "spawned", 1, "robot_1", ""});
  m.add_event({1, 0.1, 1, "spawned", 2, "robot_2", ""});
  m.add_event({2, 9.0, 140, "sim_stopping", 0, "", "duration"});
  const RunSummary s = m.summary();
  CHECK(s.event_counts.at("spawned") == 2);
  CHECK(s.event_counts.at("sim_stopping") == 1);
  CHECK(m.events().size() == 3);
}
