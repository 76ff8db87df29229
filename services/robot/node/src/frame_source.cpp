// the robot's frame-source pin (see frame_source.hpp)
#include "picket/robot/frame_source.hpp"

#include <numeric>

namespace picket::robot {

std::string_view source_refusal_name(SourceRefusal r) {
  switch (r) {
    case SourceRefusal::kNotTheSim: return "not_the_sim";
    case SourceRefusal::kBeforeSim: return "before_sim";
    case SourceRefusal::kUnknownWriter: return "unknown_writer";
    case SourceRefusal::kForeignEvent: return "foreign_event";
  }
  return "?";
}

PinChange FrameSource::on_spawn_event(const ParticipantGuid& sender, bool pinned_alive) {
  if (!sim_) {
    sim_ = sender;
    ++sessions_;
    return PinChange::kFirst;
  }
  if (*sim_ == sender) return PinChange::kSame;
  if (pinned_alive) {
    count(SourceRefusal::kForeignEvent);
    if (!candidate_) candidate_ = sender;
    return PinChange::kRefused;
  }
  sim_ = sender;
  candidate_.reset();
  ++sessions_;
  return PinChange::kNewSim;
}

std::optional<PinChange> FrameSource::promote_candidate(bool pinned_alive) {
  if (!candidate_ || pinned_alive) return std::nullopt;
  sim_ = candidate_;
  candidate_.reset();
  ++sessions_;
  return PinChange::kNewSim;
}

std::optional<SourceRefusal> FrameSource::judge_event(const std::optional<ParticipantGuid>& sender,
                                                      bool pinned_alive) {
  if (!sender) {
    count(SourceRefusal::kUnknownWriter);
    return SourceRefusal::kUnknownWriter;
  }
  if (!sim_ || *sender == *sim_ || !pinned_alive) return std::nullopt;
  count(SourceRefusal::kForeignEvent);
  return SourceRefusal::kForeignEvent;
}

std::optional<SourceRefusal> FrameSource::judge_frame(const std::optional<ParticipantGuid>& sender) {
  std::optional<SourceRefusal> why;
  if (!sender) {
    why = SourceRefusal::kUnknownWriter;
  } else if (!sim_) {
    why = SourceRefusal::kBeforeSim;
  } else if (*sender != *sim_) {
    why = SourceRefusal::kNotTheSim;
  }
  if (why) count(*why);
  return why;
}

std::uint64_t FrameSource::refused_total() const {
  return std::accumulate(refused_.begin(), refused_.end(), std::uint64_t{0});
}

std::string_view sample_kind_name(SampleKind k) {
  switch (k) {
    case SampleKind::kSonar: return "sonar";
    case SampleKind::kRgbd: return "rgbd";
    case SampleKind::kEvent: return "event";
  }
  return "?";
}

std::optional<std::uint64_t> RefusalLog::note(SourceRefusal r, SampleKind kind, double now_s) {
  const std::size_t i = static_cast<std::size_t>(r) * kSampleKindCount + static_cast<std::size_t>(kind);
  ++pending_[i];
  if (now_s - last_[i] < period_s_) return std::nullopt;
  last_[i] = now_s;
  const std::uint64_t n = pending_[i];
  pending_[i] = 0;
  return n;
}

}  // namespace picket::robot
