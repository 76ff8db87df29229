// the simulator's pure server logic: who owns which robot, and the command gate and watchdog
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "picket/sim/command_gate.hpp"
#include "picket/sim/fleet_registry.hpp"

using namespace picket::sim;

TEST_CASE("a first announcement spawns; the same owner again is a refresh", "[server]") {
  FleetRegistry reg;
  CHECK(reg.on_presence({3, 100, 1}) == PresenceVerdict::kNewRobot);
  reg.set_body(3);
  CHECK(reg.on_presence({3, 100, 1}) == PresenceVerdict::kRefreshed);
  CHECK(reg.online_ids() == std::vector<std::uint32_t>{3});
}

TEST_CASE("a second live process with the same id is refused once, and changes nothing", "[server]") {
  FleetRegistry reg;
  reg.on_presence({3, 100, 1});
  reg.set_body(3);
  CHECK(reg.on_presence({3, 200, 2}) == PresenceVerdict::kDuplicateRefused);
  CHECK(reg.on_presence({3, 200, 2}) == PresenceVerdict::kAlreadyRefused);
  REQUIRE(reg.find(3) != nullptr);
  CHECK(reg.find(3)->session == 100);
  // the duplicate's writer going away does not take the owner offline
  CHECK(reg.on_live_writers({1}).empty());
  CHECK(reg.find(3)->online);
}

TEST_CASE("an owner whose writer is gone goes offline once; a new process takes the body over", "[server]") {
  FleetRegistry reg;
  reg.on_presence({1, 10, 11});
  reg.set_body(1);
  reg.on_presence({2, 20, 22});
  reg.set_body(2);
  CHECK(reg.on_live_writers({22}) == std::vector<std::uint32_t>{1});
  CHECK(reg.on_live_writers({22}).empty());
  CHECK_FALSE(reg.find(1)->online);
  CHECK(reg.find(1)->has_body);
  CHECK(reg.online_ids() == std::vector<std::uint32_t>{2});
  CHECK(reg.on_presence({1, 30, 33}) == PresenceVerdict::kTakeOver);
  CHECK(reg.find(1)->session == 30);
  CHECK(reg.online_ids() == std::vector<std::uint32_t>{1, 2});
}

TEST_CASE("a robot whose spawn failed may announce again", "[server]") {
  FleetRegistry reg;
  CHECK(reg.on_presence({9, 1, 1}) == PresenceVerdict::kNewRobot);
  reg.drop(9);
  CHECK(reg.find(9) == nullptr);
  CHECK(reg.on_presence({9, 2, 2}) == PresenceVerdict::kNewRobot);
}

TEST_CASE("the gate rejects non-finite commands and clamps beyond the limit", "[server]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(gate_command(nan, 1.0, 5.24).outcome == GateOutcome::kRejected);
  CHECK(gate_command(1.0, -inf, 5.24).outcome == GateOutcome::kRejected);
  auto ok = gate_command(2.0, -2.0, 5.24);
  CHECK(ok.outcome == GateOutcome::kAccepted);
  CHECK(ok.left_rad_s == 2.0);
  auto clamped = gate_command(9.0, -7.0, 5.24);
  CHECK(clamped.outcome == GateOutcome::kClamped);
  CHECK(clamped.left_rad_s == 5.24);
  CHECK(clamped.right_rad_s == -5.24);
  CHECK(gate_command(5.24, -5.24, 5.24).outcome == GateOutcome::kAccepted);
}

TEST_CASE("the watchdog stops wheels whose command is older than the timeout", "[server]") {
  WheelWatchdog wd(0.5);
  double l = 1, r = 1;
  wd.speeds_at(0.0, l, r);
  CHECK((l == 0.0 && r == 0.0));  // nothing received yet
  wd.accept(2.0, 3.0, 1.0);
  wd.speeds_at(1.4, l, r);
  CHECK((l == 2.0 && r == 3.0));
  CHECK_FALSE(wd.expired(1.5));
  CHECK(wd.expired(1.5001));
  wd.speeds_at(1.6, l, r);
  CHECK((l == 0.0 && r == 0.0));
  wd.accept(1.0, 1.0, 1.6);
  CHECK_FALSE(wd.expired(1.7));
  wd.clear();
  CHECK(wd.expired(1.7));
}
