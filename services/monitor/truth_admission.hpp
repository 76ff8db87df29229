// One truth sample's way into the run, the same live (DDS) and replayed (MCAP): which simulator's truth is
// believed (TruthSource), a restart beginning a new segment of the run's metrics, refusals counted, and the
// sample put on the run's timeline (to_run_frame). Live and replay differ only in how they know who wrote
// a sample and whether the believed writer is still there; they pass that in.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "picket/monitor/run_metrics.hpp"
#include "picket/monitor/truth_source.hpp"
#include "sim.h"

namespace picket::monitor {

// the simulator whose truth is believed
struct BelievedSim {
  std::uint64_t key{0};                   // its writer: a DDS publication handle live, a channel id replayed (0: none)
  std::optional<WriterKey> participant;   // its participant (whose events are believed)
};

// who wrote one truth sample
struct TruthWriter {
  std::uint64_t key{0};                  // publication handle (live) or channel id (replay); never 0
  std::optional<WriterKey> writer;       // its GUID; nullopt when it was gone before it could be asked
  std::optional<WriterKey> participant;  // its participant's GUID
};

// a truth sample admitted
struct AdmittedTruth {
  TruthFrame frame;          // on the run's timeline
  bool new_segment{false};   // the first truth of a simulator (the run's first, or after a restart)
};

// Decides on `msg` from `from`, heard at `now_s` (wall, or the recording's log time).
// `believed_still_there` is asked only for a writer other than the believed one: whether the believed
// writer is still matched (live) or heard later (replay). `events_refused`: refused sim/events samples,
// counted with the refused truth into the metrics. Logs refusals (the first and every 1000th) and restarts.
std::optional<AdmittedTruth> admit_truth_sample(TruthSource& source, BelievedSim& believed, RunMetrics& metrics,
                                                const picket_msg_WorldTruth& msg, const TruthWriter& from,
                                                double now_s, const std::function<bool()>& believed_still_there,
                                                std::uint64_t events_refused);

}  // namespace picket::monitor
