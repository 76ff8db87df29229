#include "picket/monitor/percentile.hpp"

#include <algorithm>
#include <cmath>

#include "picket/monitor/truth_frame.hpp"

namespace picket::monitor {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(rank));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  const double frac = rank - static_cast<double>(lower);
  return values[lower] + frac * (values[upper] - values[lower]);
}

}  // namespace picket::monitor
