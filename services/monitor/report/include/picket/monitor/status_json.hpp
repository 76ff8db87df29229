// RUN_DIR/status.json: the monitor's live view for `picket status`, rewritten every second
#pragma once

#include <cstdint>
#include <map>

#include <nlohmann/json.hpp>

#include "picket/monitor/run_metrics.hpp"

namespace picket::monitor {

// {"written_unix", "sim_time_s", "rtf", "coverage", "frames", "finished", "robots": {"<id>": {"online",
// "target", "mode", "frames_answered", "last_frame_age_s", "latency_ms"}}}; `claim_age_s` holds the
// wall seconds since each robot's newest claim arrived. Unknown numbers are left out. `writes`
// (WriteHealth::json: what the monitor could not write) goes in as "writes" when not null.
nlohmann::json status_json(const RunMetrics& metrics, const std::map<std::uint32_t, double>& claim_age_s,
                           double written_unix, bool finished, const nlohmann::json& writes = nullptr);

}  // namespace picket::monitor
