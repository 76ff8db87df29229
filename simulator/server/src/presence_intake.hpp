// fleet/robots as the server reads it (the thin wire side of the presence desk): every presence sample
// waiting, with the DDS identity of its writer, in robot-id order; and which presence writers are still
// matched (a process whose writer is gone has lost its liveliness)
#pragma once

#include <vector>

#include "picket/sim/presence_desk.hpp"
#include "picket/wire/participant.hpp"

namespace picket::sim {

class PresenceIntake {
 public:
  explicit PresenceIntake(const wire::Participant& participant);
  // Also signals `waitset` when a presence sample arrives.
  void attach_to(dds_entity_t waitset) const { reader_.attach_to(waitset); }
  // Every announcement waiting, in robot-id order; samples whose writer is gone already are dropped.
  std::vector<Announcement> take();
  // The presence writers matched now.
  std::vector<Guid> live_writers() const;

 private:
  wire::Reader<picket_msg_RobotPresence> reader_;
};

}  // namespace picket::sim
