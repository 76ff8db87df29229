// What the monitor could not write (a full disk, a folder gone): which files, how often, from when to
// when. The metrics live in memory, so the next write that works holds everything; what such a stretch
// loses is the files' updates in between (status, partial report). Said in status.json ("writes"),
// metrics.json ("writes"), report.md and the log once writing works again.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace picket::monitor {

class WriteHealth {
 public:
  // a write of `file` failed with `error` at unix time `unix_s`, sim time `sim_s`; true when it is the
  // first failure of a stretch (the caller logs it)
  bool failed(const std::string& file, const std::string& error, double unix_s, double sim_s);
  // a write worked at `unix_s`; true when it ends a stretch of failures (the caller logs summary())
  bool succeeded(double unix_s);
  bool failing() const { return failing_; }
  std::uint64_t failures() const { return failures_; }
  // {"failing", "failures", "stretches", "by_file": {file: n}, "first_failed_unix", "last_failed_unix",
  //  "first_failed_sim_s", "last_failed_sim_s", "recovered_unix", "last_error"}; null when nothing failed
  nlohmann::json json() const;
  // one sentence: what failed, when, and what that lost; empty when nothing failed
  std::string summary() const;

 private:
  bool failing_{false};
  std::uint64_t failures_{0};
  std::uint64_t stretches_{0};
  std::map<std::string, std::uint64_t> by_file_;
  double first_unix_{0.0}, last_unix_{0.0}, first_sim_{0.0}, last_sim_{0.0};
  std::optional<double> recovered_unix_;
  std::string last_error_;
};

}  // namespace picket::monitor
