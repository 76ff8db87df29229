#include "picket/sim/answer_ledger.hpp"

#include <algorithm>

namespace picket::sim {

namespace {
constexpr double kNsPerMs = 1e6;
}  // namespace

void AnswerLedger::on_published(std::uint64_t frame, std::int64_t sent_ns) {
  published_.emplace_back(frame, sent_ns);
  if (published_.size() > history_) published_.pop_front();
  ++frames_published_;
  newest_published_ = frame;
}

bool AnswerLedger::on_answer(std::uint64_t frame, std::int64_t written_ns) {
  if (frames_published_ == 0 || frame > newest_published_) {
    ++answers_unpublished_;
    return false;
  }
  if (answered_any_ && frame <= last_answered_) return false;
  last_answered_ = frame;
  answered_any_ = true;
  ++frames_answered_;
  for (const auto& [f, t] : published_) {
    if (f == frame) {
      last_latency_ms_ = static_cast<float>(static_cast<double>(written_ns - t) / kNsPerMs);
      break;
    }
  }
  return true;
}

std::vector<std::uint32_t> LockstepBarrier::missing(
    const std::vector<std::pair<std::uint32_t, const AnswerLedger*>>& robots) {
  std::vector<std::uint32_t> ids;
  for (const auto& [id, ledger] : robots) {
    if (ledger->awaiting()) ids.push_back(id);
  }
  return ids;
}

std::vector<std::uint32_t> LockstepBarrier::awaited(const std::vector<Party>& online) {
  std::vector<std::pair<std::uint32_t, const AnswerLedger*>> answering;
  std::vector<std::uint32_t> ids;
  for (const Party& p : online) {
    if (p.holds_delayed) ids.push_back(p.robot_id);
    else answering.emplace_back(p.robot_id, p.ledger);
  }
  for (std::uint32_t id : missing(answering)) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace picket::sim
