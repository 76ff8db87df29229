// what robots refused themselves (frames, events, teammates' claims not from their owner), carried in
// their claims' RobotRefusals field: the monitor keeps each session's newest count and sums sessions per
// robot, into metrics.json (claims.refused_by_robots), status.json (robots.N.refused) and the report;
// and the ownership rule both the monitor and the robots apply (services/common)
#include <catch2/catch.hpp>

#include "picket/common/claim_ownership.hpp"
#include "picket/monitor/claim_count_metric.hpp"
#include "picket/monitor/report.hpp"
#include "picket/monitor/run_metrics.hpp"
#include "picket/monitor/status_json.hpp"

using namespace picket::monitor;
using picket::common::ClaimOwnership;
using picket::common::ParticipantKey;

namespace {

ClaimSample claim(std::uint32_t id, std::uint64_t session, std::uint64_t seq, std::uint64_t not_owner,
                  std::uint64_t not_the_sim = 0) {
  ClaimSample c;
  c.robot_id = id;
  c.session = session;
  c.seq = seq;
  c.frame = seq + 1;
  c.t_s = 0.05 * static_cast<double>(seq + 1);
  c.mode = "navigate";
  c.robot_refused = {{"claims_not_owner", not_owner}, {"frames_not_the_sim", not_the_sim}, {"events_foreign", 0}};
  return c;
}

picket::scenario::Scenario arena() {
  picket::scenario::Scenario s;
  s.name = "unit";
  s.arena.size_x_m = 20.0;
  s.arena.size_y_m = 10.0;
  s.arena.wall_thickness_m = 0.2;
  return s;
}

}  // namespace

TEST_CASE("the robots' own refusal counts: each session's newest, summed per robot, zeros left out",
          "[security][monitor][claims]") {
  ClaimCountMetric m;
  m.add_claim(claim(1, 10, 0, 3));
  m.add_claim(claim(1, 10, 2, 9, 4));
  m.add_claim(claim(1, 10, 1, 5));  // late (out of order): the count only grows within a session
  m.add_claim(claim(1, 11, 0, 2));  // a restarted robot 1: its new session counts from zero again
  m.add_claim(claim(2, 20, 0, 0));  // robot 2 refused nothing
  const auto by_robot = m.refused_by_robots();
  REQUIRE(by_robot.count(1) == 1);
  CHECK(by_robot.at(1).at("claims_not_owner") == 11);
  CHECK(by_robot.at(1).at("frames_not_the_sim") == 4);
  CHECK(by_robot.at(1).count("events_foreign") == 0);
  CHECK(by_robot.count(2) == 0);
  CHECK(m.refused_by_robots_total() == 15);
  nlohmann::json j;
  m.to_json(j);
  CHECK(j["claims"]["refused_by_robots"]["total"] == 15);
  CHECK(j["claims"]["refused_by_robots"]["by_reason"]["claims_not_owner"] == 11);
  CHECK(j["claims"]["refused_by_robots"]["by_robot"]["1"]["frames_not_the_sim"] == 4);
  // the monitor's own refusals are another count
  CHECK(m.refused_total() == 0);
}

TEST_CASE("the robots' refusals reach status.json and the report, only when there are any",
          "[security][monitor][claims]") {
  RunMetrics quiet(arena());
  quiet.add_claim(claim(1, 10, 0, 0));
  CHECK(status_json(quiet, {}, 0.0, false)["refused_by_robots"] == 0);
  CHECK_FALSE(status_json(quiet, {}, 0.0, false)["robots"]["1"].contains("refused"));
  const std::string quiet_report = report_markdown(quiet.summary(), quiet, ReportContext{});
  CHECK(quiet_report.find("refused by robots") == std::string::npos);

  RunMetrics m(arena());
  m.add_claim(claim(1, 10, 0, 7));
  const nlohmann::json s = status_json(m, {}, 0.0, false);
  CHECK(s["refused_by_robots"] == 7);
  CHECK(s["robots"]["1"]["refused"]["claims_not_owner"] == 7);
  const std::string report = report_markdown(m.summary(), m, ReportContext{});
  CHECK(report.find("| **refused by robots** | **7 samples") != std::string::npos);
  CHECK(report.find("| 1 | claims_not_owner | 7 |") != std::string::npos);
}

TEST_CASE("claim ownership remembers the owner's presence writer, and moves with it", "[security][claims]") {
  ClaimOwnership own;
  const ParticipantKey robot{1, 2, 3};
  const ParticipantKey other{7, 7, 7};
  CHECK_FALSE(own.owner_writer(2).has_value());
  CHECK(own.add_presence(2, robot, false, 41));
  CHECK(own.owner_writer(2) == 41U);
  CHECK_FALSE(own.add_presence(2, other, true, 99));  // a second presence of a live id: refused, writer kept
  CHECK(own.owner_writer(2) == 41U);
  CHECK(own.judge(2, other) == ClaimOwnership::Verdict::kNotOwner);
  CHECK(own.add_presence(2, other, false, 99));  // the owner's writer gone: taken over
  CHECK(own.owner_writer(2) == 99U);
  CHECK(own.judge(2, other) == ClaimOwnership::Verdict::kCredit);
}
