// ConfigError: one message shape for every problem in a configuration file, "file:line: key 'k': what"
#pragma once

#include <stdexcept>
#include <string>

namespace picket::config {

// a configuration that cannot be used: names the file, the line (1-based, 0 if unknown) and the key
class ConfigError : public std::runtime_error {
 public:
  // `file`: the file or label; `line`: 1-based, 0 when unknown; `key`: dotted path, may be empty
  ConfigError(std::string file, int line, std::string key, const std::string& what);
  // the file or label the problem is in
  const std::string& file() const { return file_; }
  // 1-based line, 0 when unknown
  int line() const { return line_; }
  // dotted key path ("physics.step_s"), empty for file-level problems
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace picket::config
