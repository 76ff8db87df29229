#include "claim_intake.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>

#include "wire_convert.hpp"

namespace picket::monitor {
namespace {

using Clock = std::chrono::steady_clock;

// how long the thread waits for a claim before it looks at presence again
constexpr dds_duration_t kWait = DDS_MSECS(20);
// samples taken per call
constexpr std::size_t kTake = 64;
// a claim whose robot has announced no presence yet waits this long for it
constexpr auto kPresenceGrace = std::chrono::seconds(2);
// the most claims kept waiting for a presence
constexpr std::size_t kMaxWaiting = 4096;
// at most one refusal line per this long
constexpr auto kLogEvery = std::chrono::seconds(2);

}  // namespace

ClaimIntake::ClaimIntake(const wire::Participant& p)
    : presence_(p, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence),
      claims_(p, std::string(wire::kFleetTelemetryTopic), wire::Profile::kClaim, gate_.filter()),
      worker_([this] { run(); }) {}

ClaimIntake::~ClaimIntake() {
  try {
    stop();
  } catch (...) {
  }
}

void ClaimIntake::run() {
  while (!stopping_.load()) {
    claims_.wait(kWait);
    poll();
  }
}

void ClaimIntake::stop() {
  if (!worker_.joinable()) return;
  stopping_.store(true);
  worker_.join();
  poll();
  judge_waiting(true);
}

void ClaimIntake::poll() {
  drain_presence();
  drain_claims();
  judge_waiting(false);
}

ClaimIntake::Batch ClaimIntake::take() {
  std::lock_guard lock(mutex_);
  Batch out;
  std::swap(out, batch_);
  return out;
}

std::optional<ParticipantKey> ClaimIntake::sender_of(dds_entity_t reader, dds_instance_handle_t publication) {
  if (const auto it = senders_.find(publication); it != senders_.end()) return it->second;
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, publication);
  if (ep == nullptr) return std::nullopt;  // the writer is already gone
  ParticipantKey key{};
  std::memcpy(key.data(), ep->participant_key.v, key.size());
  dds_builtintopic_free_endpoint(ep);
  senders_[publication] = key;
  return key;
}

void ClaimIntake::drain_presence() {
  static Clock::time_point last_log{};
  gate_.take_presence(presence_, [](std::uint32_t id, const ParticipantKey&) {
    if (Clock::now() - last_log <= kLogEvery) return;
    last_log = Clock::now();
    spdlog::warn("claims: a second participant announced live robot {}; its claims will not be credited", id);
  });
}

void ClaimIntake::drain_claims() {
  static Clock::time_point last_log{};
  std::vector<ClaimSample> credited;
  std::vector<std::pair<std::uint32_t, std::string>> refused;
  // refused on arrival by the reader's filter (a known writer claiming an id another participant owns):
  // counted first; they never took a place in the reader's history
  for (const auto& [id, n] : gate_.take_filtered().not_owner) refused.insert(refused.end(), n, {id, "not_owner"});
  for (;;) {
    auto samples = claims_.take(kTake);
    if (samples.empty()) break;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const picket_msg_Claim& msg = samples[i];
      if (const auto bad = claim_out_of_bounds(msg)) {
        refused.emplace_back(msg.robot_id, *bad);
        continue;
      }
      const auto sender = sender_of(claims_.handle(), samples.info(i).publication_handle);
      if (!sender) {
        refused.emplace_back(msg.robot_id, "unknown_writer");
        continue;
      }
      gate_.learn_writer(samples.info(i).publication_handle, *sender);  // its next samples: judged on arrival
      ClaimSample claim = to_claim(msg);
      switch (gate_.judge(claim.robot_id, *sender)) {
        case ClaimOwnership::Verdict::kCredit: credited.push_back(std::move(claim)); break;
        case ClaimOwnership::Verdict::kNotOwner: refused.emplace_back(claim.robot_id, "not_owner"); break;
        case ClaimOwnership::Verdict::kNoPresence:
          if (waiting_.size() >= kMaxWaiting) {
            refused.emplace_back(waiting_.front().claim.robot_id, "no_presence");
            waiting_.pop_front();
          }
          waiting_.push_back({std::move(claim), *sender, Clock::now()});
          break;
      }
    }
  }
  if (!refused.empty() && Clock::now() - last_log > kLogEvery) {
    last_log = Clock::now();
    spdlog::warn("claims: refused {} (robot {}: {}); counted in the report", refused.size(), refused.back().first,
                 refused.back().second);
  }
  if (credited.empty() && refused.empty()) return;
  std::lock_guard lock(mutex_);
  for (auto& c : credited) batch_.credited.push_back(std::move(c));
  for (auto& r : refused) batch_.refused.push_back(std::move(r));
}

void ClaimIntake::judge_waiting(bool expire_all) {
  if (waiting_.empty()) return;
  std::vector<ClaimSample> credited;
  std::vector<std::pair<std::uint32_t, std::string>> refused;
  std::deque<Waiting> still;
  const auto now = Clock::now();
  for (auto& w : waiting_) {
    const auto verdict = gate_.judge(w.claim.robot_id, w.sender);
    if (verdict == ClaimOwnership::Verdict::kCredit) {
      credited.push_back(std::move(w.claim));
    } else if (verdict == ClaimOwnership::Verdict::kNotOwner) {
      refused.emplace_back(w.claim.robot_id, "not_owner");
    } else if (expire_all || now - w.since > kPresenceGrace) {
      refused.emplace_back(w.claim.robot_id, "no_presence");
    } else {
      still.push_back(std::move(w));
    }
  }
  waiting_ = std::move(still);
  if (credited.empty() && refused.empty()) return;
  std::lock_guard lock(mutex_);
  for (auto& c : credited) batch_.credited.push_back(std::move(c));
  for (auto& r : refused) batch_.refused.push_back(std::move(r));
}

}  // namespace picket::monitor
