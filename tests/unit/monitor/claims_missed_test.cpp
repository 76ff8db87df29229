// Claims really missed: a robot whose claim numbers skip, and one whose first claims were published before
// the monitor listened. The report's first table says so in bold, with the numbers metrics.json has; a run
// that missed nothing has no such line. And every matched claim is attributed once for all metrics.
#include <catch2/catch.hpp>

#include <string>

#include "monitor_test_support.hpp"
#include "picket/monitor/report.hpp"

using namespace picket::monitor;
using namespace picket::monitor::test;

namespace {

// the report's first table: from its header to the first blank line
std::string first_table(const std::string& report) {
  const auto start = report.find("| | |\n|---|---|\n");
  if (start == std::string::npos) return "";
  const auto end = report.find("\n\n", start);
  return report.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// 50 frames; robot 1 claims every frame (seq 0..49), robot 2 loses claims 4, 14, .., 44 (5 lost),
// robot 3's first 7 claims went out before the monitor listened (it hears seq 7..49)
RunMetrics run_with_missed_claims(bool lose) {
  RunMetrics m(arena_scenario());
  for (std::uint64_t k = 0; k < 50; ++k) {
    TruthFrame t = frame(k);
    t.bodies = {robot(1, 3, 3), robot(2, 3, 6), robot(3, 6, 3), intruder("blue", 9, 3), intruder("green", 18, 8)};
    t.views = {{1, "blue", 300, 5.8}};
    t.robots = {online(1), online(2), online(3)};
    m.add_truth(t);
    for (const std::uint32_t id : {1U, 2U, 3U}) {
      if (lose && id == 2 && k % 10 == 4) continue;  // not the last: a lost last claim is unknowable
      if (lose && id == 3 && k < 7) continue;
      ClaimSample c = claim(id, k, id == 1 ? "blue" : "");
      c.seq = k;
      if (id == 1) {
        c.target_bearing_rad = 0.0;
        c.target_distance_m = 5.75;
        c.sightings = {{"blue", 200, 100, 5.75}};
        c.sightings.back().bearing_rad = 0.0;
      }
      m.add_claim(c);
    }
  }
  return m;
}

}  // namespace

TEST_CASE("missed claims put a bold line in the report's first table and are counted in metrics.json",
          "[monitor][claims][report]") {
  const RunMetrics m = run_with_missed_claims(true);
  const RunSummary s = m.summary();
  const nlohmann::json j = metrics_json(s, m);
  const nlohmann::json& c = j["claims"];
  CHECK(c["published"] == 150);
  CHECK(c["received"] == 150 - 5 - 7);
  CHECK(c["missed"] == 12);
  CHECK(c["robots"]["1"]["missed"] == 0);
  CHECK(c["robots"]["2"]["missed"] == 5);
  CHECK(c["robots"]["2"]["published"] == 50);
  CHECK(c["robots"]["3"]["missed"] == 7);
  CHECK(c["robots"]["3"]["received"] == 43);

  ReportContext ctx;
  ctx.scenario_file = "unit.yaml";
  const std::string report = report_markdown(s, m, ctx);
  const std::string table = first_table(report);
  INFO(report);
  REQUIRE(!table.empty());
  CHECK(table.find("| **claims missed** | **12 of 150 published claims never reached the monitor") != std::string::npos);
  // the per-robot table marks the robots that lost some
  CHECK(report.find("| 2 | 50 | 45 | **5** |") != std::string::npos);
  CHECK(report.find("| 3 | 50 | 43 | **7** |") != std::string::npos);
  CHECK(report.find("| all | 150 | 138 | 12 |") != std::string::npos);
}

TEST_CASE("a run that missed no claim has no claims-missed line", "[monitor][claims][report]") {
  const RunMetrics m = run_with_missed_claims(false);
  const RunSummary s = m.summary();
  CHECK(metrics_json(s, m)["claims"]["missed"] == 0);
  ReportContext ctx;
  const std::string report = report_markdown(s, m, ctx);
  CHECK(!first_table(report).empty());
  CHECK(report.find("claims missed") == std::string::npos);
}

TEST_CASE("every matched claim is attributed once, for every metric", "[monitor][attribution]") {
  const RunMetrics m = run_with_missed_claims(false);
  // 150 claims, each matched to the truth of its frame: one attribution each, not one per metric
  CHECK(m.claims_attributed() == 150);
  const RunSummary s = m.summary();
  // and what the metrics made of it: robot 1's target credited to the body (selection, follow, coverage)
  CHECK(s.robots.at(1).selection.compared == 50);
  CHECK(s.robots.at(1).selection.unattributed == 0);
  CHECK(m.coverage().summary().intruders.at("blue").followed_frames > 0);
  CHECK(m.coverage().summary().intruders.at("blue").detected_frames > 0);
}

TEST_CASE("a claim handed over again (a rediscovered participant's history) is counted once", "[monitor][claims]") {
  RunMetrics m(arena_scenario());
  auto add = [&m](std::uint64_t seq) {
    ClaimSample c = claim(1, seq, "blue");
    c.seq = seq;
    c.target_bearing_rad = 0.0;
    c.target_distance_m = 5.75;
    c.sightings = {sighting("blue", 5.75, 0.0)};
    m.add_claim(c);
  };
  for (std::uint64_t k = 0; k < 50; ++k) {
    TruthFrame t = frame(k);
    t.bodies = {robot(1, 3, 3), intruder("blue", 9, 3), intruder("green", 18, 8)};
    t.views = {{1, "blue", 300, 5.8}};
    t.robots = {online(1)};
    m.add_truth(t);
  }
  for (std::uint64_t seq = 0; seq < 10; ++seq) add(seq);
  for (std::uint64_t seq = 3; seq < 8; ++seq) add(seq);  // the reader got the writer's history again
  add(12);                                                // 10 and 11 were lost
  add(0);
  add(12);
  const auto per = m.claim_counts().per_robot();
  CHECK(per.at(1).published == 13);
  CHECK(per.at(1).received == 11);
  CHECK(per.at(1).missed() == 2);
  CHECK(m.claim_counts().duplicates() == 7);
  nlohmann::json j;
  m.claim_counts().to_json(j);
  CHECK(j["claims"]["duplicates"] == 7);
  CHECK(j["claims"]["missed"] == 2);
  // and nowhere else twice: the claims per robot and per mode, the choices judged, the follow samples
  const RunSummary s = m.summary();
  CHECK(s.robots.at(1).claims == 11);
  CHECK(s.robots.at(1).modes.at("pursue") == 11);
  CHECK(s.robots.at(1).selection.compared == 11);
  CHECK(s.robots.at(1).selection.unmatched == 0);
  CHECK(s.robots.at(1).follow.samples == 11);
  CHECK(m.claims_attributed() == 11);
  const nlohmann::json all = metrics_json(s, m);
  CHECK(all["robots"]["1"]["claims"] == 11);
  CHECK(all["selection_agreement"]["compared"] == 11);
  CHECK(all["follow"]["1"]["samples"] == 11);
}

TEST_CASE("truth frames missed put a bold line in the report's first table", "[monitor][report]") {
  RunMetrics m(arena_scenario());
  for (const std::uint64_t k : {0, 1, 2, 5, 6}) {  // 3 and 4 never arrived
    TruthFrame t = frame(k);
    t.bodies = {robot(1, 3, 3)};
    m.add_truth(t);
  }
  const RunSummary s = m.summary();
  CHECK(metrics_json(s, m)["frames_missed"] == 2);
  const std::string table = first_table(report_markdown(s, m, ReportContext{}));
  CHECK(table.find("| **truth frames missed** | **2 of the simulator's frames never reached the monitor") !=
        std::string::npos);
}
