// the presence desk (announcement order, verdict -> action and event text) and the loop's small waits:
// the start quorum, the lockstep barrier's awaited set, the realtime phases due at a step
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "picket/sim/answer_ledger.hpp"
#include "picket/sim/pacing.hpp"
#include "picket/sim/presence_desk.hpp"

using namespace picket::sim;

namespace {
// an announcement of robot `id` from participant `p`'s presence writer, by process `pid`
Announcement announced(std::uint32_t id, std::uint8_t p, std::uint32_t pid = 100) {
  Announcement a;
  a.info.robot_id = id;
  a.info.session = 1000u + p;
  a.info.writer[0] = p;
  a.info.writer[15] = 2;
  a.info.participant[0] = p;
  a.info.participant[15] = 0xc1;
  a.pid = pid;
  a.writer_text = "writer-" + std::to_string(p);
  return a;
}
}  // namespace

TEST_CASE("announcements are handled by robot id, one id's in arrival order", "[server][presence]") {
  std::vector<Announcement> a{announced(3, 1), announced(1, 2), announced(3, 3), announced(2, 4), announced(1, 5)};
  in_robot_order(a);
  std::vector<std::pair<std::uint32_t, std::uint8_t>> got;
  for (const Announcement& x : a) got.emplace_back(x.info.robot_id, x.info.writer[0]);
  CHECK(got == std::vector<std::pair<std::uint32_t, std::uint8_t>>{{1, 2}, {1, 5}, {2, 4}, {3, 1}, {3, 3}});
}

TEST_CASE("a new id spawns, its owner again is nothing, a second process is refused once", "[server][presence]") {
  FleetRegistry reg;
  CHECK(on_announcement(reg, announced(4, 1)).action == PresenceAction::kSpawn);
  reg.set_body(4);
  const PresenceStep again = on_announcement(reg, announced(4, 1));
  CHECK(again.action == PresenceAction::kNone);
  CHECK(again.detail.empty());
  const PresenceStep second = on_announcement(reg, announced(4, 2, 777));
  CHECK(second.action == PresenceAction::kRefuse);
  CHECK(second.detail ==
        "robot 4 is already driven by a live process (session 1001); pid 777 refused (writer writer-2)");
  CHECK(on_announcement(reg, announced(4, 2, 777)).action == PresenceAction::kNone);  // refused before: silent
  CHECK(reg.find(4)->presence_refused == 2);
}

TEST_CASE("a process announcing an orphaned body takes it over, naming its pid", "[server][presence]") {
  FleetRegistry reg;
  REQUIRE(on_announcement(reg, announced(2, 1)).action == PresenceAction::kSpawn);
  reg.set_body(2);
  REQUIRE(reg.on_live_writers({}) == std::vector<std::uint32_t>{2});  // its writer went: offline
  const PresenceStep step = on_announcement(reg, announced(2, 9, 4242));
  CHECK(step.action == PresenceAction::kTakeOver);
  CHECK(step.detail == "pid 4242 took the body over");
  CHECK(reg.find(2)->online);
  CHECK(reg.find(2)->session == 1009);
  CHECK_FALSE(offline_text().empty());
}

TEST_CASE("a failed spawn leaves the id free: the next announcement spawns again", "[server][presence]") {
  FleetRegistry reg;
  REQUIRE(on_announcement(reg, announced(5, 1)).action == PresenceAction::kSpawn);
  reg.drop(5);
  CHECK(on_announcement(reg, announced(5, 1)).action == PresenceAction::kSpawn);
}

TEST_CASE("the start quorum waits for enough peers, then gives up after its timeout", "[server][presence]") {
  const StartQuorum q(3, 10.0);
  CHECK(q.check(0, 0.0) == StartQuorum::State::kWaiting);
  CHECK(q.check(2, 10.0) == StartQuorum::State::kWaiting);
  CHECK(q.check(2, 10.01) == StartQuorum::State::kGaveUp);
  CHECK(q.check(3, 0.0) == StartQuorum::State::kMet);
  CHECK(q.check(4, 99.0) == StartQuorum::State::kMet);
  CHECK(StartQuorum(0, 1.0).check(0, 0.0) == StartQuorum::State::kMet);  // none wanted: no wait
}

TEST_CASE("lockstep awaits the robots owing an answer and those owed a held frame, ascending",
          "[server][presence]") {
  AnswerLedger answered, silent, unsent;
  answered.on_published(7, 0);
  answered.on_answer(7, 1);
  silent.on_published(7, 0);
  const std::vector<LockstepBarrier::Party> online{
      {9, &silent, false}, {1, &answered, true}, {4, &answered, false}, {2, &unsent, false}, {3, &silent, true}};
  CHECK(LockstepBarrier::awaited(online) == std::vector<std::uint32_t>{1, 3, 9});
  CHECK(LockstepBarrier::awaited({}).empty());
}

TEST_CASE("the robots due at a step of the period are those whose phase it is", "[server][presence]") {
  const FramePhases phases(16);
  std::vector<std::uint32_t> ids;
  for (std::uint32_t id = 1; id <= 40; ++id) ids.push_back(id);
  std::size_t total = 0;
  for (long s = 0; s < phases.steps_per_frame(); ++s) {
    for (std::uint32_t id : phases.due_at(ids, s)) {
      CHECK(phases.phase_of(id) == s);
      ++total;
    }
  }
  CHECK(total == ids.size());  // each robot exactly once per period
  CHECK(phases.due_at({}, 0).empty());
}
