// identity by writer for teammates' claims, without DDS Security: a real picket-sim and two real
// picket-robot processes. A second participant announces live robot 2 on fleet/robots (a second presence
// for a live id) and floods fleet/claims with claims for robot 2 (standing right at the only intruder and
// following it: a robot that believed it would leave that intruder to robot 2 and only back it up), for
// robot 1 itself, and for robot 7 that nobody runs.
// Robot 1 credits a claim only from the participant that announced that robot first (the monitor's rule):
// it keeps following its intruder, and its own claims carry the refusals counted per reason.
#include <signal.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <functional>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "forger.hpp"
#include "picket/wire/sample.hpp"
#include "sim_harness.hpp"

using namespace picket::testing;
using namespace std::chrono_literals;

namespace {

// robot 1 faces the only intruder 6 m away (its follower: it pursues, mode "pursue", down to its standoff);
// robot 2 stands in a far corner facing the wall (it does not see the intruder)
const std::string kWorld = forgery_world("forged_claims");

struct Robot1Claims {
  explicit Robot1Claims(const picket::wire::Participant& p)
      : reader(p, std::string(picket::wire::kFleetTelemetryTopic), picket::wire::Profile::kClaim) {}
  // robot 1's own claims (its participant is not the test's: the test writes none for robot 1 from here)
  void poll(const std::function<bool(const dds_sample_info_t&)>& genuine) {
    auto s = reader.take(256);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.info(i).valid_data || s[i].robot_id != 1 || !genuine(s.info(i))) continue;
      ++claims;
      const std::string target = s[i].target;
      if (target == "blue" && s[i].mode == picket_msg_MODE_PURSUE) ++pursuing_blue;
      if (target == "blue" && std::isfinite(s[i].target_distance_m)) {
        closest_m = std::min(closest_m, static_cast<double>(s[i].target_distance_m));
      }
      if (target == "blue") ++following_blue;
      refused = s[i].refused;
    }
  }
  picket::wire::Reader<picket_msg_Claim> reader;
  long claims = 0, pursuing_blue = 0, following_blue = 0;
  double closest_m = 1e9;
  picket_msg_RobotRefusals refused{};
};

}  // namespace

TEST_CASE("robot: forged teammate claims from a second participant change nothing and are counted",
          "[security][robot][integration]") {
  isolate_dds();
  const std::string dir = make_temp_dir("picket-forged-claims");
  picket::wire::Participant participant;
  Observer obs(participant);
  Robot1Claims claims(participant);
  SimProcess sim(kWorld, std::vector<std::string>{"--duration", "120"});
  REQUIRE(obs.wait_matched(15s));
  ChildProcess robot2({bin_path("picket-robot"), "--id", "2", "--policy", "picket"}, dir + "/robot2.log");
  ChildProcess robot1({bin_path("picket-robot"), "--id", "1", "--policy", "picket"}, dir + "/robot1.log");
  INFO("robot 1 log:\n" << read_file(dir + "/robot1.log"));

  // the forger: another participant (another process as far as DDS can tell)
  Forger forging;
  const picket::wire::Participant& forger_participant = forging.participant();
  picket::wire::Writer<picket_msg_Claim> forger(forger_participant, std::string(picket::wire::kFleetClaimsTopic),
                                                picket::wire::Profile::kClaim);
  // only claims written by the forger's participant are forged; the robot's own come from elsewhere
  auto genuine = [&](const dds_sample_info_t& info) { return forging.genuine(claims.reader, info); };

  // robot 1 is up and deciding before the forgery starts (robot 2's presence is known by then)
  const auto up_deadline = std::chrono::steady_clock::now() + 20s;
  while (claims.claims < 10 && std::chrono::steady_clock::now() < up_deadline) {
    obs.poll();
    claims.poll(genuine);
    std::this_thread::sleep_for(20ms);
  }
  REQUIRE(claims.claims >= 10);
  const long before = claims.claims;
  claims.pursuing_blue = 0;
  claims.closest_m = 1e9;

  // a second presence for live robot 2, with a session of its own
  FakeRobot fake2(forger_participant, 2, 0x5eed5eed5eedULL);
  fake2.announce();

  ForgedPursuit pursuit;
  picket_msg_Claim& c = pursuit.claim();
  std::uint64_t seq = 0;
  int written = 0;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < until) {
    obs.poll();
    claims.poll(genuine);
    const double now_s = obs.truths().empty() ? 0.0 : obs.truths().back().sim_time_s;
    c.sim_time_ns = static_cast<std::int64_t>(now_s * 1e9);
    c.seq = seq++;
    for (const std::uint32_t id : {2U, 1U, 7U}) {
      c.robot_id = id;
      c.session = id == 2 ? fake2.session() : 0x1234 + id;
      written += forger.write(c) ? 1 : 0;
    }
    std::this_thread::sleep_for(10ms);
  }
  REQUIRE(written > 1000);
  std::this_thread::sleep_for(300ms);
  claims.poll(genuine);
  INFO("forged claims written " << written << ", robot 1's claims during the forgery " << claims.claims - before
       << ", pursuing blue " << claims.pursuing_blue << ", closest to blue " << claims.closest_m << " m; refused: "
       << "not_owner " << claims.refused.claims_not_owner << ", no_presence " << claims.refused.claims_no_presence
       << ", unknown_writer " << claims.refused.claims_unknown_writer);
  CHECK(claims.claims - before > 50);  // the robot kept deciding ...
  // ... as robot 2's follower would not: it kept pursuing blue and closed to its standoff (1.8 m; a backup
  // stands 2.8 m off), instead of leaving blue to the forged robot 2 standing right at it
  CHECK(claims.pursuing_blue > 20);
  CHECK(claims.closest_m < 2.3);
  // counted, per reason, in the robot's own claims (robot 2 and robot 1 forged: not_owner; robot 7: no_presence)
  CHECK(claims.refused.claims_not_owner > 100);
  CHECK(claims.refused.claims_no_presence > 50);
  CHECK(claims.refused.frames_not_the_sim == 0);
  const std::string log = read_file(dir + "/robot1.log");
  CHECK_THAT(log, Catch::Contains("teammate claim(s) (not_owner"));
  CHECK(occurrences(log, "teammate claim(s)") <= 8);  // bounded: thousands refused, a line per reason (not_owner, no_presence) per 5 s
  // the genuine robot 2 never refused anything from robot 1's participant: its own counters stay at zero for
  // robot 1 (the forger wrote for 1, 2 and 7; robot 2 refused those, not robot 1's genuine claims)
  robot1.signal(SIGTERM);
  robot2.signal(SIGTERM);
  CHECK(robot1.wait(10s) == 0);
  CHECK(robot2.wait(10s) == 0);
  CHECK_THAT(read_file(dir + "/robot1.log"), Catch::Contains("teammate claims refused: not_owner"));
}
