// a claims flood, without DDS Security: a real picket-sim and two real picket-robot processes, the
// monitor's own claim intake (services/monitor/claim_intake.cpp) in this process. A second participant
// writes fleet/claims as fast as it can (>= 1 kHz each) for live robot 2's id and for robot 99 that
// nobody runs, and absurd claims for robot 5 it announced itself. The claims readers keep the last 64 per robot id, whoever wrote them: without the
// claims filter (services/common ClaimGate) the flood for id 2 displaced robot 2's own claims before
// robot 1 took them. Measured: the share of robot 2's claims (by its sequence numbers) that robot 1
// and the monitor credit while the flood lasts.
#include <signal.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdio>
#include <regex>
#include <thread>
#include <vector>

#include "claim_intake.hpp"
#include "forger.hpp"
#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

const std::string kWorld = forgery_world("claims_flood");

// robot 2's credited claims of one session: how many, and the span of their sequence numbers
struct Share {
  std::uint64_t session = 0, count = 0, first = UINT64_MAX, last = 0;
  void add(std::uint64_t s, std::uint64_t seq) {
    if (session != s) *this = {s, 0, UINT64_MAX, 0};
    ++count;
    first = std::min(first, seq);
    last = std::max(last, seq);
  }
  double ratio() const { return count == 0 ? 0.0 : static_cast<double>(count) / static_cast<double>(last - first + 1); }
};

}  // namespace

TEST_CASE("robot and monitor: a claims flood for a live robot's id and a fake id starves no genuine teammate",
          "[security][robot][monitor][integration]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-claims-flood");
  picket::wire::Participant participant;
  Observer obs(participant);
  picket::wire::Participant monitor_participant;  // the monitor's claim intake, on a participant of its own
  picket::monitor::ClaimIntake intake(monitor_participant);
  SimProcess sim(kWorld, std::vector<std::string>{"--duration", "120"});
  REQUIRE(obs.wait_matched(15s));
  ChildProcess robot2({bin_path("picket-robot"), "--id", "2", "--policy", "picket"}, dir + "/robot2.log");
  ChildProcess robot1({bin_path("picket-robot"), "--id", "1", "--policy", "picket"}, dir + "/robot1.log");
  INFO("robot 1 log:\n" << read_file(dir + "/robot1.log"));

  // both robots deciding (the monitor intake credits robot 2's claims) before the flood starts
  Share monitor_before;
  const auto up_deadline = std::chrono::steady_clock::now() + 30s;
  while (monitor_before.count < 20 && std::chrono::steady_clock::now() < up_deadline) {
    obs.poll();
    for (const auto& c : intake.take().credited) {
      if (c.robot_id == 2) monitor_before.add(c.session, c.seq);
    }
    std::this_thread::sleep_for(20ms);
  }
  REQUIRE(monitor_before.count >= 20);

  Forger forging;
  // on both claim topics: fleet/claims reaches the robots, fleet/telemetry the monitor's intake
  picket::wire::Writer<picket_msg_Claim> forger(forging.participant(), std::string(picket::wire::kFleetClaimsTopic),
                                                picket::wire::Profile::kClaim);
  picket::wire::Writer<picket_msg_Claim> forger_t(forging.participant(),
                                                  std::string(picket::wire::kFleetTelemetryTopic),
                                                  picket::wire::Profile::kClaim);
  REQUIRE(forger.wait_for_readers(2, 20000ms));    // robot 1, robot 2
  REQUIRE(forger_t.wait_for_readers(1, 20000ms));  // the monitor intake
  ForgedPursuit pursuit;
  picket_msg_Claim& c = pursuit.claim();

  // and, from the same participant, robot 5 announced (nobody else runs it: the forger owns that id) with
  // absurd claims: frame 2^62, a colour the robots do not have; robots refuse them as malformed
  FakeRobot fake5(forging.participant(), 5, 0x5a5a);
  fake5.announce();
  picket_msg_Claim absurd = c;
  absurd.robot_id = 5;
  absurd.session = 0x5a5a;
  absurd.frame = std::uint64_t{1} << 62;
  picket::wire::assign(absurd.target, "purple");
  long written5 = 0;
  auto last5 = std::chrono::steady_clock::now();

  // the flood: a paced burst loop, 2000 claims/s per id (what it reaches is measured and required)
  Share monitor_flood;
  constexpr double kRatePerId = 2000.0;
  constexpr auto kFlood = 10s;
  long written2 = 0, written99 = 0;
  std::uint64_t seq = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto last_poll = t0;
  for (auto now = t0; now - t0 < kFlood; now = std::chrono::steady_clock::now()) {
    const double due = std::chrono::duration<double>(now - t0).count() * kRatePerId;
    while (static_cast<double>(written2) < due) {
      c.seq = seq++;
      c.sim_time_ns = static_cast<std::int64_t>(obs.truths().empty() ? 0 : obs.truths().back().sim_time_s * 1e9);
      c.robot_id = 2;
      c.session = 0x5eed;
      written2 += forger.write(c) && forger_t.write(c) ? 1 : 0;
      c.robot_id = 99;
      written99 += forger.write(c) && forger_t.write(c) ? 1 : 0;
      if (written2 % 64 == 0) break;  // yield to the poll below now and then
    }
    if (now - last5 > 50ms) {
      last5 = now;
      absurd.seq = static_cast<std::uint64_t>(written5);
      written5 += forger.write(absurd) && forger_t.write(absurd) ? 1 : 0;
    }
    if (now - last_poll > 20ms) {
      last_poll = now;
      obs.poll();
      for (const auto& k : intake.take().credited) {
        if (k.robot_id == 2) monitor_flood.add(k.session, k.seq);
        CHECK(k.session != 0x5eed);  // nothing of the forger's is credited
      }
    }
    std::this_thread::sleep_for(200us);
  }
  const double flood_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::this_thread::sleep_for(300ms);
  for (const auto& k : intake.take().credited) {
    if (k.robot_id == 2) monitor_flood.add(k.session, k.seq);
  }
  const double rate2 = static_cast<double>(written2) / flood_s, rate99 = static_cast<double>(written99) / flood_s;
  robot1.signal(SIGTERM);
  robot2.signal(SIGTERM);
  CHECK(robot1.wait(10s) == 0);
  CHECK(robot2.wait(10s) == 0);
  const std::string log1 = read_file(dir + "/robot1.log");

  // robot 1's own count at its stop: "teammate claims credited: robot 2 N of seq A..B (P %)"
  std::smatch m;
  const bool found = std::regex_search(log1, m, std::regex(R"(teammate claims credited: robot 2 (\d+) of seq (\d+)\.\.(\d+))"));
  REQUIRE(found);
  const double robot1_share = std::stod(m[1]) / (std::stod(m[3]) - std::stod(m[2]) + 1.0);
  std::printf("claims flood: forger %.0f claims/s on id 2 and %.0f on id 99 for %.1f s; robot 2's claims credited: "
              "by robot 1 %s of %ld (%.1f %%, whole run), by the monitor intake %lu of %lu during the flood (%.1f %%)\n",
              rate2, rate99, flood_s, m[1].str().c_str(), static_cast<long>(std::stod(m[3]) - std::stod(m[2]) + 1),
              100.0 * robot1_share, static_cast<unsigned long>(monitor_flood.count),
              static_cast<unsigned long>(monitor_flood.last - monitor_flood.first + 1), 100.0 * monitor_flood.ratio());
  INFO("forger rates " << rate2 << " / " << rate99 << " claims/s; robot 1 credited " << 100.0 * robot1_share
       << " % of robot 2's claims; the monitor intake " << 100.0 * monitor_flood.ratio() << " % during the flood");
  REQUIRE(rate2 >= 1000.0);
  REQUIRE(rate99 >= 1000.0);
  CHECK(monitor_flood.count > 50);            // robot 2 kept claiming through the flood
  CHECK(monitor_flood.ratio() >= 0.95);       // and the monitor credited (nearly) every one
  CHECK(robot1_share >= 0.95);                // so did robot 1, its teammate
  // the flood was refused and counted by robot 1: a bounded number of log lines
  CHECK_THAT(log1, Catch::Contains("teammate claims refused: not_owner"));
  std::smatch r;
  REQUIRE(std::regex_search(log1, r, std::regex(R"(teammate claims refused: not_owner (\d+), no_presence (\d+))")));
  CHECK(std::stol(r[1]) > written2 / 2);  // most of the id-2 flood, refused on arrival
  CHECK(std::stol(r[2]) > written99 / 2);
  CHECK(occurrences(log1, "teammate claim(s)") <= 16);  // a line per reason (not_owner, no_presence, malformed) per 5 s at most
  // robot 5's absurd claims, from the participant that owns id 5: refused as malformed, not credited
  REQUIRE(written5 > 100);
  std::smatch mal;
  REQUIRE(std::regex_search(log1, mal, std::regex(R"(teammate claims refused: .* malformed (\d+))")));
  CHECK(std::stol(mal[1]) > written5 / 2);
  CHECK_THAT(log1, Catch::Contains("frame 4611686018427387904 is absurd"));
  CHECK_THAT(log1, !Catch::Contains("teammate claims credited: robot 5"));
}
