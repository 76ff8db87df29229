// which participant's sensor frames (sonar, RGB-D) and simulator events a robot takes: the simulator
// that spawned it, identified by the DDS participant GUID of the writers (identity by writer, not by a
// number in the payload). Pure: the node hands it GUIDs and whether the pinned sim is still matched.
//
// How the robot learns its sim: the first participant that tells it, on sim/events, "spawned" or
// "taken over" for this robot's own session is pinned (trust on first use). While the pinned sim is
// alive (its writers still matched) nobody else can take that place; once it is gone (a sim restart), the
// next participant announcing this robot's spawn is pinned, and frame numbers start again.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace picket::robot {

// a DDS participant's GUID (16 bytes, as wire::Guid)
using ParticipantGuid = std::array<std::uint8_t, 16>;

// why a sample was not taken
enum class SourceRefusal : std::uint8_t {
  kNotTheSim,     // a frame from another participant than the sim that spawned this robot
  kBeforeSim,     // a frame before any sim announced this robot's spawn (nobody pinned yet)
  kUnknownWriter, // its writer is no longer matched: who wrote it cannot be told
  kForeignEvent,  // a simulator event about this robot from another participant than the live pinned sim
};
inline constexpr std::size_t kSourceRefusalCount = 4;

std::string_view source_refusal_name(SourceRefusal r);

// what a spawn announcement did to the pin
enum class PinChange : std::uint8_t {
  kFirst,    // the first sim: pinned
  kSame,     // the pinned sim again (a take-over, a repeated event)
  kNewSim,   // the pinned sim was gone: a new sim session pinned
  kRefused,  // the pinned sim is alive: another participant may not take its place (kept as the candidate)
};

class FrameSource {
 public:
  // A "spawned" / "taken over" event for this robot's own session, written by `sender`; `pinned_alive`:
  // the pinned participant still has a matched writer (asked only when someone else speaks).
  PinChange on_spawn_event(const ParticipantGuid& sender, bool pinned_alive);
  // Any other simulator event (refused, spawn failed, ...) from `sender`: nullopt when it is taken, else
  // why not (counted). Taken from anyone before a pin (the refusal that ends a duplicate process comes
  // before any spawn) and after the pinned sim is gone (a restarted sim speaks before it spawns us);
  // otherwise only from the pinned sim.
  std::optional<SourceRefusal> judge_event(const std::optional<ParticipantGuid>& sender, bool pinned_alive);
  // A sensor frame from `sender` (nullopt: its writer is unknown by now): nullopt when it is taken, else
  // why not (counted).
  std::optional<SourceRefusal> judge_frame(const std::optional<ParticipantGuid>& sender);

  // A sim killed hard is still "alive" (matched) until its lease runs out; a new sim that announced this
  // robot's spawn meanwhile was refused and kept as the candidate. Once the pinned sim is gone, the
  // candidate is pinned (kNewSim); nullopt while nothing changes.
  std::optional<PinChange> promote_candidate(bool pinned_alive);

  const std::optional<ParticipantGuid>& sim() const { return sim_; }
  const std::optional<ParticipantGuid>& candidate() const { return candidate_; }
  // how many sims this robot has followed (1 after the first spawn, +1 per sim restart)
  std::uint32_t sim_sessions() const { return sessions_; }
  std::uint64_t refused(SourceRefusal r) const { return refused_[static_cast<std::size_t>(r)]; }
  std::uint64_t refused_total() const;

 private:
  void count(SourceRefusal r) { ++refused_[static_cast<std::size_t>(r)]; }
  std::optional<ParticipantGuid> sim_;
  std::optional<ParticipantGuid> candidate_;  // the first other participant that announced our spawn
  std::uint32_t sessions_{0};
  std::array<std::uint64_t, kSourceRefusalCount> refused_{};
};

// what a refused sample was
enum class SampleKind : std::uint8_t { kSonar, kRgbd, kEvent };
inline constexpr std::size_t kSampleKindCount = 3;
std::string_view sample_kind_name(SampleKind k);

// A log line per (refusal reason, kind of sample) at a bounded rate: the first at once, then at most one
// per period, carrying how many were refused since the last line.
class RefusalLog {
 public:
  explicit RefusalLog(double period_s = 5.0) : period_s_(period_s) { last_.fill(-1e300); }
  // one more refusal for (`r`, `kind`) at `now_s`; the number to report when a line is due now
  std::optional<std::uint64_t> note(SourceRefusal r, SampleKind kind, double now_s);

 private:
  static constexpr std::size_t kKeys = kSourceRefusalCount * kSampleKindCount;
  double period_s_;
  std::array<double, kKeys> last_{};
  std::array<std::uint64_t, kKeys> pending_{};
};

}  // namespace picket::robot
