// ClaimGate (services/common): the presence intake the monitor and the robots share, and the claims
// filter that refuses a known non-owner's claims before they enter the reader's history. Real DDS
// between participants of this process.
#include <catch2/catch.hpp>
#include <thread>
#include <vector>

#include "picket/common/claim_gate.hpp"
#include "picket/wire/topics.hpp"
#include "process.hpp"

using namespace std::chrono_literals;
using picket::common::ClaimGate;
using picket::common::ClaimOwnership;
using picket::common::ParticipantKey;
namespace wire = picket::wire;

namespace {

ParticipantKey key_of(const wire::Participant& p) {
  dds_guid_t g{};
  REQUIRE(dds_get_guid(p.handle(), &g) == DDS_RETCODE_OK);
  ParticipantKey k{};
  std::copy(std::begin(g.v), std::end(g.v), k.begin());
  return k;
}

void announce(wire::Writer<picket_msg_RobotPresence>& w, std::uint32_t id, std::uint64_t session) {
  picket_msg_RobotPresence p{};
  p.robot_id = id;
  p.session = session;
  REQUIRE(w.write(p));
}

// polls the gate's presence intake until `done` or 5 s
template <class F>
bool poll_presence(ClaimGate& gate, wire::Reader<picket_msg_RobotPresence>& reader, F done,
                   std::vector<std::uint32_t>* refused = nullptr) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline) {
    reader.wait(DDS_MSECS(20));
    gate.take_presence(reader, [&](std::uint32_t id, const ParticipantKey&) {
      if (refused != nullptr) refused->push_back(id);
    });
    if (done()) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("claim gate: the filter's verdicts, pure", "[security][unit]") {
  ClaimGate robot_gate(true), monitor_gate(false);
  const ParticipantKey owner{1}, other{2};
  for (ClaimGate* g : {&robot_gate, &monitor_gate}) {
    REQUIRE(g->add_presence(5, owner, false, 100));
    CHECK_FALSE(g->add_presence(5, other, true, 200));  // a second participant for a live id
    CHECK(g->admit(5, 11));                            // writer 11 not resolved yet: left to the caller
    g->learn_writer(11, other);
    g->learn_writer(12, owner);
    CHECK_FALSE(g->admit(5, 11));  // known, not the owner: refused on arrival
    CHECK(g->admit(5, 12));
    CHECK(g->judge(5, owner) == ClaimOwnership::Verdict::kCredit);
    CHECK(g->judge(5, other) == ClaimOwnership::Verdict::kNotOwner);
  }
  CHECK_FALSE(robot_gate.admit(9, 12));  // nobody announced 9: a robot refuses at once
  CHECK(monitor_gate.admit(9, 12));      // the monitor waits for a late presence
  const auto f = robot_gate.take_filtered();
  CHECK(f.not_owner.at(5) == 1);
  CHECK(f.no_presence == 1);
  CHECK(robot_gate.take_filtered().not_owner.empty());  // taken: counted once
  CHECK(monitor_gate.take_filtered().no_presence == 0);
  // the owner gone: the other participant takes over, and its writer is admitted from then on
  CHECK(robot_gate.add_presence(5, other, false, 200));
  CHECK(robot_gate.admit(5, 11));
  CHECK_FALSE(robot_gate.admit(5, 12));
}

TEST_CASE("claim gate: presence intake over DDS, first announcer owns, a take-over once the owner is gone",
          "[security][unit]") {
  picket::testing::isolate_dds();
  wire::Participant reader_p, first_p, second_p;
  ClaimGate gate(true);
  wire::Reader<picket_msg_RobotPresence> reader(reader_p, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence);
  auto first = std::make_unique<wire::Writer<picket_msg_RobotPresence>>(first_p, std::string(wire::kFleetRobotsTopic),
                                                                        wire::Profile::kPresence);
  REQUIRE(first->wait_for_readers(1, 5000ms));
  announce(*first, 3, 1);
  REQUIRE(poll_presence(gate, reader, [&] { return gate.judge(3, key_of(first_p)) == ClaimOwnership::Verdict::kCredit; }));

  wire::Writer<picket_msg_RobotPresence> second(second_p, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence);
  REQUIRE(second.wait_for_readers(1, 5000ms));
  std::vector<std::uint32_t> refused;
  announce(second, 3, 2);
  REQUIRE(poll_presence(gate, reader, [&] { return !refused.empty(); }, &refused));
  CHECK(refused == std::vector<std::uint32_t>{3});
  CHECK(gate.judge(3, key_of(second_p)) == ClaimOwnership::Verdict::kNotOwner);

  first.reset();  // the owner's presence writer goes away (a restarted robot process)
  std::this_thread::sleep_for(300ms);
  announce(second, 3, 2);
  REQUIRE(poll_presence(gate, reader, [&] { return gate.judge(3, key_of(second_p)) == ClaimOwnership::Verdict::kCredit; }));
}

TEST_CASE("claim gate: a known forger's flood for a live id never displaces the owner's claims", "[security][unit]") {
  picket::testing::isolate_dds();
  wire::Participant reader_p, owner_p, forger_p;
  ClaimGate gate(true);
  wire::Reader<picket_msg_Claim> claims(reader_p, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim,
                                        gate.filter());
  wire::Writer<picket_msg_Claim> owner(owner_p, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim);
  wire::Writer<picket_msg_Claim> forger(forger_p, std::string(wire::kFleetClaimsTopic), wire::Profile::kClaim);
  REQUIRE(owner.wait_for_readers(1, 5000ms));
  REQUIRE(forger.wait_for_readers(1, 5000ms));
  REQUIRE(gate.add_presence(4, key_of(owner_p), false, 1));

  // one forged claim first: the intake resolves its writer (what the robot and monitor do per sample)
  picket_msg_Claim c{};
  c.robot_id = 4;
  c.session = 99;
  REQUIRE(forger.write(c));
  bool learned = false;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!learned && std::chrono::steady_clock::now() < deadline) {
    claims.wait(DDS_MSECS(20));
    auto s = claims.take();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!s.info(i).valid_data) continue;
      const auto who = claims.publication_identity(s.info(i).publication_handle);
      REQUIRE(who);
      CHECK(gate.judge(s[i].robot_id, who->participant) == ClaimOwnership::Verdict::kNotOwner);
      gate.learn_writer(s.info(i).publication_handle, who->participant);
      learned = true;
    }
  }
  REQUIRE(learned);

  // the owner's claim, then 1000 forged ones for the same id: keep-last 64 would keep only forgeries
  c.session = 1;
  c.seq = 7;
  REQUIRE(owner.write(c));
  c.session = 99;
  for (int i = 0; i < 1000; ++i) {
    c.seq = 1000 + static_cast<std::uint64_t>(i);
    REQUIRE(forger.write(c));
  }
  REQUIRE(forger.wait_for_acks(DDS_SECS(5)));
  REQUIRE(owner.wait_for_acks(DDS_SECS(5)));
  std::vector<std::uint64_t> sessions;
  auto s = claims.take(256);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.info(i).valid_data) sessions.push_back(s[i].session);
  }
  CHECK(sessions == std::vector<std::uint64_t>{1});  // only the owner's: every forgery refused on arrival
  CHECK(gate.take_filtered().not_owner.at(4) == 1000);
}
