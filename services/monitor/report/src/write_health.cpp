#include "picket/monitor/write_health.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace picket::monitor {

bool WriteHealth::failed(const std::string& file, const std::string& error, double unix_s, double sim_s) {
  const bool first = !failing_;
  if (first) {
    ++stretches_;
    if (stretches_ == 1) {
      first_unix_ = unix_s;
      first_sim_ = sim_s;
    }
  }
  failing_ = true;
  ++failures_;
  ++by_file_[file];
  last_unix_ = unix_s;
  if (std::isfinite(sim_s)) last_sim_ = sim_s;
  last_error_ = error;
  return first;
}

bool WriteHealth::succeeded(double unix_s) {
  if (!failing_) return false;
  failing_ = false;
  recovered_unix_ = unix_s;
  return true;
}

nlohmann::json WriteHealth::json() const {
  if (failures_ == 0) return nullptr;
  nlohmann::json out = {{"failing", failing_},
                        {"failures", failures_},
                        {"stretches", stretches_},
                        {"by_file", by_file_},
                        {"first_failed_unix", first_unix_},
                        {"last_failed_unix", last_unix_},
                        {"last_error", last_error_}};
  if (std::isfinite(first_sim_)) out["first_failed_sim_s"] = first_sim_;
  if (std::isfinite(last_sim_)) out["last_failed_sim_s"] = last_sim_;
  if (recovered_unix_) out["recovered_unix"] = *recovered_unix_;
  return out;
}

std::string WriteHealth::summary() const {
  if (failures_ == 0) return {};
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << failures_ << " writes failed (";
  bool first = true;
  for (const auto& [f, n] : by_file_) {
    o << (first ? "" : ", ") << f << " " << n;
    first = false;
  }
  o << ") in " << stretches_ << " stretch(es), sim " << first_sim_ << "-" << last_sim_ << " s, ";
  if (recovered_unix_ && !failing_) {
    o << "writing again " << *recovered_unix_ - first_unix_ << " s after the first failure";
  } else {
    o << "still failing";
  }
  o << "; last error: " << last_error_
    << ". The metrics were kept in memory: what was lost is these files' updates while failing (and the "
       "monitor's log lines of that time)";
  return o.str();
}

}  // namespace picket::monitor
