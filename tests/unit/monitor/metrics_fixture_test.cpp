// one rich synthetic run through every metric (collisions, clearance, centring, latency, selection,
// follow, coverage, stuck, claims, events): its metrics.json is checked here, and the hidden case
// writes it to $PICKET_METRICS_DUMP so two builds can be compared key by key (a refactor must not move
// a number it does not explain)
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "monitor_test_support.hpp"
#include "picket/monitor/report.hpp"
#include "picket/monitor/run_metrics.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;

namespace {

double bearing_to(const BodySample& r, const BodySample& b) {
  const double cx = r.x_m + 0.05 * std::cos(r.yaw_rad);
  const double cy = r.y_m + 0.05 * std::sin(r.yaw_rad);
  return std::remainder(std::atan2(b.y_m - cy, b.x_m - cx) - r.yaw_rad, 2.0 * M_PI);
}

double depth_to(const BodySample& r, const BodySample& b) {
  const double cx = r.x_m + 0.05 * std::cos(r.yaw_rad);
  const double cy = r.y_m + 0.05 * std::sin(r.yaw_rad);
  return std::hypot(b.x_m - cx, b.y_m - cy) - 0.2;
}

// three robots, two blue intruders and a green one in a 20 x 10 arena with two crates making a passage
RunMetrics fixture_run() {
  auto sc = arena_scenario();
  picket::scenario::Intruder second = sc.intruders[0];
  second.name = "blue_2";
  sc.intruders.push_back(second);
  sc.obstacles = {box("crate_n", 6, 7, 2, 2), box("crate_s", 6, 3, 2, 2)};
  RunMetrics m(sc);
  m.begin_segment(TruthSegment{});
  for (std::uint64_t k = 0; k < 400; ++k) {
    TruthFrame t = frame(k);
    const double tt = t.t_s;
    // robot 1 drives east through the passage between the crates, then follows blue_2
    BodySample r1 = robot(1, std::min(2.0 + 0.3 * tt, 12.0), 5.0, 0.0);
    // robot 2 is wedged against the north wall for the whole run
    BodySample r2 = robot(2, 15.0, 9.5, M_PI / 2);
    // robot 3 circles slowly and follows green
    BodySample r3 = robot(3, 14.0 + 2.0 * std::cos(0.1 * tt), 4.0 + 2.0 * std::sin(0.1 * tt), 0.1 * tt + M_PI / 2);
    BodySample b1 = intruder("blue", 16.0, 7.0);
    BodySample b2 = intruder("blue_2", 13.0 + 0.2 * tt * (k > 100 ? 1.0 : 0.0), 3.0, k > 100 ? 0.2 : 0.0, 0.0);
    b2.x_m = std::min(b2.x_m, 18.0);
    BodySample g = intruder("green", 11.0, 1.5);
    t.bodies = {r1, r2, r3, b1, b2, g};
    for (std::uint32_t id : {1u, 2u, 3u}) {
      RobotSample rs = online(id, !(id == 3 && k >= 300 && k < 320));
      rs.frames_published = k + 1;
      rs.frames_answered = k + (id == 2 ? 0 : 1);
      rs.last_answered_frame = k;
      rs.last_latency_ms = 2.0 + static_cast<double>((k * id) % 7);
      rs.watchdog_stopped = id == 3 && k >= 300 && k < 320;
      t.robots.push_back(rs);
    }
    if (k >= 20) t.contacts.push_back({"robot_2", "wall_north"});
    if (k >= 50 && k < 60) t.contacts.push_back({"robot_1", "crate_s"});
    if (k == 200 || k == 201) t.contacts.push_back({"robot_3", "blue_2"});
    // truth views: who sees what
    if (k >= 40) t.views.push_back({1, "blue_2", 40, std::hypot(b2.x_m - r1.x_m, b2.y_m - r1.y_m)});
    if (k >= 40 && k < 250) t.views.push_back({1, "blue", 25, std::hypot(b1.x_m - r1.x_m, b1.y_m - r1.y_m)});
    t.views.push_back({3, "green", k % 3 == 0 ? 4u : 30u, std::hypot(g.x_m - r3.x_m, g.y_m - r3.y_m)});
    m.add_truth(t);

    // claims: robot 1 follows blue_2 after frame 40 (sighting both blues), robot 3 follows green,
    // robot 2 searches; robot 1's claim arrives three frames late, robot 3's is early by one
    auto make = [&](std::uint32_t id, std::uint64_t f, std::uint64_t seq) {
      ClaimSample c = claim(id, f, "", "search");
      c.seq = seq;
      c.decision_us = 100.0 + static_cast<double>(f % 11);
      return c;
    };
    if (k >= 3) {
      const std::uint64_t f = k - 3;
      ClaimSample c = make(1, f, f);
      if (f >= 40) {
        c.mode = f % 50 < 40 ? "pursue" : "stop";
        c.target = "blue";
        c.target_bearing_rad = bearing_to(r1, b2);
        c.target_distance_m = depth_to(r1, b2);
        c.sightings = {sighting("blue", depth_to(r1, b2), bearing_to(r1, b2))};
        if (f < 250) c.sightings.push_back(sighting("blue", depth_to(r1, b1), bearing_to(r1, b1)));
      } else {
        c.mode = "navigate";
      }
      if (f % 97 != 5) m.add_claim(c);  // a few never arrive: published counts them, received not
    }
    if (k % 2 == 0) {
      ClaimSample c = make(2, k, k / 2);
      m.add_claim(c);
    }
    {
      ClaimSample c = make(3, k + 1, k);
      c.frame = k;  // decided on this frame (arrives with it)
      if (k % 3 != 0) {
        c.mode = "pursue";
        c.target = "green";
        c.target_bearing_rad = bearing_to(r3, g);
        c.target_distance_m = depth_to(r3, g);
        c.sightings = {sighting("green", depth_to(r3, g), bearing_to(r3, g))};
      }
      m.add_claim(c);
    }
    if (k == 100) m.add_event({1, tt, k, "collision", 1, "robot_1 crate_s", "bump"});
    if (k == 399) m.add_event({2, tt, k, "sim_stopping", 0, "", "end"});
  }
  return m;
}

}  // namespace

TEST_CASE("the fixture run's metrics.json holds every metric", "[monitor][fixture]") {
  const RunMetrics m = fixture_run();
  const nlohmann::json j = metrics_json(m.summary(), m, false);
  for (const char* key : {"collisions", "coverage", "centering", "min_clearance_m", "latency_ms", "decision_us",
                          "selection_agreement", "follow", "follow_tables", "robots", "claims", "stuck",
                          "first_detection_s", "first_followed_s", "intruders", "events"}) {
    CHECK(j.contains(key));
  }
  CHECK(j["collisions"]["total"] == 3);
  CHECK(j["collisions"]["robot_wall"] == 1);
  CHECK(j["stuck"]["wedged_robots"].get<int>() >= 1);
  CHECK(j["centering"]["1"]["samples"].get<int>() > 0);
  CHECK(j["selection_agreement"]["robots"]["1"]["compared"].get<int>() > 0);
  // by body: robot 1 follows blue_2, never the body named "blue"
  CHECK(j["follow"]["1"]["by_target"].contains("blue_2"));
  CHECK_FALSE(j["follow"]["1"]["by_target"].contains("blue"));
  CHECK(j["coverage"]["per_intruder"]["blue_2"]["followed"].get<double>() > 0.5);
  CHECK(j["coverage"]["per_intruder"]["blue"]["followed"].get<double>() == 0.0);
  // no credit by colour name anywhere: the old name-based "followed" is gone, first followed is by body
  CHECK_FALSE(j["coverage"].contains("followed"));
  CHECK(j["first_followed_s"].contains("blue_2"));
  CHECK_FALSE(j["first_followed_s"].contains("blue"));
  CHECK(j["intruders"]["blue"]["followed_frames"] == 0);
  // in view keeps its old names (truth pixels), the same number as coverage.means.in_view
  CHECK(j["coverage"]["mean"].get<double>() == Approx(j["coverage"]["means"]["in_view"].get<double>()));
}

TEST_CASE("dump the fixture run's metrics.json", "[.dump]") {
  const char* path = std::getenv("PICKET_METRICS_DUMP");
  REQUIRE(path != nullptr);
  const RunMetrics m = fixture_run();
  std::ofstream(path) << metrics_json(m.summary(), m, false).dump(1) << "\n";
  std::ofstream(std::string(path) + ".timeseries") << timeseries_json(m).dump(1) << "\n";
}
