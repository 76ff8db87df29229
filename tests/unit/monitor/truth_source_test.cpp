// TruthSource: one believed simulator at a time; a restart is a new segment on one timeline
#include <catch2/catch.hpp>

#include "picket/monitor/truth_source.hpp"

using namespace picket::monitor;
using Verdict = TruthSource::Verdict;

namespace {
WriterKey key(std::uint8_t b) {
  WriterKey k{};
  k.fill(b);
  return k;
}
}  // namespace

TEST_CASE("the first writer is believed and its frames pass unchanged", "[monitor][truth_source]") {
  TruthSource src(2.0, 0.064);
  const auto a = src.admit(key(1), 0, 0.0, 10.0, false);
  CHECK(a.verdict == Verdict::kNewSegment);
  CHECK(a.frame == 0);
  const auto b = src.admit(key(1), 7, 7 * 0.064, 10.5, false);
  CHECK(b.verdict == Verdict::kAccept);
  CHECK(b.frame == 7);
  CHECK(b.t_s == Approx(7 * 0.064));
  CHECK(src.segments().size() == 1);
  CHECK(src.refused_total() == 0);
}

TEST_CASE("a second writer is refused while the believed one is live", "[monitor][truth_source]") {
  TruthSource src(2.0, 0.064);
  src.admit(key(1), 0, 0.0, 10.0, false);
  // matched by DDS, even if silent for long (a paused sim)
  CHECK(src.admit(key(2), 1u << 30, 1e6, 30.0, true).verdict == Verdict::kRefuse);
  // unmatched but heard recently
  src.admit(key(1), 1, 0.064, 31.0, false);
  CHECK(src.admit(key(2), 5, 0.3, 31.5, false).verdict == Verdict::kRefuse);
  CHECK(src.refused_total() == 2);
  CHECK(src.refused().at(key(2)) == 2);
  CHECK(src.segments().size() == 1);
  // the believed writer is untouched by the stranger
  CHECK(src.admit(key(1), 2, 0.128, 31.6, false).frame == 2);
}

TEST_CASE("a restarted sim continues the run's timeline as a new segment", "[monitor][truth_source]") {
  TruthSource src(2.0, 0.064);
  src.admit(key(1), 0, 0.0, 0.0, false);
  src.admit(key(1), 99, 99 * 0.064, 6.0, false);
  // the old sim left (unmatched) and was silent 3 s: the new one counts from 0 again
  const auto a = src.admit(key(3), 0, 0.0, 9.0, false);
  REQUIRE(a.verdict == Verdict::kNewSegment);
  CHECK(a.frame == 100);
  CHECK(a.t_s == Approx(100 * 0.064));
  REQUIRE(src.segments().size() == 2);
  CHECK(src.segments()[1].index == 1);
  CHECK(src.segments()[1].frame_offset == 100);
  CHECK(src.map_frame(5) == 105);
  CHECK(src.map_time(0.32) == Approx(100 * 0.064 + 0.32));
  const auto b = src.admit(key(3), 1, 0.064, 9.1, false);
  CHECK(b.verdict == Verdict::kAccept);
  CHECK(b.frame == 101);
  // the old writer's late frames are now the stranger's
  CHECK(src.admit(key(1), 100, 100 * 0.064, 9.2, false).verdict == Verdict::kRefuse);
}

TEST_CASE("a new sim that starts later in its own time still goes after the old one", "[monitor][truth_source]") {
  TruthSource src(2.0, 0.1);
  src.admit(key(1), 10, 1.0, 0.0, false);
  const auto a = src.admit(key(2), 500, 50.0, 5.0, false);
  CHECK(a.verdict == Verdict::kNewSegment);
  CHECK(a.frame == 500);  // already after: no offset needed
  CHECK(a.t_s == Approx(50.0));
  CHECK(src.segments()[1].frame_offset == 0);
}
