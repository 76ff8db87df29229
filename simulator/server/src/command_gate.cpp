#include "picket/sim/command_gate.hpp"

#include <algorithm>
#include <cmath>

namespace picket::sim {

GatedCommand gate_command(double left_rad_s, double right_rad_s, double max_wheel_speed_rad_s) {
  GatedCommand g;
  if (!std::isfinite(left_rad_s) || !std::isfinite(right_rad_s)) {
    g.outcome = GateOutcome::kRejected;
    return g;
  }
  g.left_rad_s = std::clamp(left_rad_s, -max_wheel_speed_rad_s, max_wheel_speed_rad_s);
  g.right_rad_s = std::clamp(right_rad_s, -max_wheel_speed_rad_s, max_wheel_speed_rad_s);
  const bool clamped = g.left_rad_s != left_rad_s || g.right_rad_s != right_rad_s;
  g.outcome = clamped ? GateOutcome::kClamped : GateOutcome::kAccepted;
  return g;
}

std::string_view command_issue_name(CommandIssue issue) {
  switch (issue) {
    case CommandIssue::kNoOwner: return "no_owner";
    case CommandIssue::kForeign: return "foreign";
    case CommandIssue::kWrongSession: return "wrong_session";
    case CommandIssue::kNonFinite: return "non_finite";
    case CommandIssue::kClamped: return "clamped";
  }
  return "unknown";
}

Admission admit_command(const RobotRecord* owner, const Guid& sender_participant, std::uint64_t session,
                        double left_rad_s, double right_rad_s, double max_wheel_speed_rad_s) {
  Admission a;
  if (owner == nullptr || !owner->online) {
    a.issue = CommandIssue::kNoOwner;
    return a;
  }
  if (sender_participant != owner->owner_participant) {
    a.issue = CommandIssue::kForeign;
    return a;
  }
  if (session != owner->session) {
    a.issue = CommandIssue::kWrongSession;
    return a;
  }
  a.gated = gate_command(left_rad_s, right_rad_s, max_wheel_speed_rad_s);
  if (a.gated.outcome == GateOutcome::kRejected) {
    a.issue = CommandIssue::kNonFinite;
    return a;
  }
  a.apply = true;
  if (a.gated.outcome == GateOutcome::kClamped) a.issue = CommandIssue::kClamped;
  return a;
}

std::optional<CommandIssueLog::Report> CommandIssueLog::count(std::uint32_t robot_id, CommandIssue issue,
                                                              const std::string& sender, double now_s) {
  Slot& slot = slots_[{robot_id, issue}];
  ++slot.total;
  ++slot.totals[sender];
  slot.pending.robot_id = robot_id;
  slot.pending.issue = issue;
  ++slot.pending.count;
  ++slot.pending.senders[sender];
  if (slot.reported_once && now_s - slot.last_report_s < period_s_) return std::nullopt;
  slot.reported_once = true;
  slot.last_report_s = now_s;
  Report r = std::move(slot.pending);
  slot.pending = Report{};
  return r;
}

std::vector<CommandIssueLog::Report> CommandIssueLog::due(double now_s) {
  std::vector<Report> reports;
  for (auto& [key, slot] : slots_) {
    if (slot.pending.count == 0 || now_s - slot.last_report_s < period_s_) continue;
    slot.last_report_s = now_s;
    reports.push_back(std::move(slot.pending));
    slot.pending = Report{};
  }
  return reports;
}

std::uint64_t CommandIssueLog::total(std::uint32_t robot_id, CommandIssue issue) const {
  auto it = slots_.find({robot_id, issue});
  return it == slots_.end() ? 0 : it->second.total;
}

IssueTotals CommandIssueLog::totals(std::uint32_t robot_id) const {
  return {total(robot_id, CommandIssue::kNonFinite), total(robot_id, CommandIssue::kClamped),
          total(robot_id, CommandIssue::kForeign) + total(robot_id, CommandIssue::kWrongSession)};
}

std::uint64_t CommandIssueLog::total_from(std::uint32_t robot_id, CommandIssue issue, const std::string& sender) const {
  auto it = slots_.find({robot_id, issue});
  if (it == slots_.end()) return 0;
  auto s = it->second.totals.find(sender);
  return s == it->second.totals.end() ? 0 : s->second;
}

void WheelWatchdog::accept(double left_rad_s, double right_rad_s, double received_s) {
  has_command_ = true;
  left_rad_s_ = left_rad_s;
  right_rad_s_ = right_rad_s;
  received_s_ = received_s;
}

bool WheelWatchdog::expired(double now_s) const { return !has_command_ || now_s - received_s_ > timeout_s_; }

void WheelWatchdog::speeds_at(double now_s, double& left_rad_s, double& right_rad_s) const {
  if (expired(now_s)) {
    left_rad_s = 0.0;
    right_rad_s = 0.0;
    return;
  }
  left_rad_s = left_rad_s_;
  right_rad_s = right_rad_s_;
}

void WheelWatchdog::clear() { has_command_ = false; }

}  // namespace picket::sim
