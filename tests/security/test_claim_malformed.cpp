// a robot's size check of teammates' claims (robot_wire.cpp claim_malformed): what a teammate's own
// participant may still not make a robot believe; refused as claims_malformed
#include <catch2/catch.hpp>
#include <span>
#include <string>
#include <vector>

#include "picket/robot/robot_wire.hpp"
#include "picket/wire/sample.hpp"

using picket::robot::claim_malformed;

namespace {
picket_msg_Claim sane() {
  picket_msg_Claim c{};
  c.robot_id = 2;
  c.frame = 1200;
  c.sim_time_ns = 75'000'000'000;
  c.mode = picket_msg_MODE_PURSUE;
  picket::wire::assign(c.target, "blue");
  return c;
}
}  // namespace

TEST_CASE("robot: a teammate's claim with absurd contents is malformed", "[security][unit]") {
  const std::vector<std::string> classes{"blue", "green"};
  picket_msg_Sighting seen[2]{};
  picket::wire::assign(seen[0].intruder, "green");
  picket::wire::assign(seen[1].intruder, "blue");
  picket_msg_Claim c = sane();
  c.sightings = picket::wire::borrow_seq(std::span<const picket_msg_Sighting>(seen));
  CHECK_FALSE(claim_malformed(c, classes));
  CHECK_FALSE(claim_malformed(sane(), {}));  // no classes given: names not checked

  c = sane();
  c.frame = std::uint64_t{1} << 62;  // the frame that stuck in issue 13
  CHECK(claim_malformed(c, classes).value().find("frame") != std::string::npos);
  c.frame = picket::robot::kMaxClaimFrame;
  CHECK_FALSE(claim_malformed(c, classes));

  c = sane();
  c.sim_time_ns = -1;
  CHECK(claim_malformed(c, classes));
  c.sim_time_ns = picket::robot::kMaxClaimSimTimeNs + 1;
  CHECK(claim_malformed(c, classes).value().find("sim time") != std::string::npos);

  c = sane();
  c.mode = static_cast<picket_msg_ClaimMode>(17);
  CHECK(claim_malformed(c, classes).value().find("mode") != std::string::npos);

  c = sane();
  picket::wire::assign(c.target, "purple");
  CHECK(claim_malformed(c, classes).value().find("'purple'") != std::string::npos);
  c = sane();
  picket::wire::assign(seen[1].intruder, "ghost");
  c.sightings = picket::wire::borrow_seq(std::span<const picket_msg_Sighting>(seen));
  CHECK(claim_malformed(c, classes).value().find("'ghost'") != std::string::npos);

  c = sane();
  std::vector<picket_msg_Sighting> many(picket_msg_MAX_SIGHTINGS + 1);
  for (auto& s : many) picket::wire::assign(s.intruder, "blue");
  c.sightings = picket::wire::borrow_seq(many);
  CHECK(claim_malformed(c, classes).value().find("sightings") != std::string::npos);
  c.sightings = picket::wire::borrow_seq(std::span<const picket_msg_Sighting>(many).first(picket_msg_MAX_SIGHTINGS));
  CHECK_FALSE(claim_malformed(c, classes));
}
