// collision episodes: which touching pairs began touching since the previous truth frame (pure logic)
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace picket::sim {

// two bodies by name, the smaller name first
using BodyPair = std::pair<std::string, std::string>;

// the touching pairs of one truth frame and the episodes that began in it
struct ContactUpdate {
  std::vector<BodyPair> touching;  // every pair in contact since the previous frame, each once, sorted
  std::vector<BodyPair> onsets;    // those not touching in the previous frame (a collision begins), sorted
};

// Remembers which pairs touched in the previous frame, so a long contact is one collision, not one per frame.
class ContactOnsets {
 public:
  // Takes the contacts recorded since the previous call (pairs in any order, repeats allowed).
  ContactUpdate update(const std::vector<BodyPair>& contacts);

 private:
  std::set<BodyPair> touching_;
};

}  // namespace picket::sim
