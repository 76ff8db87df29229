// ConfigError's message, built with append() only: gcc 12's -Wrestrict misfires on chains of
// operator+ with string literals at -O3 (Release)
#include "picket/config/error.hpp"

#include <utility>

namespace picket::config {
namespace {

std::string compose(const std::string& file, int line, const std::string& key, const std::string& what) {
  std::string message;
  message.reserve(file.size() + key.size() + what.size() + 32);
  message.append(file.empty() ? std::string_view("<config>") : std::string_view(file));
  if (line > 0) {
    message.append(":").append(std::to_string(line));
  }
  message.append(": ");
  if (!key.empty()) {
    message.append("key '").append(key).append("': ");
  }
  message.append(what);
  return message;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(compose(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

}  // namespace picket::config
