// the thesis's Algorithm 3 part one, "probability of danger": follow the nearest intruder
// (its 3.5, Fig. 12 step 4, Fig. 20)
#pragma once

#include <optional>
#include <span>
#include <string>

#include "picket/robot/colour_segmenter.hpp"

namespace picket::robot {

// Chooses which visible intruder to follow, keeping its choice from frame to frame.
//
// Rules: a sighting is a candidate when it has at least one pixel. The current target is kept
// unless another candidate is strictly nearer (the thesis switches "when another one comes
// closer"); an equal distance never switches. A candidate with pixels but no depth reading ranks
// farther than every measured one (among themselves, more pixels ranks nearer), so it is followed
// only when nothing measured is in view. With no current target the nearest candidate is taken;
// exact ties go to the earlier sighting (colour-class order). No candidate: the target is lost.
class DangerSelector {
 public:
  // Updates the choice from this frame's sightings; returns the followed name, if any.
  std::optional<std::string> update(std::span<const ColourSighting> sightings);
  // the target chosen by the last update, if any
  const std::optional<std::string>& current() const { return current_; }
  // forgets the current target
  void reset() { current_.reset(); }

 private:
  std::optional<std::string> current_;
};

}  // namespace picket::robot
