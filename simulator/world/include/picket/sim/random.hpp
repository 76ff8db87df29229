// the simulator's name for picket's one random stream (picket/scenario/random.hpp)
#pragma once

#include <picket/scenario/random.hpp>

namespace picket::sim {

using RandomStream = scenario::SplitMix64;
using scenario::derive_seed;

}  // namespace picket::sim
