// what the server reports about a run: command-issue texts, health notes, progress deltas, periods
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "picket/sim/command_gate.hpp"
#include "picket/sim/pacing.hpp"
#include "picket/sim/run_report.hpp"
#include "picket/sim/spawn_planner.hpp"

using namespace picket::sim;

namespace {
CommandIssueLog::Report report_of(CommandIssue issue, std::uint64_t count,
                                  std::map<std::string, std::uint64_t> senders) {
  CommandIssueLog::Report r;
  r.robot_id = 2;
  r.issue = issue;
  r.count = count;
  r.senders = std::move(senders);
  return r;
}
}  // namespace

TEST_CASE("a first issue report quotes the command, a later one counts", "[server][report]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(issue_detail(report_of(CommandIssue::kNonFinite, 1, {{"a", 1}}), QuotedCommand{nan, 1.0, 7}, 5.24) ==
        "non-finite command (nan, 1) for frame 7 rejected; from a x1");
  CHECK(issue_detail(report_of(CommandIssue::kClamped, 1, {{"a", 1}}), QuotedCommand{9.0, -9.0, 3}, 5.24) ==
        "command (9, -9) clamped to +-5.24 rad/s; from a x1");
  CHECK(issue_detail(report_of(CommandIssue::kClamped, 4, {{"a", 4}}), std::nullopt, 5.24) ==
        "4 command(s) clamped (clamped); from a x4");
  CHECK(issue_detail(report_of(CommandIssue::kForeign, 3, {{"a", 1}, {"b", 2}}), QuotedCommand{1.0, 1.0, 0}, 5.24) ==
        "3 command(s) foreign (refused); from a x1, b x2");
}

TEST_CASE("issue totals count what sim/truth counts", "[server][report]") {
  CommandIssueLog log(1.0);
  log.count(1, CommandIssue::kNonFinite, "a", 0.0);
  log.count(1, CommandIssue::kForeign, "b", 0.0);
  log.count(1, CommandIssue::kWrongSession, "c", 0.0);
  log.count(1, CommandIssue::kNoOwner, "d", 0.0);
  log.count(2, CommandIssue::kClamped, "a", 0.0);
  const IssueTotals one = log.totals(1);
  CHECK(one.rejected == 1);
  CHECK(one.clamped == 0);
  CHECK(one.foreign == 2);
  CHECK(log.totals(2).clamped == 1);
  CHECK(log.totals(9).foreign == 0);
}

TEST_CASE("health notes come only when a counter grew since the last report", "[server][report]") {
  HealthLedger h;
  CHECK_FALSE(h.failed_writes("sim/truth", 0, "DDS_RETCODE_OK"));
  const auto first = h.failed_writes("sim/truth", 3, "DDS_RETCODE_TIMEOUT");
  REQUIRE(first);
  CHECK(*first == HealthNote{"writes:sim/truth", "3 write(s) failed on sim/truth (last DDS_RETCODE_TIMEOUT)"});
  CHECK_FALSE(h.failed_writes("sim/truth", 3, "DDS_RETCODE_TIMEOUT"));
  CHECK(h.failed_writes("sim/truth", 5, "x")->detail == "2 write(s) failed on sim/truth (last x)");
  CHECK(h.failed_writes("sim/events", 1, "x"));  // topics count apart

  CHECK_FALSE(h.dropped_contacts(0));
  CHECK(h.dropped_contacts(4)->detail == "4 contact record(s) dropped (nobody took them)");
  CHECK_FALSE(h.dropped_contacts(4));

  CHECK_FALSE(h.take_resyncs());
  h.on_resync(0.0);  // within the lag: not a resync
  CHECK_FALSE(h.take_resyncs());
  h.on_resync(0.5);
  h.on_resync(0.25);
  const auto r = h.take_resyncs();
  REQUIRE(r);
  CHECK(r->subject == "realtime");
  CHECK(r->detail == "behind realtime 2 time(s), 0.750000 s not caught up (resumed from now)");
  CHECK_FALSE(h.take_resyncs());

  CHECK_FALSE(HealthLedger::ode_messages({}));
  CHECK(*HealthLedger::ode_messages({"m1", "m2"}) == HealthNote{"ode", "2 ODE message(s); last: m2"});
}

TEST_CASE("progress counts the frames since the previous line", "[server][report]") {
  ProgressMeter m;
  CHECK(m.since_last({10, 8}) == FrameCounts{10, 8});
  CHECK(m.since_last({25, 20}) == FrameCounts{15, 12});
  CHECK(m.since_last({25, 20}) == FrameCounts{0, 0});
}

TEST_CASE("a periodic line is due once per period, or when forced", "[server][report]") {
  Periodic p(1.0);
  CHECK_FALSE(p.due(0.5));
  CHECK(p.due(1.0));
  CHECK_FALSE(p.due(1.9));
  CHECK(p.due(1.9, /*force=*/true));
  CHECK_FALSE(p.due(2.8));
  CHECK(p.due(2.9));
}

TEST_CASE("the spawn event says where and by which rule", "[server][spawn]") {
  SpawnPlan plan;
  plan.pose = picket::scenario::Pose2{1.0, 2.5, M_PI / 2};
  plan.source = SpawnSource::kSpawnPoint;
  CHECK(spawn_text(plan, 42) == "spawned at a free spawn point (1.00, 2.50, 90 deg) for pid 42");
  SpawnPlan none;
  none.failure = "no free place";
  CHECK(spawn_text(none, 1) == "not spawned: no free place");
}
