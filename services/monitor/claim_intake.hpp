// fleet/telemetry (every robot's claim of every frame) read on a thread of its own, so no claim is lost
// while the main loop draws video; each claim is credited only when it comes from the participant that owns that robot's presence on
// fleet/robots, and only when within bounds; the rest is counted per reason
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "fleet.h"
#include "picket/common/claim_gate.hpp"
#include "picket/monitor/truth_frame.hpp"
#include "picket/wire/participant.hpp"

namespace picket::monitor {

using common::ClaimOwnership;
using common::ParticipantKey;

class ClaimIntake {
 public:
  // what arrived since the last take()
  struct Batch {
    std::vector<ClaimSample> credited;                         // claims to count
    std::vector<std::pair<std::uint32_t, std::string>> refused;  // robot id claimed, reason
  };

  // Creates the claim and presence readers on `participant` and starts reading; throws on a setup error.
  explicit ClaimIntake(const wire::Participant& participant);
  ~ClaimIntake();
  ClaimIntake(const ClaimIntake&) = delete;
  ClaimIntake& operator=(const ClaimIntake&) = delete;

  // Everything gathered since the last call.
  Batch take();
  // Reads once more what is there, then stops the thread (idempotent).
  void stop();

 private:
  struct Waiting {
    ClaimSample claim;
    ParticipantKey sender;
    std::chrono::steady_clock::time_point since;
  };
  void run();
  void poll();
  void drain_presence();
  void drain_claims();
  void judge_waiting(bool expire_all);
  std::optional<ParticipantKey> sender_of(dds_entity_t reader, dds_instance_handle_t publication);

  // who owns each id (whose claims count); its filter on claims_ runs on Cyclone's threads: declared first
  common::ClaimGate gate_{false};
  wire::Reader<picket_msg_RobotPresence> presence_;
  wire::Reader<picket_msg_Claim> claims_;
  std::map<dds_instance_handle_t, ParticipantKey> senders_;      // writer -> participant, cached
  std::deque<Waiting> waiting_;  // claims from a robot whose presence has not arrived yet

  std::mutex mutex_;
  Batch batch_;
  std::atomic<bool> stopping_{false};
  std::thread worker_;
};

}  // namespace picket::monitor
