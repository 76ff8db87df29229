// order statistics over samples
#pragma once

#include <vector>

namespace picket::monitor {

// The p-th percentile (0..100) of `values` with linear interpolation between closest ranks
// (numpy's default): rank = p/100 * (n-1). NaN when `values` is empty.
double percentile(std::vector<double> values, double p);

}  // namespace picket::monitor
