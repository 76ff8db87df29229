// wire samples (generated C structs) -> the monitor's plain structs
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "fleet.h"
#include "picket/monitor/mosaic.hpp"
#include "picket/monitor/truth_frame.hpp"
#include "sensors.h"
#include "sim.h"

namespace picket::monitor {

// A WorldTruth as a TruthFrame.
TruthFrame to_truth_frame(const picket_msg_WorldTruth& msg);
// A WorldTruth as a TruthFrame on the run's timeline: frame `run_frame` at `run_t_s` (what TruthSource
// admitted it as; a restarted sim counts from zero again), its robots' last answered frames moved alike.
// The one mapping the live monitor and the replay share.
TruthFrame to_run_frame(const picket_msg_WorldTruth& msg, std::uint64_t run_frame, double run_t_s);
// the most sightings and the longest name a credited claim may carry
inline constexpr std::size_t kMaxClaimSightings = 64;
inline constexpr std::size_t kMaxClaimString = 64;
// Why a claim is refused before it is read ("too_many_sightings", "string_too_long"), nullopt when in bounds.
std::optional<std::string> claim_out_of_bounds(const picket_msg_Claim& msg);
// A Claim as a ClaimSample.
ClaimSample to_claim(const picket_msg_Claim& msg);
// A SimEvent as an EventSample.
EventSample to_event(const picket_msg_SimEvent& msg);
// An RgbdFrame's colour image (empty when it is not RGB8 or its size does not add up).
CameraImage to_camera_image(const picket_msg_RgbdFrame& msg);
// A SonarScan's 8 ranges.
std::array<float, 8> to_sonar_ranges(const picket_msg_SonarScan& msg);

}  // namespace picket::monitor
