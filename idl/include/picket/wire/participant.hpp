// participant, topic, writer and reader: RAII over the Cyclone C API, typed by the generated structs
#pragma once

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "picket/wire/entity.hpp"
#include "picket/wire/error.hpp"
#include "picket/wire/qos.hpp"
#include "picket/wire/topics.hpp"

namespace picket::wire {

// The DDS domain picket uses: PICKET_DDS_DOMAIN from the environment, else 0.
dds_domainid_t domain_from_env();

// Makes sure CYCLONEDDS_URI names a config; when unset, points it at picket's loopback config so
// that no picket process ever runs with Cyclone's default (which multicasts on the real network).
void ensure_loopback_config();

// a domain participant; everything created from it is deleted with it
class Participant : public Entity {
 public:
  // Creates a participant in `domain` (default: domain_from_env()).
  explicit Participant(std::optional<dds_domainid_t> domain = std::nullopt);
  // The handle of this participant as other participants see it (instance handle).
  dds_instance_handle_t instance_handle() const;
};

// a DDS GUID (16 bytes: participant prefix and entity id), as a plain value
using Guid = std::array<std::uint8_t, 16>;

// Formats a GUID as Cyclone's traces do ("0110abcd:...:1c1"), for logs.
std::string guid_text(const Guid& guid);

// who wrote a sample: the writer's GUID and its participant's GUID (identity by DDS, not by payload)
struct PublicationIdentity {
  Guid writer{};       // the writer's GUID
  Guid participant{};  // the GUID of the participant that owns the writer
};

// a topic of generated type T with the QoS of one profile
template <class T>
class Topic : public Entity {
 public:
  Topic(const Participant& participant, const std::string& name, Profile profile) : name_(name) {
    const Qos qos = make_qos(profile);
    handle_ = check(dds_create_topic(participant.handle(), TypeSupport<T>::descriptor(), name.c_str(),
                                     qos.get(), nullptr),
                    "dds_create_topic", name);
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// a writer; write() never throws (per-frame code): it reports failure and counts it
template <class T>
class Writer : public Entity {
 public:
  Writer(const Participant& participant, const std::string& topic_name, Profile profile)
      : topic_(participant, topic_name, profile) {
    const Qos qos = make_qos(profile);
    handle_ = check(dds_create_writer(participant.handle(), topic_.handle(), qos.get(), nullptr),
                    "dds_create_writer", topic_name);
  }
  // Publishes one sample; false (and counted) when Cyclone refuses or times out.
  bool write(const T& sample) noexcept {
    const dds_return_t rc = dds_write(handle_, &sample);
    if (rc < 0) {
      ++failed_writes_;
      last_error_ = rc;
      return false;
    }
    return true;
  }
  // Readers currently matched.
  std::uint32_t matched_readers() const {
    dds_publication_matched_status_t st{};
    check(dds_get_publication_matched_status(handle_, &st), "dds_get_publication_matched_status",
          topic_.name());
    return st.current_count;
  }
  // Waits until at least `count` readers are matched, or `timeout` passes; true when matched.
  bool wait_for_readers(std::uint32_t count, std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (matched_readers() < count) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      dds_sleepfor(DDS_MSECS(2));
    }
    return true;
  }
  // Waits until every matched reliable reader acknowledged what was written, or `timeout` passes; true
  // when all acknowledged (use before exit instead of sleeping, so the last samples arrive).
  bool wait_for_acks(dds_duration_t timeout) const noexcept { return dds_wait_for_acks(handle_, timeout) == 0; }
  // Writes that failed since the writer was created, and the return code of the last failure.
  std::uint64_t failed_writes() const { return failed_writes_; }
  dds_return_t last_error() const { return last_error_; }
  const std::string& topic_name() const { return topic_.name(); }

 private:
  Topic<T> topic_;
  std::uint64_t failed_writes_{0};
  dds_return_t last_error_{0};
};

// samples taken from a reader and still loaned from Cyclone; returned on destruction
template <class T>
class LoanedSamples {
 public:
  LoanedSamples() = default;
  LoanedSamples(dds_entity_t reader, std::vector<void*> ptrs, std::vector<dds_sample_info_t> infos,
                std::size_t count)
      : reader_(reader), ptrs_(std::move(ptrs)), infos_(std::move(infos)), count_(count) {}
  ~LoanedSamples() { release(); }
  LoanedSamples(LoanedSamples&& o) noexcept
      : reader_(std::exchange(o.reader_, 0)), ptrs_(std::move(o.ptrs_)), infos_(std::move(o.infos_)),
        count_(std::exchange(o.count_, 0)) {}
  LoanedSamples& operator=(LoanedSamples&& o) noexcept {
    if (this != &o) {
      release();
      reader_ = std::exchange(o.reader_, 0);
      ptrs_ = std::move(o.ptrs_);
      infos_ = std::move(o.infos_);
      count_ = std::exchange(o.count_, 0);
    }
    return *this;
  }
  LoanedSamples(const LoanedSamples&) = delete;
  LoanedSamples& operator=(const LoanedSamples&) = delete;

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  // The i-th sample; only meaningful when info(i).valid_data.
  const T& operator[](std::size_t i) const { return *static_cast<const T*>(ptrs_[i]); }
  const dds_sample_info_t& info(std::size_t i) const { return infos_[i]; }

 private:
  void release() noexcept {
    if (reader_ > 0 && count_ > 0) (void)dds_return_loan(reader_, ptrs_.data(), static_cast<int32_t>(count_));
    reader_ = 0;
    count_ = 0;
  }
  dds_entity_t reader_{0};
  std::vector<void*> ptrs_;
  std::vector<dds_sample_info_t> infos_;
  std::size_t count_{0};
};

// a reader, with its own waitset so a control loop can wait for data with a timeout
template <class T>
class Reader : public Entity {
 public:
  Reader(const Participant& participant, const std::string& topic_name, Profile profile)
      : Reader(participant, topic_name, profile, nullptr) {}
  // With a filter on the reader's own topic entity, set before the reader exists: a sample it refuses
  // never enters the reader's history (it cannot displace another writer's samples). `filter` must
  // outlive the reader; it runs on Cyclone's receive threads.
  Reader(const Participant& participant, const std::string& topic_name, Profile profile,
         const dds_topic_filter* filter)
      : topic_(participant, topic_name, profile) {
    if (filter != nullptr) {
      check(dds_set_topic_filter_extended(topic_.handle(), filter), "dds_set_topic_filter_extended", topic_name);
    }
    const Qos qos = make_qos(profile);
    handle_ = check(dds_create_reader(participant.handle(), topic_.handle(), qos.get(), nullptr),
                    "dds_create_reader", topic_name);
    condition_ = Entity(check(dds_create_readcondition(handle_, DDS_ANY_STATE), "dds_create_readcondition",
                              topic_name));
    waitset_ = Entity(check(dds_create_waitset(participant.handle()), "dds_create_waitset", topic_name));
    check(dds_waitset_attach(waitset_.handle(), condition_.handle(), 0), "dds_waitset_attach", topic_name);
  }
  // Takes up to `max` samples (data and instance-state changes) out of the reader.
  LoanedSamples<T> take(std::size_t max = 64) { return grab(max, true); }
  // Reads up to `max` samples without removing them (newest state of each instance).
  LoanedSamples<T> read(std::size_t max = 64) { return grab(max, false); }
  // Waits until a sample is available or `timeout` passes; true when something is there.
  bool wait(dds_duration_t timeout) const {
    const dds_return_t n = dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout);
    return n > 0;
  }
  // Instance handles of the writers currently matched (used to tell live processes).
  std::vector<dds_instance_handle_t> matched_publications() const {
    std::vector<dds_instance_handle_t> handles(64);
    for (;;) {
      const dds_return_t n = check(dds_get_matched_publications(handle_, handles.data(), handles.size()),
                                   "dds_get_matched_publications", topic_.name());
      if (static_cast<std::size_t>(n) <= handles.size()) {
        handles.resize(static_cast<std::size_t>(n));
        return handles;
      }
      handles.resize(static_cast<std::size_t>(n) * 2);
    }
  }
  // The writer and participant GUIDs of matched publication `handle` (a sample's
  // info.publication_handle); nullopt when it is no longer matched. Cached per handle.
  std::optional<PublicationIdentity> publication_identity(dds_instance_handle_t handle) const {
    if (auto it = identities_.find(handle); it != identities_.end()) return it->second;
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(handle_, handle);
    if (ep == nullptr) return std::nullopt;
    PublicationIdentity id;
    static_assert(sizeof ep->key.v == sizeof id.writer && sizeof ep->participant_key.v == sizeof id.participant);
    std::memcpy(id.writer.data(), ep->key.v, id.writer.size());
    std::memcpy(id.participant.data(), ep->participant_key.v, id.participant.size());
    dds_builtintopic_free_endpoint(ep);
    identities_.emplace(handle, id);
    return id;
  }
  // Also signals `waitset` (one shared by many readers) when data arrives.
  void attach_to(dds_entity_t waitset, dds_attach_t cookie = 0) const {
    check(dds_waitset_attach(waitset, condition_.handle(), cookie), "dds_waitset_attach", topic_.name());
  }
  // The waitset this reader signals, to attach other conditions (shutdown) to.
  dds_entity_t waitset() const { return waitset_.handle(); }
  const std::string& topic_name() const { return topic_.name(); }

 private:
  LoanedSamples<T> grab(std::size_t max, bool take_out) {
    std::vector<void*> ptrs(max, nullptr);
    std::vector<dds_sample_info_t> infos(max);
    const dds_return_t n =
        take_out ? dds_take(handle_, ptrs.data(), infos.data(), max, static_cast<uint32_t>(max))
                 : dds_read(handle_, ptrs.data(), infos.data(), max, static_cast<uint32_t>(max));
    if (n <= 0) return {};
    return LoanedSamples<T>(handle_, std::move(ptrs), std::move(infos), static_cast<std::size_t>(n));
  }
  Topic<T> topic_;
  Entity condition_;
  Entity waitset_;
  mutable std::map<dds_instance_handle_t, PublicationIdentity> identities_;  // handles are never reused
};

// a waitset shared by many readers (Reader::attach_to) and the shutdown guard
class WaitSet : public Entity {
 public:
  explicit WaitSet(const Participant& participant) {
    handle_ = check(dds_create_waitset(participant.handle()), "dds_create_waitset", "shared");
  }
  // Blocks until an attached condition triggers or `timeout` passes; the number triggered.
  int wait(dds_duration_t timeout) const {
    const dds_return_t n = dds_waitset_wait(handle_, nullptr, 0, timeout);
    return n < 0 ? 0 : static_cast<int>(n);
  }
};

}  // namespace picket::wire
