// wheel commands on their way into ODE: non-finite rejected, beyond the limit clamped, stale stopped
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "picket/sim/fleet_registry.hpp"

namespace picket::sim {

enum class GateOutcome { kAccepted, kClamped, kRejected };

// the gate's answer for one command
struct GatedCommand {
  GateOutcome outcome{GateOutcome::kAccepted};  // what happened
  double left_rad_s{0.0};                        // speed to apply (only when not rejected)
  double right_rad_s{0.0};                       // speed to apply (only when not rejected)
};

// Checks one command against the wheel limit: NaN/inf -> rejected; |v| > limit -> clamped to +-limit.
GatedCommand gate_command(double left_rad_s, double right_rad_s, double max_wheel_speed_rad_s);

// why a wheel command was not applied as sent
enum class CommandIssue {
  kNoOwner,       // no live process owns the robot
  kForeign,       // not sent by the participant that owns the robot's presence (whatever session it carries)
  kWrongSession,  // from the owner's participant but another session
  kNonFinite,     // NaN or infinite speeds (from the owner)
  kClamped,       // beyond the wheel limit (from the owner): applied clamped
};

// "no_owner", "foreign", "wrong_session", "non_finite", "clamped"
std::string_view command_issue_name(CommandIssue issue);

// the verdict on one command: applied (maybe clamped) or refused, and why
struct Admission {
  bool apply{false};                  // the speeds below go to the wheels
  std::optional<CommandIssue> issue;  // what was wrong, if anything (kClamped with apply)
  GatedCommand gated;                 // the speeds to apply
};

// Admits one command for a robot whose record is `owner` (null if none): only from the participant that
// owns its presence and with its session; then the gate. Out-of-limit commands from anyone else are
// refused, not clamped.
Admission admit_command(const RobotRecord* owner, const Guid& sender_participant, std::uint64_t session,
                        double left_rad_s, double right_rad_s, double max_wheel_speed_rad_s);

// one robot's refused and clamped commands so far, as sim/truth and the run's counters count them
struct IssueTotals {
  std::uint64_t rejected{0};  // non-finite
  std::uint64_t clamped{0};   // applied clamped
  std::uint64_t foreign{0};   // not from the owner, or from the owner with another session
};

// Command issues counted per robot, issue and sender, and reported at a bounded rate: the first of a
// kind at once, then at most one summary per period (a NaN flood is one line a second, not one a command).
class CommandIssueLog {
 public:
  explicit CommandIssueLog(double period_s) : period_s_(period_s) {}
  // one report: `count` issues of one kind for one robot since the last report, by sender
  struct Report {
    std::uint32_t robot_id{0};
    CommandIssue issue{CommandIssue::kForeign};
    std::uint64_t count{0};
    std::map<std::string, std::uint64_t> senders;  // sender -> issues
  };
  // Counts one issue at time `now_s` from `sender`; returns a report when one is due now.
  std::optional<Report> count(std::uint32_t robot_id, CommandIssue issue, const std::string& sender, double now_s);
  // Reports of counted issues whose period has passed at `now_s` (call now and then: the tail of a flood).
  std::vector<Report> due(double now_s);
  // Every issue of this kind for this robot so far.
  std::uint64_t total(std::uint32_t robot_id, CommandIssue issue) const;
  // Every issue of this robot so far, by what sim/truth counts.
  IssueTotals totals(std::uint32_t robot_id) const;
  // Every issue of this kind for this robot from `sender` so far.
  std::uint64_t total_from(std::uint32_t robot_id, CommandIssue issue, const std::string& sender) const;

 private:
  struct Slot {
    bool reported_once{false};
    double last_report_s{0.0};
    Report pending;
    std::uint64_t total{0};
    std::map<std::string, std::uint64_t> totals;  // sender -> every issue so far
  };
  double period_s_;
  std::map<std::pair<std::uint32_t, CommandIssue>, Slot> slots_;
};

// the newest accepted command of one robot and the watchdog over it (times are sim time, as received)
class WheelWatchdog {
 public:
  explicit WheelWatchdog(double timeout_s) : timeout_s_(timeout_s) {}
  // Stores an accepted command received at sim time `received_s`.
  void accept(double left_rad_s, double right_rad_s, double received_s);
  // The speeds to apply at sim time `now_s`: the newest command, or zero once it is older than the
  // timeout (or none ever arrived).
  void speeds_at(double now_s, double& left_rad_s, double& right_rad_s) const;
  // True when the watchdog holds the wheels stopped at `now_s`.
  bool expired(double now_s) const;
  // Forgets the command (the process went offline): wheels stop at once.
  void clear();

 private:
  double timeout_s_;
  bool has_command_{false};
  double left_rad_s_{0.0};
  double right_rad_s_{0.0};
  double received_s_{0.0};
};

}  // namespace picket::sim
