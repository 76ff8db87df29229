// one logger per process, with the process role (and robot id) in every line
#pragma once

#include <spdlog/spdlog.h>

#include <cstdint>
#include <optional>
#include <string>

namespace picket::wire {

// Sets the default spdlog logger: stderr, "[time] [picket-robot 3] [info] message"; level from
// PICKET_LOG_LEVEL (trace|debug|info|warn|error) unless `level` is given.
void init_logging(const std::string& role, std::optional<std::uint32_t> robot_id = std::nullopt,
                  std::optional<std::string> level = std::nullopt);

}  // namespace picket::wire
