#include "recorder.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "picket/wire/error.hpp"

namespace picket::recorder {
namespace {

using Clock = std::chrono::steady_clock;

// samples taken per call and stream
constexpr std::uint32_t kTake = 64;
constexpr dds_duration_t kWait = DDS_MSECS(50);
// the least history a recorder's reader keeps per instance (a camera frame is ~100 kB: 64 of them per robot)
constexpr int32_t kReaderDepth = 64;
// the most topics one recorder reads: a participant announcing endless robot ids cannot grow it past this
constexpr std::size_t kMaxStreams = 1024;

std::uint64_t unix_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

std::string hex(const std::uint8_t* b, std::size_t n) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += d[b[i] >> 4];
    s += d[b[i] & 15];
  }
  return s;
}

double mb(std::uint64_t b) { return static_cast<double>(b) / 1e6; }

}  // namespace

struct Recorder::Stream {
  TopicSpec spec;
  std::uint16_t schema_id{0};
  wire::Entity topic;
  wire::Entity reader;
  wire::Entity condition;
  std::map<dds_instance_handle_t, std::uint16_t> channels;  // writer -> MCAP channel
  std::uint32_t sequence{0};
  std::uint64_t taken{0};
  bool is_rgbd{false};
  bool to_ros2{false};  // --ros2 and a type with ROS-typed counterparts
};

Recorder::Recorder(RecorderOptions options, wire::ShutdownSignal& shutdown)
    : options_(std::move(options)),
      shutdown_(shutdown),
      writer_(options_.out, McapWriterOptions{options_.chunk_size, true, 3, "", "picket-record (picket mcap writer)"}),
      participant_(),
      waitset_(participant_),
      started_(Clock::now()),
      last_flush_(Clock::now()),
      last_progress_(Clock::now()) {
  shutdown_.attach(participant_.handle(), waitset_.handle());
  if (!options_.run_metadata.empty()) writer_.add_metadata("picket_run", options_.run_metadata);
  if (!options_.scenario_text.empty()) {
    writer_.add_metadata(kScenarioMetadata, {{"file", options_.scenario_file}, {"yaml", options_.scenario_text}});
  }
  if (options_.ros2) ros2_ = std::make_unique<Ros2Converter>(options_.sensors);
  for (const TopicSpec& t : fleet_topics()) add_stream(t);
  presence_ = std::make_unique<wire::Reader<picket_msg_RobotPresence>>(
      participant_, std::string(wire::kFleetRobotsTopic), wire::Profile::kPresence);
  for (std::uint32_t id : options_.robot_ids) add_robot(id);
  // every writer in the domain, to find the topics of robots without presence and of intruder overrides
  publications_ = wire::Entity(wire::check(
      dds_create_reader(participant_.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
      "dds_create_reader", "DCPSPublication"));
}

Recorder::~Recorder() = default;

void Recorder::add_stream(const TopicSpec& spec) {
  if (topics_.contains(spec.topic)) return;
  if (streams_.size() >= kMaxStreams) {
    if (++foreign_topics_ == 1 || foreign_topics_ % 1000 == 0) {
      spdlog::warn("{} topics not recorded: the recorder reads at most {} (newest refused: {})", foreign_topics_,
                   kMaxStreams, spec.topic);
    }
    return;
  }
  topics_.insert(spec.topic);
  auto s = std::make_unique<Stream>();
  s->spec = spec;
  s->is_rgbd = spec.type->name == "picket::msg::RgbdFrame";
  s->to_ros2 = options_.ros2 && converts_to_ros2(spec.type->name);
  const std::string type_name(spec.type->name);
  if (auto it = schema_ids_.find(type_name); it != schema_ids_.end()) {
    s->schema_id = it->second;
  } else {
    s->schema_id = writer_.add_schema(type_name, std::string(spec.type->schema_encoding), std::string(spec.type->schema));
    schema_ids_[type_name] = s->schema_id;
  }
  const wire::Qos qos = wire::make_qos(spec.profile);
  s->topic = wire::Entity(wire::check(dds_create_topic(participant_.handle(), spec.type->descriptor, spec.topic.c_str(),
                                                       qos.get(), nullptr),
                                      "dds_create_topic", spec.topic));
  // the reader keeps more than the profile's newest sample (keep-last-1 for sensors): a recorder busy
  // compressing a chunk must not lose the frames that arrived meanwhile. History is the reader's own
  // (it does not take part in matching), so every writer still matches; memory stays bounded.
  const wire::Qos reader_qos = wire::make_qos(spec.profile);
  dds_history_kind_t kind = DDS_HISTORY_KEEP_LAST;
  int32_t depth = 1;
  if (dds_qget_history(reader_qos.get(), &kind, &depth) && kind == DDS_HISTORY_KEEP_LAST && depth < kReaderDepth) {
    dds_qset_history(reader_qos.get(), DDS_HISTORY_KEEP_LAST, kReaderDepth);
  }
  s->reader = wire::Entity(wire::check(dds_create_reader(participant_.handle(), s->topic.handle(), reader_qos.get(), nullptr),
                                       "dds_create_reader", spec.topic));
  s->condition = wire::Entity(
      wire::check(dds_create_readcondition(s->reader.handle(), DDS_ANY_STATE), "dds_create_readcondition", spec.topic));
  wire::check(dds_waitset_attach(waitset_.handle(), s->condition.handle(), 0), "dds_waitset_attach", spec.topic);
  counts_[spec.topic].type = type_name;
  streams_.push_back(std::move(s));
}

void Recorder::add_robot(std::uint32_t id) {
  if (robots_.contains(id)) return;
  if (streams_.size() + 3 > kMaxStreams) {
    add_stream(robot_topics(id).front());  // refused and counted there
    return;
  }
  robots_.insert(id);
  for (const TopicSpec& t : robot_topics(id)) add_stream(t);
  spdlog::info("recording robot {}'s topics", id);
}

void Recorder::discover_topics() {
  std::array<void*, kTake> ptrs{};
  std::array<dds_sample_info_t, kTake> info{};
  const dds_return_t n = dds_take(publications_.handle(), ptrs.data(), info.data(), kTake, kTake);
  if (n <= 0) return;
  for (dds_return_t i = 0; i < n; ++i) {
    if (!info[static_cast<std::size_t>(i)].valid_data) continue;
    const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(ptrs[static_cast<std::size_t>(i)]);
    if (ep->topic_name == nullptr || ep->type_name == nullptr || topics_.contains(ep->topic_name)) continue;
    std::uint32_t robot = 0;
    if (const auto spec = discovered_topic(ep->topic_name, ep->type_name, robot)) {
      if (robot != 0) add_robot(robot);
      else add_stream(*spec);
    } else if (std::string_view(ep->topic_name).starts_with("robot/") ||
               std::string_view(ep->topic_name).starts_with("intruder/")) {
      if (++foreign_topics_ == 1 || foreign_topics_ % 1000 == 0) {
        spdlog::warn("{} writers on picket-shaped topics not recorded (newest: '{}' of type '{}')", foreign_topics_,
                     ep->topic_name, ep->type_name);
      }
    }
  }
  (void)dds_return_loan(publications_.handle(), ptrs.data(), n);
}

void Recorder::learn_robots() {
  auto samples = presence_->take(kTake);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples.info(i).valid_data) add_robot(samples[i].robot_id);
  }
}

std::size_t Recorder::drain(Stream& s) {
  std::array<ddsi_serdata*, kTake> sd{};
  std::array<dds_sample_info_t, kTake> info{};
  const dds_return_t n = dds_takecdr(s.reader.handle(), sd.data(), kTake, info.data(), DDS_ANY_STATE);
  if (n <= 0) return 0;
  const std::uint64_t now = unix_ns();
  TopicCount& count = counts_[s.spec.topic];
  for (dds_return_t i = 0; i < n; ++i) {
    ddsi_serdata* d = sd[static_cast<std::size_t>(i)];
    const dds_sample_info_t& si = info[static_cast<std::size_t>(i)];
    if (!si.valid_data) {
      ++invalid_;
      ddsi_serdata_unref(d);
      continue;
    }
    ++s.taken;
    if (s.is_rgbd && options_.rgbd_every > 1 && (s.taken - 1) % static_cast<std::uint64_t>(options_.rgbd_every) != 0) {
      ++count.skipped;
      ddsi_serdata_unref(d);
      continue;
    }
    auto ch = s.channels.find(si.publication_handle);
    if (ch == s.channels.end()) {
      std::map<std::string, std::string> meta{{"dds_type", std::string(s.spec.type->name)},
                                              {"qos_profile", std::string(wire::profile_name(s.spec.profile))}};
      if (dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(s.reader.handle(), si.publication_handle)) {
        meta["dds_writer_guid"] = hex(ep->key.v, sizeof ep->key.v);
        meta["dds_participant_guid"] = hex(ep->participant_key.v, sizeof ep->participant_key.v);
        dds_builtintopic_free_endpoint(ep);
      } else {
        meta["dds_writer_guid"] = "unknown";  // gone before it could be asked: a replay believes it as the monitor would
      }
      const std::uint16_t id = writer_.add_channel(s.schema_id, s.spec.topic, "cdr", meta);
      ch = s.channels.emplace(si.publication_handle, id).first;
    }
    // the received bytes themselves, by reference (no copy until the chunk)
    const std::uint32_t size = ddsi_serdata_size(d);
    ddsrt_iovec_t ref{};
    ddsi_serdata* held = ddsi_serdata_to_ser_ref(d, 0, size, &ref);
    const std::span<const std::uint8_t> bytes(static_cast<const std::uint8_t*>(ref.iov_base), ref.iov_len);
    const std::uint64_t publish = si.source_timestamp > 0 ? static_cast<std::uint64_t>(si.source_timestamp) : now;
    try {
      writer_.write(ch->second, s.sequence++, now, publish, bytes);
    } catch (...) {
      ddsi_serdata_to_ser_unref(held, &ref);
      for (dds_return_t k = i; k < n; ++k) ddsi_serdata_unref(sd[static_cast<std::size_t>(k)]);
      throw;
    }
    ++count.messages;
    count.bytes += bytes.size();
    if (s.to_ros2) {
      try {
        write_ros2(s, si.publication_handle, now, publish, bytes);
      } catch (...) {
        ddsi_serdata_to_ser_unref(held, &ref);
        for (dds_return_t k = i; k < n; ++k) ddsi_serdata_unref(sd[static_cast<std::size_t>(k)]);
        throw;
      }
    }
    ddsi_serdata_to_ser_unref(held, &ref);
    ddsi_serdata_unref(d);
  }
  return static_cast<std::size_t>(n);
}

void Recorder::write_ros2(const Stream& s, dds_instance_handle_t writer, std::uint64_t log_ns,
                          std::uint64_t publish_ns, std::span<const std::uint8_t> cdr) {
  const Ros2Conversion conv = ros2_->convert(s.spec.type->name, cdr);
  if (!conv.error.empty()) {
    if (++ros2_refused_ == 1 || ros2_refused_ % 1000 == 0) {
      spdlog::warn("{} samples recorded but not converted to ROS 2 types (newest on {}: {})", ros2_refused_,
                   s.spec.topic, conv.error);
    }
    return;
  }
  for (const Ros2Message& m : conv.messages) {
    auto ch = ros2_channels_.find({m.topic, writer});
    if (ch == ros2_channels_.end()) {
      const std::string type_name(m.type->name);
      std::uint16_t schema = 0;
      if (auto it = schema_ids_.find(type_name); it != schema_ids_.end()) {
        schema = it->second;
      } else {
        schema = writer_.add_schema(type_name, std::string(m.type->schema_encoding), std::string(m.type->schema));
        schema_ids_[type_name] = schema;
      }
      // the picket channel it comes from: same topic, same writer
      std::map<std::string, std::string> meta{{"converted_from", s.spec.topic}};
      if (auto src = s.channels.find(writer); src != s.channels.end()) {
        meta["converted_from_channel"] = std::to_string(src->second);
      }
      ch = ros2_channels_.emplace(std::make_pair(m.topic, writer), writer_.add_channel(schema, m.topic, "cdr", meta))
               .first;
      counts_[m.topic.substr(1)].type = type_name;
    }
    writer_.write(ch->second, ros2_sequence_[m.topic]++, log_ns, publish_ns, m.cdr);
    TopicCount& c = counts_[m.topic.substr(1)];
    ++c.messages;
    c.bytes += m.cdr.size();
  }
}

void Recorder::progress() {
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - last_progress_).count();
  const McapWriterStats& st = writer_.stats();
  const double in_rate = dt > 0 ? mb(st.bytes_in - last_progress_bytes_) / dt : 0.0;
  const double file_rate = dt > 0 ? mb(st.file_bytes - last_progress_file_) / dt : 0.0;
  spdlog::info("recorded {} messages on {} topics from {} robots: {:.1f} MB of CDR -> {:.1f} MB in {} chunks "
               "({:.2f} MB/s in, {:.2f} MB/s to disk); {}",
               st.messages, streams_.size(), robots_.size(), mb(st.bytes_in), mb(st.file_bytes), st.chunks, in_rate,
               file_rate, options_.out.string());
  last_progress_ = now;
  last_progress_bytes_ = st.bytes_in;
  last_progress_file_ = st.file_bytes;
}

std::string Recorder::run() {
  spdlog::info("recording every picket topic to {} (chunks of {} MiB, zstd, flushed every {:g} s)",
               options_.out.string(), options_.chunk_size >> 20, options_.flush_s);
  while (!shutdown_.requested()) {
    (void)waitset_.wait(kWait);
    learn_robots();
    discover_topics();
    for (bool more = true; more && !shutdown_.requested();) {
      more = false;
      for (auto& s : streams_) more = drain(*s) == kTake || more;
    }
    const auto now = Clock::now();
    if (now - last_flush_ >= std::chrono::duration<double>(options_.flush_s)) {
      writer_.flush();
      last_flush_ = now;
    }
    if (options_.progress_s > 0 && now - last_progress_ >= std::chrono::duration<double>(options_.progress_s)) progress();
  }
  const int sig = shutdown_.signal_number();
  return sig > 0 ? std::string("signal ") + sigabbrev_np(sig) : std::string("shutdown requested");
}

void Recorder::finish() {
  for (auto& s : streams_) {
    while (drain(*s) == kTake) {
    }
  }
  writer_.close();
  progress();
  if (ros2_refused_ > 0) spdlog::warn("{} samples recorded but not converted to ROS 2 types", ros2_refused_);
  if (invalid_ > 0) spdlog::info("{} dispose/unregister notices carried no data and were not recorded", invalid_);
  for (const auto& [topic, c] : counts_) {
    if (c.skipped > 0) spdlog::info("{}: {} camera frames left out (--rgbd-every {})", topic, c.skipped, options_.rgbd_every);
  }
  // closed means ending with the footer and the closing magic: checked on disk, not assumed (reading the
  // whole file back would take longer than `picket down` waits on a long recording)
  std::ifstream in(options_.out, std::ios::binary | std::ios::ate);
  std::array<char, 8> tail{};
  if (!in || in.tellg() < 8 || !in.seekg(-8, std::ios::end) || !in.read(tail.data(), tail.size()) ||
      std::memcmp(tail.data(), kMcapMagic.data(), tail.size()) != 0) {
    throw McapError("mcap: " + options_.out.string() + " does not end with the closing magic after close");
  }
  const McapWriterStats& st = writer_.stats();
  const auto yaml = options_.out.parent_path() / "metadata.yaml";
  std::ofstream out(yaml, std::ios::trunc);
  out << rosbag2_metadata(options_.out.filename().string(), st.first_log_time, st.last_log_time, counts_);
  if (!out) throw McapError("cannot write " + yaml.string());
  spdlog::info("closed {} ({} messages, {} chunks, summary and footer written); {}", options_.out.string(),
               st.messages, st.chunks, yaml.string());
}

std::string rosbag2_metadata(const std::string& file_name, std::uint64_t start_ns, std::uint64_t end_ns,
                             const std::map<std::string, TopicCount>& counts) {
  std::uint64_t total = 0;
  for (const auto& [t, c] : counts) total += c.messages;
  const std::uint64_t duration = end_ns >= start_ns ? end_ns - start_ns : 0;
  std::string y;
  y += "rosbag2_bagfile_information:\n";
  y += "  version: 5\n";
  y += "  storage_identifier: mcap\n";
  y += "  duration:\n    nanoseconds: " + std::to_string(duration) + "\n";
  y += "  starting_time:\n    nanoseconds_since_epoch: " + std::to_string(start_ns) + "\n";
  y += "  message_count: " + std::to_string(total) + "\n";
  y += "  topics_with_message_count:\n";
  for (const auto& [topic, c] : counts) {
    if (c.messages == 0) continue;
    // ROS names: a leading slash; the type in ROS's package/msg/Name spelling
    std::string type = c.type;
    for (std::size_t p; (p = type.find("::")) != std::string::npos;) type.replace(p, 2, "/");
    y += "    - topic_metadata:\n";
    y += "        name: /" + topic + "\n";
    y += "        type: " + type + "\n";
    y += "        serialization_format: cdr\n";
    y += "        offered_qos_profiles: \"\"\n";
    y += "      message_count: " + std::to_string(c.messages) + "\n";
  }
  y += "  compression_format: \"\"\n";
  y += "  compression_mode: \"\"\n";
  y += "  relative_file_paths:\n    - " + file_name + "\n";
  y += "  files:\n    - path: " + file_name + "\n";
  y += "      starting_time:\n        nanoseconds_since_epoch: " + std::to_string(start_ns) + "\n";
  y += "      duration:\n        nanoseconds: " + std::to_string(duration) + "\n";
  y += "      message_count: " + std::to_string(total) + "\n";
  return y;
}

}  // namespace picket::recorder
