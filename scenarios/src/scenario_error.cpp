// ScenarioError: one message shape for every problem, "file:line: key 'k': what"
#include "picket/scenario/scenario.hpp"

#include <utility>

namespace picket::scenario {
namespace {

std::string compose(const std::string& file, int line, const std::string& key, const std::string& what) {
  std::string message = file.empty() ? std::string("<scenario>") : file;
  if (line > 0) {
    message += ":" + std::to_string(line);
  }
  message += ": ";
  if (!key.empty()) {
    message += "key '" + key + "': ";
  }
  return message + what;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, std::string key, const std::string& what)
    : std::runtime_error(compose(file, line, key, what)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

}  // namespace picket::scenario
