#include "picket/wire/qos.hpp"

#include <stdexcept>
#include <utility>

namespace picket::wire {

namespace {
constexpr int32_t kSensorDepth = 1;
// per robot: a second writer on a robot's wheels (a forger, a duplicate process) cannot displace the
// owner's newest command before the sim takes them all (keep-last-1 let a 1 kHz writer displace 60 of 64)
constexpr int32_t kCommandDepth = 16;
constexpr int32_t kTruthDepth = 2048;  // a 90 s run at 15.6 Hz fits: a busy monitor catches up
constexpr int32_t kClaimDepth = 64;    // per robot: the monitor sees every claim even in fast lockstep
constexpr int32_t kEventDepth = 1024;
}  // namespace

Qos::Qos() : qos_(dds_create_qos()) {
  if (qos_ == nullptr) throw std::runtime_error("dds_create_qos: out of memory");
}
Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}
Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
Qos& Qos::operator=(Qos&& other) noexcept {
  if (this != &other) {
    if (qos_ != nullptr) dds_delete_qos(qos_);
    qos_ = std::exchange(other.qos_, nullptr);
  }
  return *this;
}

Qos make_qos(Profile profile) {
  Qos qos;
  dds_qos_t* q = qos.get();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, kMaxWriterBlocking);
  dds_qset_destination_order(q, DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
  switch (profile) {
    case Profile::kSensor:
    case Profile::kCommand:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, profile == Profile::kCommand ? kCommandDepth : kSensorDepth);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
    case Profile::kPresence:
    case Profile::kClaim:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, profile == Profile::kClaim ? kClaimDepth : 1);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, kLivelinessLease);
      break;
    case Profile::kTruth:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, kTruthDepth);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      break;
    case Profile::kEvent:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, kEventDepth);
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case Profile::kOverride:
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, kLivelinessLease);
      break;
  }
  return qos;
}

std::string_view profile_name(Profile profile) {
  switch (profile) {
    case Profile::kSensor: return "sensor";
    case Profile::kCommand: return "command";
    case Profile::kPresence: return "presence";
    case Profile::kClaim: return "claim";
    case Profile::kTruth: return "truth";
    case Profile::kEvent: return "event";
    case Profile::kOverride: return "override";
  }
  return "unknown";
}

}  // namespace picket::wire
