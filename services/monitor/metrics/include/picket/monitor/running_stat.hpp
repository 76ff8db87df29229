// running min / max / mean of finite values (non-finite ones are skipped)
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "picket/monitor/truth_frame.hpp"

namespace picket::monitor {

struct RunningStat {
  std::size_t n{0};
  double sum{0.0};
  double min{kNaN};
  double max{kNaN};
  void add(double v) {
    if (!std::isfinite(v)) return;
    min = n == 0 ? v : std::min(min, v);
    max = n == 0 ? v : std::max(max, v);
    sum += v;
    ++n;
  }
  double mean() const { return n == 0 ? kNaN : sum / static_cast<double>(n); }
};

}  // namespace picket::monitor
