// what the server tells its log and sim/events about the run (pure logic): the text of a command-issue
// report, health notes for counters that grew since the last report, and progress deltas
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "picket/sim/command_gate.hpp"

namespace picket::sim {

// the command a first report quotes
struct QuotedCommand {
  double left_rad_s{0.0};
  double right_rad_s{0.0};
  std::uint64_t answers_frame{0};
};

// The detail of one command-issue report: the quoted command for the first of a kind (non-finite or
// clamped), else the count since the last report; then "; from SENDER xN, ...".
std::string issue_detail(const CommandIssueLog::Report& report, const std::optional<QuotedCommand>& first,
                         double max_wheel_speed_rad_s);

// one health line: what it is about ("ode", "writes:<topic>", "contacts", "realtime") and what happened
struct HealthNote {
  std::string subject;
  std::string detail;
  bool operator==(const HealthNote&) const = default;
};

// The server's health counters, reported only when they grew since the last report.
class HealthLedger {
 public:
  // ODE's messages taken since the last report: one note with their number and the last one.
  static std::optional<HealthNote> ode_messages(const std::vector<std::string>& messages);
  // A writer's failed writes so far (`last_error`: the name of its last failure's return code).
  std::optional<HealthNote> failed_writes(const std::string& topic, std::uint64_t failed_total,
                                          std::string_view last_error);
  // The world's dropped contact records so far.
  std::optional<HealthNote> dropped_contacts(std::uint64_t dropped_total);
  // Realtime gave up `behind_s` wall seconds of catching up (resumed from now).
  void on_resync(double behind_s);
  // The resyncs since the last call, if any (then counted from zero again).
  std::optional<HealthNote> take_resyncs();

 private:
  std::map<std::string, std::uint64_t> reported_failed_writes_;  // topic -> failed writes already reported
  std::uint64_t reported_dropped_contacts_{0};
  std::uint64_t resyncs_{0};     // realtime resyncs since the last report
  double dropped_wall_s_{0.0};  // wall seconds they gave up
};

// sensor frames published and answered, over every robot
struct FrameCounts {
  std::uint64_t sent{0};
  std::uint64_t answered{0};
  bool operator==(const FrameCounts&) const = default;
};

// Progress lines count the frames since the previous line, not since the start.
class ProgressMeter {
 public:
  // The frames since the previous call, given the totals now.
  FrameCounts since_last(const FrameCounts& totals);

 private:
  FrameCounts last_;
};

}  // namespace picket::sim
