#include "picket/monitor/truth_source.hpp"

#include <algorithm>
#include <cmath>

namespace picket::monitor {

TruthSource::TruthSource(double silence_s, double period_s)
    : silence_s_(std::isfinite(silence_s) && silence_s > 0.0 ? silence_s : 2.0),
      period_s_(std::isfinite(period_s) && period_s > 0.0 ? period_s : 0.064) {}

const TruthSegment& TruthSource::current() const {
  static const TruthSegment kNone{};
  return segments_.empty() ? kNone : segments_.back();
}

std::uint64_t TruthSource::refused_total() const {
  std::uint64_t n = 0;
  for (const auto& [w, c] : refused_) n += c;
  return n;
}

TruthSource::Admission TruthSource::admit(const WriterKey& writer, std::uint64_t frame, double t_s, double now_s,
                                            bool believed_matched) {
  if (!std::isfinite(t_s)) t_s = 0.0;  // the metrics refuse the frame's content; the timeline stays finite
  if (!segments_.empty() && writer == segments_.back().writer) {
    last_heard_s_ = now_s;
    const TruthSegment& s = segments_.back();
    Admission a{Verdict::kAccept, frame + s.frame_offset, t_s + s.time_offset_s};
    if (a.frame > last_frame_) {
      last_frame_ = a.frame;
      last_t_s_ = a.t_s;
    }
    return a;
  }
  if (!segments_.empty() && (believed_matched || (last_heard_s_ && now_s - *last_heard_s_ < silence_s_))) {
    ++refused_[writer];
    return Admission{};
  }
  TruthSegment s;
  s.index = segments_.size();
  s.writer = writer;
  s.started_wall_s = now_s;
  if (!segments_.empty()) {
    // after everything of the old writer, one sensor period later, whatever the new one counts from
    const std::uint64_t next_frame = last_frame_ + 1;
    const double next_t = last_t_s_ + period_s_;
    s.frame_offset = next_frame > frame ? next_frame - frame : 0;
    s.time_offset_s = std::max(0.0, next_t - t_s);
  }
  s.first_frame = frame + s.frame_offset;
  s.start_t_s = t_s + s.time_offset_s;
  segments_.push_back(s);
  last_heard_s_ = now_s;
  last_frame_ = s.first_frame;
  last_t_s_ = s.start_t_s;
  return Admission{Verdict::kNewSegment, s.first_frame, s.start_t_s};
}

}  // namespace picket::monitor
