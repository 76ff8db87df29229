#include "picket/sim/server_options.hpp"

#include <cmath>
#include <stdexcept>

namespace picket::sim {

namespace {

void finite_positive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0.0) throw std::invalid_argument(std::string(name) + " must be a finite number > 0");
}

}  // namespace

void validate(const ServerOptions& o) {
  finite_positive(o.rtf, "--rtf");
  if (o.rtf > 1000.0) throw std::invalid_argument("--rtf must be at most 1000");
  if (!std::isfinite(o.duration_s) || o.duration_s < 0.0) {
    throw std::invalid_argument("--duration must be a finite number >= 0");
  }
  finite_positive(o.wait_robots_timeout_s, "--wait-robots-timeout");
  finite_positive(o.wait_truth_readers_timeout_s, "--wait-truth-readers-timeout");
  finite_positive(o.lockstep_timeout_s, "--lockstep-timeout");
  finite_positive(o.progress_period_s, "--progress-period");
  if (o.sensor_threads > 64) throw std::invalid_argument("--sensor-threads must be 0..64");
  if (o.wait_robots < 0 || o.wait_robots > 10'000) throw std::invalid_argument("--wait-robots must be 0..10000");
  if (o.wait_truth_readers < 0 || o.wait_truth_readers > 1'000) {
    throw std::invalid_argument("--wait-truth-readers must be 0..1000");
  }
}

}  // namespace picket::sim
