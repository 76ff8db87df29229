// picket-monitor --replay run.mcap: the report regenerated from a recording (picket-record) instead of
// DDS. The same conversions (wire_convert), the same judges (TruthSource for the simulator's truth,
// ClaimOwnership for claims) and the same RunMetrics and report writers as a live run; what DDS told the
// live monitor about who wrote a sample comes from each MCAP channel's writer and participant GUIDs, and
// "still matched" is read as "still heard from later in the file".
#pragma once

#include <filesystem>
#include <string>

#include "monitor_node.hpp"

namespace picket::monitor {

// Replays `file` into options.out_dir (metrics.json, timeseries.json, report.md); false when a file could
// not be written. Throws on a file that is not a readable recording.
bool replay_recording(const MonitorOptions& options, const std::filesystem::path& file);

}  // namespace picket::monitor
