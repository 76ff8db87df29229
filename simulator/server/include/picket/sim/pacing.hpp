// time in the server loop (pure logic): realtime pacing, the sim's own stalls, and each robot's phase
// of the sensor period
#pragma once

#include <cstdint>
#include <vector>

namespace picket::sim {

// realtime: when each sim time is due on the wall clock (rtf sim seconds per wall second)
class RealtimePacer {
 public:
  // `max_lag_s`: the most wall time the sim may be behind before it gives up catching up.
  RealtimePacer(double rtf, double max_lag_s) : rtf_(rtf), max_lag_s_(max_lag_s) {}
  // Sim time `sim_s` is due at wall time `wall_s`.
  void start(double wall_s, double sim_s) {
    origin_wall_s_ = wall_s;
    origin_sim_s_ = sim_s;
  }
  // Wall seconds until sim time `sim_s` is due, at wall time `wall_s` (<= 0: due or overdue).
  double wait_s(double sim_s, double wall_s) const { return origin_wall_s_ + (sim_s - origin_sim_s_) / rtf_ - wall_s; }
  // When sim time `sim_s` is overdue by more than max_lag at `wall_s` (the sim was paused, or could not
  // keep up), makes it due now: realtime resumes from now instead of running the missed time at once.
  // Returns the wall seconds given up (0 when within max_lag).
  double resync(double sim_s, double wall_s);

 private:
  double rtf_;
  double max_lag_s_;
  double origin_wall_s_{0.0};
  double origin_sim_s_{0.0};
};

// The sim's own stalls (SIGSTOP, a starved process): a gap between two beats much longer than the
// loop waited. For a grace period after one, the peers' silence is the sim's own, not theirs.
class StallGuard {
 public:
  StallGuard(double threshold_s, double grace_s) : threshold_s_(threshold_s), grace_s_(grace_s) {}
  // The loop runs at wall time `wall_s` after waiting up to `waited_s` since the previous beat; true when
  // the gap exceeds that by more than the threshold (a stall: grace begins).
  bool beat(double wall_s, double waited_s);
  // True within the grace period after the last stall.
  bool in_grace(double wall_s) const { return stalls_ > 0 && wall_s < grace_until_s_; }
  // Length of the last stall, wall seconds.
  double last_stall_s() const { return last_stall_s_; }
  std::uint64_t stalls() const { return stalls_; }

 private:
  double threshold_s_;
  double grace_s_;
  bool started_{false};
  double last_beat_s_{0.0};
  double grace_until_s_{0.0};
  double last_stall_s_{0.0};
  std::uint64_t stalls_{0};
};

// Realtime: robot frames spread over the sensor period, each robot at its own physics step of it
// (deterministic from its id), so robot processes wake one after another instead of all at once.
class FramePhases {
 public:
  explicit FramePhases(long steps_per_frame) : steps_(steps_per_frame < 1 ? 1 : steps_per_frame) {}
  // The step (0 .. steps_per_frame-1) of each period at which robot `robot_id` is sensed and sent
  // (Fibonacci hashing of the id: consecutive ids land far apart).
  long phase_of(std::uint32_t robot_id) const;
  // The ids of `robot_ids` whose phase is `step`, in the order given.
  std::vector<std::uint32_t> due_at(const std::vector<std::uint32_t>& robot_ids, long step) const;
  long steps_per_frame() const { return steps_; }

 private:
  long steps_;
};

// Before the run: wait until `want` peers are there (robots online, truth readers matched), but give up
// after `timeout_s` of wall time and start anyway.
class StartQuorum {
 public:
  enum class State {
    kMet,      // enough are there (or none are wanted)
    kWaiting,  // not yet, and time is left
    kGaveUp,   // not yet, and the timeout has passed
  };
  StartQuorum(int want, double timeout_s) : want_(want), timeout_s_(timeout_s) {}
  // Where the wait stands with `have` there after `elapsed_s` wall seconds of waiting.
  State check(int have, double elapsed_s) const {
    if (have >= want_) return State::kMet;
    return elapsed_s > timeout_s_ ? State::kGaveUp : State::kWaiting;
  }
  int want() const { return want_; }
  double timeout_s() const { return timeout_s_; }

 private:
  int want_;
  double timeout_s_;
};

// Something done at most once per wall-clock period (progress lines, health reports), or when forced.
class Periodic {
 public:
  explicit Periodic(double period_s) : period_s_(period_s) {}
  // True when the period has passed since the last time it was due (counted from wall time 0), or when
  // forced; it then counts from `wall_s` again.
  bool due(double wall_s, bool force = false) {
    if (!force && wall_s - last_s_ < period_s_) return false;
    last_s_ = wall_s;
    return true;
  }

 private:
  double period_s_;
  double last_s_{0.0};
};

}  // namespace picket::sim
