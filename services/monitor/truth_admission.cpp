#include "truth_admission.hpp"

#include <spdlog/spdlog.h>

#include "picket/wire/participant.hpp"
#include "wire_convert.hpp"

namespace picket::monitor {

std::optional<AdmittedTruth> admit_truth_sample(TruthSource& source, BelievedSim& believed, RunMetrics& metrics,
                                                const picket_msg_WorldTruth& msg, const TruthWriter& from,
                                                double now_s, const std::function<bool()>& believed_still_there,
                                                std::uint64_t events_refused) {
  const double t_s = static_cast<double>(msg.sim_time_ns) * 1e-9;
  if (!from.writer) {
    // its writer is gone before it could be asked: only the believed sim's last frames may still be read
    if (believed.key == 0 || from.key != believed.key) return std::nullopt;
    return AdmittedTruth{to_run_frame(msg, source.map_frame(msg.frame), source.map_time(t_s)), false};
  }
  const bool believed_matched = believed.key != 0 && from.key != believed.key && believed_still_there();
  const TruthSource::Admission a = source.admit(*from.writer, msg.frame, t_s, now_s, believed_matched);
  metrics.set_truth_refused(source.refused_total() + events_refused);
  if (a.verdict == TruthSource::Verdict::kRefuse) {
    const std::uint64_t n = source.refused_total();
    if (n == 1 || n % 1000 == 0) {
      spdlog::warn("truth: {} samples refused from a writer other than the simulator's (writer {}); not counted", n,
                   wire::guid_text(*from.writer));
    }
    return std::nullopt;
  }
  const bool new_segment = a.verdict == TruthSource::Verdict::kNewSegment;
  if (new_segment) {
    believed.key = from.key;
    believed.participant = from.participant;
    const TruthSegment& seg = source.segments().back();
    metrics.begin_segment(seg);
    if (seg.index > 0) {
      spdlog::warn("the simulator restarted (new truth writer {}): segment {} begins at sim time {:.2f} s of the run "
                   "(its own {:.2f} s), frame {}",
                   wire::guid_text(*from.writer), seg.index, seg.start_t_s, seg.start_t_s - seg.time_offset_s,
                   seg.first_frame);
    }
  }
  return AdmittedTruth{to_run_frame(msg, a.frame, a.t_s), new_segment};
}

}  // namespace picket::monitor
