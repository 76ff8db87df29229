#include "picket/robot/claim_cadence.hpp"

#include <stdexcept>

namespace picket::robot {

ClaimCadence::ClaimCadence(std::uint32_t every) : every_(every) {
  if (every == 0) throw std::invalid_argument("claim cadence: every must be at least 1 frame");
}

bool ClaimCadence::due(const ClaimGist& gist) {
  ++since_;
  if (last_ && *last_ == gist && since_ < every_) return false;
  last_ = gist;
  since_ = 0;
  return true;
}

}  // namespace picket::robot
