// the IDL bounds (string<N>, sequence<T, N> in idl/types) against a participant that ignores them: it
// writes the fleet's topics with an unbounded twin of the types (unbounded_twin.idl) under the real
// type names. Cyclone drops an over-bound sample when the reader deserialises it, so nothing of it
// reaches the fleet's code; in-bound samples from the same writer still arrive (the twin matches).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "picket/wire/topics.hpp"
#include "process.hpp"
#include "unbounded_twin.h"

using namespace std::chrono_literals;

namespace {

// the twin's descriptor under the real type's name: to a remote reader it is the fleet's type
dds_topic_descriptor_t renamed(const dds_topic_descriptor_t& twin, const dds_topic_descriptor_t& real) {
  // no XTypes type information: matching falls back to the type name (what a forger would send)
  return {twin.m_size,  twin.m_align, twin.m_flagset & ~static_cast<std::uint32_t>(DDS_TOPIC_XTYPES_METADATA),
          twin.m_nkeys, real.m_typename, twin.m_keys, twin.m_nops, twin.m_ops, twin.m_meta, {nullptr, 0},
          {nullptr, 0}, twin.restrict_data_representation};
}

const dds_topic_descriptor_t kTwinClaim = renamed(twin_msg_Claim_desc, picket_msg_Claim_desc);
const dds_topic_descriptor_t kTwinPresence = renamed(twin_msg_RobotPresence_desc, picket_msg_RobotPresence_desc);
const dds_topic_descriptor_t kTwinOverride = renamed(twin_msg_IntruderOverride_desc, picket_msg_IntruderOverride_desc);

}  // namespace

namespace picket::wire {
template <>
struct TypeSupport<twin_msg_Claim> {
  static const dds_topic_descriptor_t* descriptor() { return &kTwinClaim; }
};
template <>
struct TypeSupport<twin_msg_RobotPresence> {
  static const dds_topic_descriptor_t* descriptor() { return &kTwinPresence; }
};
template <>
struct TypeSupport<twin_msg_IntruderOverride> {
  static const dds_topic_descriptor_t* descriptor() { return &kTwinOverride; }
};
}  // namespace picket::wire

namespace {

// everything the reader has received by `deadline`, or once `want` samples came
template <class T>
std::vector<T> collect(picket::wire::Reader<T>& reader, std::size_t want, std::chrono::milliseconds within) {
  std::vector<T> got;
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (std::chrono::steady_clock::now() < deadline && got.size() < want) {
    reader.wait(DDS_MSECS(20));
    auto s = reader.take(64);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.info(i).valid_data) got.push_back(s[i]);  // a shallow copy: only fields, never a buffer, read later
    }
  }
  return got;
}

twin_msg_Claim twin_claim(std::uint32_t id, std::uint64_t seq, char* target) {
  twin_msg_Claim c{};
  c.robot_id = id;
  c.session = 7;
  c.seq = seq;
  c.mode = twin_msg_MODE_PURSUE;
  c.target = target;
  return c;
}

// the forger's side, in a child process: waits for the fleet's readers, writes every sample, waits for
// the acknowledgements; exit status 0 when all of that worked (the child never touches Catch)
int forge() {
  namespace wire = picket::wire;
  wire::Participant forger;
  wire::Writer<twin_msg_Claim> claim_writer(forger, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim);
  wire::Writer<twin_msg_RobotPresence> presence_writer(forger, std::string(wire::kFleetRobotsTopic),
                                                       wire::Profile::kPresence);
  wire::Writer<twin_msg_IntruderOverride> override_writer(forger, wire::intruder_wheels_topic("blue"),
                                                          wire::Profile::kOverride);
  // the twin matches the real type: without a match nothing here would prove anything
  if (!claim_writer.wait_for_readers(1, 20000ms) || !presence_writer.wait_for_readers(1, 20000ms) ||
      !override_writer.wait_for_readers(1, 20000ms)) {
    return 10;
  }
  std::string blue = "blue";
  std::string at_bound(picket_msg_MAX_NAME_LENGTH, 'b');
  std::string over_bound(picket_msg_MAX_NAME_LENGTH + 1, 'b');
  std::string huge(100'000, 'x');
  std::vector<twin_msg_Sighting> sightings(picket_msg_MAX_SIGHTINGS + 1);
  for (auto& s : sightings) s.intruder = blue.data();
  std::vector<twin_msg_Sighting> long_named(1);
  long_named[0].intruder = over_bound.data();
  bool ok = true;
  // the twin's writes all succeed: only the readers know the bounds
  std::uint64_t seq = 0;
  ok &= claim_writer.write(twin_claim(1, seq++, blue.data()));        // control: in bounds
  ok &= claim_writer.write(twin_claim(1, seq++, at_bound.data()));    // exactly at the bound: fine
  ok &= claim_writer.write(twin_claim(2, seq++, over_bound.data()));  // one character over
  ok &= claim_writer.write(twin_claim(2, seq++, huge.data()));        // 100 kB target
  auto many = twin_claim(2, seq++, blue.data());
  many.sightings = wire::borrow_seq(sightings);
  ok &= claim_writer.write(many);  // 65 sightings
  auto at_max = twin_claim(3, seq++, blue.data());
  at_max.sightings = wire::borrow_seq(std::span<const twin_msg_Sighting>(sightings).first(picket_msg_MAX_SIGHTINGS));
  ok &= claim_writer.write(at_max);  // 64 sightings: fine
  auto bad_name = twin_claim(2, seq++, blue.data());
  bad_name.sightings = wire::borrow_seq(long_named);
  ok &= claim_writer.write(bad_name);                           // a sighting name over the bound
  ok &= claim_writer.write(twin_claim(4, seq++, blue.data()));  // the reader still works after them

  // presence: a policy name over its bound (33 characters) or of 100 kB, then one at the bound
  std::string policy_ok(picket_msg_MAX_POLICY_LENGTH, 'p');
  std::string policy_long(picket_msg_MAX_POLICY_LENGTH + 1, 'p');
  twin_msg_RobotPresence p{};
  p.session = 9;
  p.robot_id = 5;
  p.policy = policy_long.data();
  ok &= presence_writer.write(p);
  p.robot_id = 6;
  p.policy = huge.data();
  ok &= presence_writer.write(p);
  p.robot_id = 8;
  p.policy = policy_ok.data();
  ok &= presence_writer.write(p);

  // intruder overrides: a name over its bound, then a fine one
  twin_msg_IntruderOverride o{};
  o.active = true;
  o.name = over_bound.data();
  ok &= override_writer.write(o);
  o.name = blue.data();
  ok &= override_writer.write(o);
  ok &= claim_writer.wait_for_acks(DDS_SECS(10)) && presence_writer.wait_for_acks(DDS_SECS(10)) &&
        override_writer.wait_for_acks(DDS_SECS(10));
  std::this_thread::sleep_for(1500ms);  // the readers look for a while after the last sample
  return ok ? 0 : 11;
}

}  // namespace

TEST_CASE("over-bound claims, presence and overrides from an unbounded twin in another process never reach a reader",
          "[security][bounds]") {
  picket::testing::isolate_dds();
  // forked before this process creates any DDS entity: the child is a process of its own to DDS
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) ::_exit(forge());
  namespace wire = picket::wire;
  wire::Participant fleet;  // the fleet's side: the readers every process uses
  wire::Reader<picket_msg_Claim> claims(fleet, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim);
  wire::Reader<picket_msg_RobotPresence> presence(fleet, std::string(wire::kFleetRobotsTopic),
                                                  wire::Profile::kPresence);
  wire::Reader<picket_msg_IntruderOverride> override_reader(fleet, wire::intruder_wheels_topic("blue"),
                                                            wire::Profile::kOverride);
  const auto got = collect(claims, 4, 25000ms);
  std::vector<std::uint32_t> ids;
  for (const auto& c : got) ids.push_back(c.robot_id);
  CHECK(ids == std::vector<std::uint32_t>{1, 1, 3, 4});  // none for robot 2: every over-bound one dropped
  for (const auto& c : got) {
    if (c.robot_id == 3) CHECK(wire::length(c.sightings) == picket_msg_MAX_SIGHTINGS);
  }
  const auto announced = collect(presence, 1, 5000ms);
  REQUIRE(announced.size() == 1);
  CHECK(announced[0].robot_id == 8);
  const auto overrides = collect(override_reader, 1, 5000ms);
  REQUIRE(overrides.size() == 1);
  CHECK(std::string(overrides[0].name) == "blue");
  // nothing more comes while the forger lingers
  CHECK(collect(claims, 1, 500ms).empty());
  CHECK(collect(presence, 1, 100ms).empty());
  CHECK(collect(override_reader, 1, 100ms).empty());
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);  // the forger's readers matched, its writes and acks all succeeded
}

TEST_CASE("the fleet's own writers cannot send over their bounds", "[security][bounds]") {
  picket_msg_Claim c{};
  picket::wire::assign(c.target, std::string(picket_msg_MAX_NAME_LENGTH, 'n'));
  CHECK(std::string(c.target).size() == picket_msg_MAX_NAME_LENGTH);
  CHECK_THROWS_AS(picket::wire::assign(c.target, std::string(picket_msg_MAX_NAME_LENGTH + 1, 'n')),
                  std::length_error);
}
