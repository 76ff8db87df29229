// which sensor frames a robot was sent and answered, how late, and the lockstep barrier over them
// (pure logic; times are the machine's clock in ns, comparable to a sample's source timestamp)
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace picket::sim {

// one robot's frames: published, answered, late, and the newest sensor-to-command latency
class AnswerLedger {
 public:
  static constexpr std::size_t kDefaultHistory = 256;  // frames whose publish time is remembered
  explicit AnswerLedger(std::size_t history = kDefaultHistory) : history_(history) {}

  // Frame `frame` was sent at `sent_ns` (read before the write).
  void on_published(std::uint64_t frame, std::int64_t sent_ns);
  // An answer to `frame`, written at `written_ns`; it counts (true) when it answers a newer frame than
  // any answer before, and then sets the latency if that frame's send time is still remembered. An
  // answer to a frame this sim never sent this robot (beyond the newest it published: the robot's last
  // word to a simulator before a restart, its failsafe zero naming an old frame) does not count: taken
  // as the newest answer it made every real answer look old until the new sim's frames passed it (a
  // robot "silent" for 75 s after a sim restart).
  bool on_answer(std::uint64_t frame, std::int64_t written_ns);
  // The newest frame was stepped without its answer (lockstep timeout).
  void on_late() { ++frames_late_; }
  // True when a frame was sent and neither it nor a later one has been answered.
  bool awaiting() const { return frames_published_ > 0 && (!answered_any_ || last_answered_ < newest_published_); }

  std::uint64_t frames_published() const { return frames_published_; }
  std::uint64_t frames_answered() const { return frames_answered_; }
  std::uint64_t frames_late() const { return frames_late_; }
  // answers to frames this sim never sent the robot (not counted)
  std::uint64_t answers_unpublished() const { return answers_unpublished_; }
  std::uint64_t last_answered_frame() const { return last_answered_; }
  bool answered_any() const { return answered_any_; }
  // Sensor publish to the command's write of the newest answer, ms; NaN before any.
  float last_latency_ms() const { return last_latency_ms_; }

 private:
  std::size_t history_;
  std::deque<std::pair<std::uint64_t, std::int64_t>> published_;  // frame -> send time, oldest first
  std::uint64_t frames_published_{0};
  std::uint64_t newest_published_{0};
  std::uint64_t frames_answered_{0};
  std::uint64_t frames_late_{0};
  std::uint64_t answers_unpublished_{0};
  std::uint64_t last_answered_{0};
  bool answered_any_{false};
  float last_latency_ms_{std::numeric_limits<float>::quiet_NaN()};
};

// lockstep: a frame waits until every online robot answered its newest frame, or a wall-clock timeout
class LockstepBarrier {
 public:
  explicit LockstepBarrier(double timeout_s) : timeout_s_(timeout_s) {}
  // Starts waiting at wall time `now_s`.
  void open(double now_s) { deadline_s_ = now_s + timeout_s_; }
  // Wall seconds left before the timeout (<= 0: expired).
  double remaining_s(double now_s) const { return deadline_s_ - now_s; }
  bool expired(double now_s) const { return now_s >= deadline_s_; }
  // The ids of `robots` (id, ledger) that still owe an answer, in the order given.
  static std::vector<std::uint32_t> missing(const std::vector<std::pair<std::uint32_t, const AnswerLedger*>>& robots);

  // an online robot as the barrier sees it
  struct Party {
    std::uint32_t robot_id{0};
    const AnswerLedger* ledger{nullptr};
    bool holds_delayed{false};  // a frame held back by injected latency is still to be sent to it
  };
  // The ids the frame still waits for, ascending: those owing an answer to their newest frame, and those
  // owed a held frame (their answer can only come after it).
  static std::vector<std::uint32_t> awaited(const std::vector<Party>& online);

 private:
  double timeout_s_;
  double deadline_s_{0.0};
};

}  // namespace picket::sim
