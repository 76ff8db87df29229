// the per-metric accumulators: claim counts, coverage by body, attribution, contact time, stuck robots,
// and who may speak for a robot
#include <catch2/catch.hpp>
#include <cmath>

#include "monitor_test_support.hpp"
#include "picket/common/claim_ownership.hpp"
#include "picket/monitor/run_metrics.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;
using picket::common::ClaimOwnership;
using picket::common::ParticipantKey;

namespace {

// two intruders painted the same blue ("blue" and "blue_2") and a green one
picket::scenario::Scenario two_blue_scenario() {
  auto s = arena_scenario();
  picket::scenario::Intruder second = s.intruders[0];
  second.name = "blue_2";
  s.intruders.push_back(second);
  return s;
}

}  // namespace

TEST_CASE("claims published are counted from sequence numbers, per session", "[monitor][claims]") {
  RunMetrics m(arena_scenario());
  for (std::uint64_t seq : {0, 1, 2, 5, 6}) {  // 3 and 4 never arrived
    ClaimSample c = claim(1, seq, "");
    c.seq = seq;
    m.add_claim(c);
  }
  ClaimSample restarted = claim(1, 10, "");
  restarted.session = 999;  // a new process: its own numbering from 0
  restarted.seq = 0;
  m.add_claim(restarted);
  ClaimSample other = claim(2, 0, "");
  m.add_claim(other);
  const auto per = m.claim_counts().per_robot();
  CHECK(per.at(1).published == 8);
  CHECK(per.at(1).received == 6);
  CHECK(per.at(1).missed() == 2);
  CHECK(per.at(2).missed() == 0);
  CHECK(m.claim_counts().total().published == 9);
  m.add_refused_claim(77, "not_owner");
  m.add_refused_claim(1, "too_many_sightings");
  m.add_refused_claim(1, "not_owner");
  CHECK(m.claim_counts().refused_total() == 3);
  CHECK(m.claim_counts().refused_by_reason().at("not_owner") == 2);
  CHECK(m.claim_counts().refused_by_robot().at(1) == 2);
  nlohmann::json j;
  m.claim_counts().to_json(j);
  CHECK(j["claims"]["missed"] == 2);
  CHECK(j["claims"]["robots"]["1"]["published"] == 8);
  CHECK(j["claims"]["refused"]["by_reason"]["not_owner"] == 2);
}

TEST_CASE("two intruders of one colour are credited to the body the sighting points at", "[monitor][attribution]") {
  const auto sc = two_blue_scenario();
  const IntruderClasses classes(sc);
  CHECK(classes.bodies_of("blue") == std::vector<std::string>{"blue", "blue_2"});
  TruthFrame t = frame(1);
  t.bodies = {robot(1, 5.0, 5.0, 0.0), intruder("blue", 9.0, 7.0), intruder("blue_2", 9.0, 3.0),
              intruder("green", 12.0, 5.0)};
  // blue_2 is to the right (negative bearing), blue to the left
  const double to_blue_2 = std::atan2(3.0 - 5.0, 9.0 - 5.05);
  const double to_blue = std::atan2(7.0 - 5.0, 9.0 - 5.05);
  const double d2 = std::hypot(9.0 - 5.05, 2.0) - 0.2;
  CHECK(attribute_sighting(classes, t, 1, 0.05, "blue", to_blue_2, d2) == std::optional<std::string>("blue_2"));
  CHECK(attribute_sighting(classes, t, 1, 0.05, "blue", to_blue, d2) == std::optional<std::string>("blue"));
  // a blue sighting where no blue body is (straight ahead, at green's place) matches nothing
  CHECK_FALSE(attribute_sighting(classes, t, 1, 0.05, "blue", 0.0, 6.5).has_value());
  // the same bearing with a depth that does not fit is refused by the gate
  CHECK_FALSE(attribute_sighting(classes, t, 1, 0.05, "blue", to_blue_2, 12.0).has_value());

  // over a run: robot 1 follows blue_2 only; coverage and follow distance go to blue_2, not "blue"
  RunMetrics m(sc);
  for (std::uint64_t k = 0; k < 50; ++k) {
    TruthFrame f = frame(k);
    f.bodies = t.bodies;
    f.robots = {online(1)};
    f.views = {{1, "blue", 30, std::hypot(3.95, 2.0)}, {1, "blue_2", 30, std::hypot(3.95, 2.0) + 0.01}};
    m.add_truth(f);
    ClaimSample c = claim(1, k, "blue");
    c.seq = k;
    c.target_bearing_rad = to_blue_2;
    c.target_distance_m = d2;
    c.sightings = {sighting("blue", d2, to_blue_2), sighting("blue", d2, to_blue)};
    m.add_claim(c);
  }
  const CoverageSummary cov = m.coverage().summary();
  CHECK(cov.intruders.at("blue_2").followed_frames == 50);
  CHECK(cov.intruders.at("blue").followed_frames == 0);
  CHECK(cov.intruders.at("blue").detected_frames == 50);
  CHECK(cov.intruders.at("green").detected_frames == 0);
  const RunSummary s = m.summary();
  CHECK(s.robots.at(1).follow.samples_by_target.at("blue_2") == 50);
  CHECK_FALSE(s.robots.at(1).follow.samples_by_target.contains("blue"));
  // both were in view and detected; blue_2 is within the tie of the nearest: agreement holds
  CHECK(s.robots.at(1).selection.compared == 50);
  CHECK(s.robots.at(1).selection.agreeing == 50);
}

TEST_CASE("detected needs a robot's sighting; in view is truth pixels only", "[monitor][coverage]") {
  RunMetrics m(arena_scenario());
  for (std::uint64_t k = 0; k < 100; ++k) {
    TruthFrame f = frame(k);
    f.bodies = {robot(1, 5.0, 5.0), intruder("blue", 8.0, 5.0), intruder("green", 15.0, 2.0)};
    f.robots = {online(1)};
    f.views = {{1, "blue", 50, 2.95}};  // the renderer draws blue: in view every frame
    m.add_truth(f);
    // in the dark the robot sees nothing: claims without sightings
    ClaimSample c = claim(1, k, "", "search");
    c.seq = k;
    m.add_claim(c);
  }
  const CoverageSummary cov = m.coverage().summary();
  CHECK(cov.frames == 100);
  CHECK(cov.fraction(cov.intruders.at("blue").in_view_frames) == Approx(1.0));
  CHECK(cov.intruders.at("blue").detected_frames == 0);
  CHECK(cov.mean_detected() == Approx(0.0));
  CHECK(cov.all_followed() == Approx(0.0));
  CHECK_FALSE(cov.intruders.at("blue").first_detected_s.has_value());
  nlohmann::json j;
  m.coverage().to_json(j);
  CHECK(j["coverage"]["per_intruder"]["blue"]["in_view"].get<double>() == Approx(1.0));
  CHECK(j["coverage"]["per_intruder"]["blue"]["detected"].get<double>() == Approx(0.0));
  CHECK(j["first_detection_s"].empty());
}

TEST_CASE("all_followed counts frames with every intruder followed at once", "[monitor][coverage]") {
  RunMetrics m(arena_scenario());
  for (std::uint64_t k = 0; k < 100; ++k) {
    TruthFrame f = frame(k);
    f.bodies = {robot(1, 5.0, 5.0), robot(2, 12.0, 5.0), intruder("blue", 8.0, 5.0), intruder("green", 15.0, 5.0)};
    f.robots = {online(1), online(2)};
    m.add_truth(f);
    ClaimSample c1 = claim(1, k, "blue");
    c1.target_bearing_rad = 0.0;
    c1.target_distance_m = 2.75;
    c1.sightings = {sighting("blue", 2.75, 0.0)};
    m.add_claim(c1);
    if (k >= 50) {  // robot 2 joins in on green halfway
      ClaimSample c2 = claim(2, k, "green");
      c2.target_bearing_rad = 0.0;
      c2.target_distance_m = 2.75;
      c2.sightings = {sighting("green", 2.75, 0.0)};
      m.add_claim(c2);
    }
  }
  const CoverageSummary cov = m.coverage().summary();
  CHECK(cov.intruders.at("blue").followed_frames == 100);
  CHECK(cov.intruders.at("green").followed_frames == 50);
  CHECK(cov.all_followed() == Approx(0.5));
  CHECK(cov.intruders.at("green").first_detected_s.value() == Approx(0.064 * 50));
}

TEST_CASE("claims that arrive long after their frames' truth still count for those frames", "[monitor][coverage]") {
  // a live monitor can hear a robot's first claims after the truth of 60 frames (its presence and claims
  // writer matched late): the frames wait for them instead of settling as "not detected" after 32
  RunMetrics m(arena_scenario());
  auto truth = [&m](std::uint64_t k) {
    TruthFrame f = frame(k);
    f.bodies = {robot(1, 5.0, 5.0), intruder("blue", 8.0, 5.0), intruder("green", 15.0, 2.0)};
    f.robots = {online(1)};
    m.add_truth(f);
  };
  auto claim_of = [&m](std::uint64_t k) {
    ClaimSample c = claim(1, k, "blue");
    c.seq = k;
    c.target_bearing_rad = 0.0;
    c.target_distance_m = 2.75;
    c.sightings = {sighting("blue", 2.75, 0.0)};
    m.add_claim(c);
  };
  for (std::uint64_t k = 0; k < 60; ++k) truth(k);
  for (std::uint64_t k = 0; k < 60; ++k) claim_of(k);
  for (std::uint64_t k = 60; k < 200; ++k) {
    truth(k);
    claim_of(k);
  }
  const CoverageSummary cov = m.coverage().summary();
  CHECK(cov.frames == 200);
  CHECK(cov.intruders.at("blue").detected_frames == 200);
  CHECK(cov.intruders.at("blue").followed_frames == 200);
  CHECK(cov.intruders.at("blue").first_detected_s.value() == Approx(0.0));
  // the settled series too: its first point is frame 0, detected
  REQUIRE_FALSE(m.coverage().series().empty());
  CHECK(m.coverage().series().front()[1] == Approx(0.5));  // mean over blue (detected) and green (never)
}

TEST_CASE("a robot pushing a wall for 20 s is wedged; one holding a standoff is not", "[monitor][stuck]") {
  RunMetrics m(arena_scenario());
  const std::uint64_t frames = 470;  // 30 s at 64 ms
  for (std::uint64_t k = 0; k < frames; ++k) {
    TruthFrame f = frame(k);
    const double t = f.t_s;
    // robot 1 drives for 10 s, then is stuck against the west wall (sub-cm jitter) for 20 s
    const double x1 = t < 10.0 ? 5.0 - 0.4 * t : 1.0 + 0.005 * std::sin(t);
    // robot 2 holds its standoff from blue the whole run; robot 3 keeps moving
    f.bodies = {robot(1, x1, 5.0), robot(2, 10.0, 5.0), robot(3, 3.0 + 0.1 * t, 8.0), intruder("blue", 12.0, 5.0)};
    f.robots = {online(1), online(2), online(3)};
    if (t >= 10.0) f.contacts = {{"robot_1", "wall_west"}};
    m.add_truth(f);
    m.add_claim(claim(2, k, "blue", "stop"));
    m.add_claim(claim(1, k, "", "navigate"));
  }
  const auto& robots = m.stuck().robots();
  // from when its 10 s window first stays within 0.3 m (it is within 0.3 m of the wall from 9.25 s)
  // to the end at 29.95 s
  CHECK(robots.at(1).wedged_s == Approx(29.95 - 9.25).margin(0.1));
  CHECK(robots.at(1).episodes == 1);
  CHECK(robots.at(2).wedged_s == 0.0);
  CHECK(robots.at(3).wedged_s == 0.0);
  CHECK(m.stuck().wedged_robots() == 1);
  const double wall_s = m.stuck().contact_s()[static_cast<std::size_t>(CollisionType::kRobotWall)];
  CHECK(wall_s == Approx(20.0).margin(0.15));
  // one episode, however long
  CHECK(m.summary().collisions.count(CollisionType::kRobotWall) == 1);
  nlohmann::json j;
  m.stuck().to_json(j);
  CHECK(j["stuck"]["wedged_robots"] == 1);
  CHECK(j["collisions"]["contact_s"]["robot_wall"].get<double>() == Approx(wall_s));
}

TEST_CASE("a robot's claims are credited only from the participant owning its presence", "[monitor][claims]") {
  ClaimOwnership own;
  const ParticipantKey robot{1, 2, 3};
  const ParticipantKey intruder{9, 9, 9};
  CHECK(own.judge(1, robot) == ClaimOwnership::Verdict::kNoPresence);
  CHECK(own.add_presence(1, robot, false));
  CHECK(own.judge(1, robot) == ClaimOwnership::Verdict::kCredit);
  CHECK(own.judge(1, intruder) == ClaimOwnership::Verdict::kNotOwner);
  // a second presence for the live id is refused, whatever it says
  CHECK_FALSE(own.add_presence(1, intruder, true));
  CHECK(own.judge(1, intruder) == ClaimOwnership::Verdict::kNotOwner);
  // once the owner is gone, a new process takes the id over
  CHECK(own.add_presence(1, intruder, false));
  CHECK(own.judge(1, intruder) == ClaimOwnership::Verdict::kCredit);
  CHECK(own.judge(1, robot) == ClaimOwnership::Verdict::kNotOwner);
  CHECK(verdict_reason(ClaimOwnership::Verdict::kNotOwner) == "not_owner");
}
