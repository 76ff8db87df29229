// the robot's frame-source pin: frames and events only from the sim that spawned it, a restarted sim
// followed, every refusal counted by reason, log lines at a bounded rate
#include <catch2/catch.hpp>

#include "picket/robot/frame_source.hpp"

using namespace picket::robot;

namespace {
ParticipantGuid guid(std::uint8_t n) {
  ParticipantGuid g{};
  g.fill(n);
  g[15] = 0xc1;  // a participant's entity id
  return g;
}
}  // namespace

TEST_CASE("frame source: nothing is taken before a sim announces the spawn, then only that sim's frames",
          "[security][robot][unit]") {
  FrameSource src;
  const auto sim = guid(1), forger = guid(2);
  CHECK(src.judge_frame(sim) == SourceRefusal::kBeforeSim);
  CHECK(src.judge_frame(std::nullopt) == SourceRefusal::kUnknownWriter);
  CHECK(src.on_spawn_event(sim, false) == PinChange::kFirst);
  CHECK(src.sim_sessions() == 1);
  CHECK_FALSE(src.judge_frame(sim).has_value());
  CHECK(src.judge_frame(forger) == SourceRefusal::kNotTheSim);
  CHECK(src.judge_frame(forger) == SourceRefusal::kNotTheSim);
  CHECK(src.refused(SourceRefusal::kNotTheSim) == 2);
  CHECK(src.refused(SourceRefusal::kBeforeSim) == 1);
  CHECK(src.refused(SourceRefusal::kUnknownWriter) == 1);
  CHECK(src.refused_total() == 4);
  // the same sim again (a take-over after a robot restart) changes nothing
  CHECK(src.on_spawn_event(sim, true) == PinChange::kSame);
  CHECK(src.sim_sessions() == 1);
}

TEST_CASE("frame source: a forger's spawn event cannot replace a live sim, a restarted sim is followed",
          "[security][robot][unit]") {
  FrameSource src;
  const auto sim = guid(1), forger = guid(2), restarted = guid(3);
  REQUIRE(src.on_spawn_event(sim, false) == PinChange::kFirst);
  CHECK(src.on_spawn_event(forger, true) == PinChange::kRefused);
  CHECK(src.refused(SourceRefusal::kForeignEvent) == 1);
  CHECK(*src.sim() == sim);
  CHECK(src.judge_frame(forger) == SourceRefusal::kNotTheSim);
  // the sim is gone (clean stop: unmatched at once) and a new one announces the spawn
  CHECK(src.on_spawn_event(restarted, false) == PinChange::kNewSim);
  CHECK(*src.sim() == restarted);
  CHECK(src.sim_sessions() == 2);
  CHECK_FALSE(src.judge_frame(restarted).has_value());
  CHECK(src.judge_frame(sim) == SourceRefusal::kNotTheSim);
}

TEST_CASE("frame source: a sim killed hard is replaced once its lease runs out", "[security][robot][unit]") {
  FrameSource src;
  const auto sim = guid(1), restarted = guid(3);
  REQUIRE(src.on_spawn_event(sim, false) == PinChange::kFirst);
  // the new sim speaks while the killed one is still matched: refused, kept as the candidate
  CHECK(src.on_spawn_event(restarted, true) == PinChange::kRefused);
  CHECK(src.candidate() == restarted);
  CHECK_FALSE(src.promote_candidate(true).has_value());
  CHECK(*src.sim() == sim);
  CHECK(src.promote_candidate(false) == PinChange::kNewSim);
  CHECK(*src.sim() == restarted);
  CHECK_FALSE(src.candidate().has_value());
  CHECK_FALSE(src.promote_candidate(false).has_value());
}

TEST_CASE("frame source: events from others are refused while the pinned sim lives", "[security][robot][unit]") {
  FrameSource src;
  const auto sim = guid(1), forger = guid(2);
  // before a pin any event counts (the sim refuses a duplicate before it ever spawns it)
  CHECK_FALSE(src.judge_event(forger, false).has_value());
  REQUIRE(src.on_spawn_event(sim, false) == PinChange::kFirst);
  CHECK_FALSE(src.judge_event(sim, true).has_value());
  CHECK(src.judge_event(forger, true) == SourceRefusal::kForeignEvent);
  CHECK(src.judge_event(std::nullopt, true) == SourceRefusal::kUnknownWriter);
  // the pinned sim gone: a restarted sim's events before it spawns us are taken
  CHECK_FALSE(src.judge_event(forger, false).has_value());
  CHECK(src.refused(SourceRefusal::kForeignEvent) == 1);
}

TEST_CASE("refusal log: the first line at once, then one per period with the count since", "[security][robot][unit]") {
  RefusalLog log(5.0);
  CHECK(log.note(SourceRefusal::kNotTheSim, SampleKind::kRgbd, 0.0) == 1u);
  for (int i = 1; i < 100; ++i) CHECK_FALSE(log.note(SourceRefusal::kNotTheSim, SampleKind::kRgbd, i * 0.01).has_value());
  // reasons and kinds of sample are logged apart
  CHECK(log.note(SourceRefusal::kBeforeSim, SampleKind::kRgbd, 1.0) == 1u);
  CHECK(log.note(SourceRefusal::kNotTheSim, SampleKind::kSonar, 1.0) == 1u);
  CHECK_FALSE(log.note(SourceRefusal::kNotTheSim, SampleKind::kRgbd, 4.9).has_value());
  CHECK(log.note(SourceRefusal::kNotTheSim, SampleKind::kRgbd, 5.0) == 101u);
  CHECK(source_refusal_name(SourceRefusal::kNotTheSim) == "not_the_sim");
  CHECK(sample_kind_name(SampleKind::kRgbd) == "rgbd");
}
