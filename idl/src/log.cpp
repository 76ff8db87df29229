#include "picket/wire/log.hpp"

#include <spdlog/sinks/stdout_sinks.h>

#include <cstdlib>

namespace picket::wire {

void init_logging(const std::string& role, std::optional<std::uint32_t> robot_id,
                  std::optional<std::string> level) {
  std::string name = role;
  if (robot_id) name += " " + std::to_string(*robot_id);
  auto logger = spdlog::stderr_logger_mt(name);
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  if (!level) {
    const char* env = std::getenv("PICKET_LOG_LEVEL");
    if (env != nullptr && *env != '\0') level = env;
  }
  logger->set_level(level ? spdlog::level::from_str(*level) : spdlog::level::info);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace picket::wire
