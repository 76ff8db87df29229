#include "picket/sim/run_report.hpp"

#include <cstdio>

namespace picket::sim {

namespace {

std::string senders_text(const std::map<std::string, std::uint64_t>& senders) {
  std::string out;
  for (const auto& [who, n] : senders) out += (out.empty() ? "" : ", ") + who + " x" + std::to_string(n);
  return out;
}

}  // namespace

std::string issue_detail(const CommandIssueLog::Report& r, const std::optional<QuotedCommand>& first,
                         double max_wheel_speed_rad_s) {
  char buf[160];
  std::string detail;
  if (r.issue == CommandIssue::kNonFinite && first) {
    std::snprintf(buf, sizeof buf, "non-finite command (%g, %g) for frame %llu rejected", first->left_rad_s,
                  first->right_rad_s, static_cast<unsigned long long>(first->answers_frame));
    detail = buf;
  } else if (r.issue == CommandIssue::kClamped && first) {
    std::snprintf(buf, sizeof buf, "command (%g, %g) clamped to +-%g rad/s", first->left_rad_s, first->right_rad_s,
                  max_wheel_speed_rad_s);
    detail = buf;
  } else {
    detail = std::to_string(r.count) + " command(s) " + std::string(command_issue_name(r.issue)) +
             (r.issue == CommandIssue::kClamped ? " (clamped)" : " (refused)");
  }
  return detail + "; from " + senders_text(r.senders);
}

std::optional<HealthNote> HealthLedger::ode_messages(const std::vector<std::string>& messages) {
  if (messages.empty()) return std::nullopt;
  return HealthNote{"ode", std::to_string(messages.size()) + " ODE message(s); last: " + messages.back()};
}

std::optional<HealthNote> HealthLedger::failed_writes(const std::string& topic, std::uint64_t failed_total,
                                                      std::string_view last_error) {
  std::uint64_t& seen = reported_failed_writes_[topic];
  if (failed_total <= seen) return std::nullopt;
  const std::uint64_t n = failed_total - seen;
  seen = failed_total;
  return HealthNote{"writes:" + topic, std::to_string(n) + " write(s) failed on " + topic + " (last " +
                                           std::string(last_error) + ")"};
}

std::optional<HealthNote> HealthLedger::dropped_contacts(std::uint64_t dropped_total) {
  if (dropped_total <= reported_dropped_contacts_) return std::nullopt;
  const std::uint64_t n = dropped_total - reported_dropped_contacts_;
  reported_dropped_contacts_ = dropped_total;
  return HealthNote{"contacts", std::to_string(n) + " contact record(s) dropped (nobody took them)"};
}

void HealthLedger::on_resync(double behind_s) {
  if (behind_s <= 0.0) return;
  ++resyncs_;
  dropped_wall_s_ += behind_s;
}

std::optional<HealthNote> HealthLedger::take_resyncs() {
  if (resyncs_ == 0) return std::nullopt;
  HealthNote note{"realtime", "behind realtime " + std::to_string(resyncs_) + " time(s), " +
                                  std::to_string(dropped_wall_s_) + " s not caught up (resumed from now)"};
  resyncs_ = 0;
  dropped_wall_s_ = 0.0;
  return note;
}

FrameCounts ProgressMeter::since_last(const FrameCounts& totals) {
  const FrameCounts delta{totals.sent - last_.sent, totals.answered - last_.answered};
  last_ = totals;
  return delta;
}

}  // namespace picket::sim
