#include "picket/sim/contact_onsets.hpp"

namespace picket::sim {

ContactUpdate ContactOnsets::update(const std::vector<BodyPair>& contacts) {
  std::set<BodyPair> now;
  for (const BodyPair& c : contacts) {
    now.insert(c.first <= c.second ? c : BodyPair{c.second, c.first});
  }
  ContactUpdate u;
  u.touching = std::vector<BodyPair>(now.begin(), now.end());
  for (const BodyPair& p : now) {
    if (touching_.count(p) == 0) u.onsets.push_back(p);
  }
  touching_ = std::move(now);
  return u;
}

}  // namespace picket::sim
