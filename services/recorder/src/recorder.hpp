// picket-record's loop: joins the fleet's domain, reads every picket topic as serialized CDR exactly as
// it arrived (dds_takecdr: Cyclone's serdata of the received bytes, encapsulation header included; no
// re-serialisation) and appends it to an MCAP file. One channel per (topic, DDS writer): the writer's and
// its participant's GUIDs are in the channel's metadata, so a replay can tell who said what (the monitor
// believes only the simulator's truth and the owner's claims). log time = when taken here (unix ns),
// publish time = the sample's source timestamp (the writer's clock).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <utility>
#include <string>
#include <vector>

#include "picket/recorder/mcap_writer.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/waitset.hpp"
#include "ros2_topics.hpp"
#include "topic_catalog.hpp"

namespace picket::recorder {

struct RecorderOptions {
  std::filesystem::path out;              // the .mcap file
  std::vector<std::uint32_t> robot_ids;   // robots whose topics are read from the start (others: on presence)
  double flush_s{2.0};                    // the open chunk goes to disk at least this often (what a kill loses)
  std::size_t chunk_size{4 << 20};
  int rgbd_every{1};                      // record every n-th camera frame per robot (1: all)
  double progress_s{5.0};
  std::map<std::string, std::string> run_metadata;  // the MCAP Metadata record "picket_run"
  bool ros2{false};  // also the ROS-typed channels, converted from what is recorded (ros2_topics.hpp)
  // the scenario the sim runs (--scenario): its text goes into the MCAP Metadata record "picket_scenario"
  // (a replay needs no --scenario then); its sonar and camera settings into the ROS-typed messages
  std::string scenario_file;
  std::string scenario_text;
  ros2_bridge::SensorModel sensors;
};

// the Metadata record that carries the scenario: keys "file" (the path it was read from) and "yaml" (its text)
inline constexpr const char* kScenarioMetadata = "picket_scenario";

// per topic, what was recorded (for the progress line and rosbag2's metadata.yaml)
struct TopicCount {
  std::string type;
  std::uint64_t messages{0};
  std::uint64_t bytes{0};
  std::uint64_t skipped{0};  // camera frames left out by rgbd_every
};

class Recorder {
 public:
  Recorder(RecorderOptions options, wire::ShutdownSignal& shutdown);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records until a stop signal; returns why it stopped. Throws McapError when the file cannot be
  // written (the file keeps every chunk written before).
  std::string run();
  // Takes what is still queued, writes the summary and footer, and metadata.yaml beside the file.
  void finish();

  const std::map<std::string, TopicCount>& counts() const { return counts_; }
  const McapWriterStats& stats() const { return writer_.stats(); }

 private:
  struct Stream;
  void add_stream(const TopicSpec& spec);
  void add_robot(std::uint32_t id);
  std::size_t drain(Stream& s);
  void write_ros2(const Stream& s, dds_instance_handle_t writer, std::uint64_t log_ns, std::uint64_t publish_ns,
                  std::span<const std::uint8_t> cdr);
  void learn_robots();
  void discover_topics();
  void progress();

  RecorderOptions options_;
  wire::ShutdownSignal& shutdown_;
  McapWriter writer_;
  wire::Participant participant_;
  wire::WaitSet waitset_;
  std::vector<std::unique_ptr<Stream>> streams_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::set<std::uint32_t> robots_;
  std::unique_ptr<wire::Reader<picket_msg_RobotPresence>> presence_;  // typed: which robots exist
  wire::Entity publications_;                 // DCPSPublication: every writer's topic, to find the rest
  std::set<std::string> topics_;              // topics read
  std::uint64_t foreign_topics_{0};           // writers on a picket-shaped topic with another type, or past the cap
  std::map<std::string, TopicCount> counts_;
  // ROS-typed channels: one per (ROS topic, picket writer it was converted from), sequence per ROS topic
  std::map<std::pair<std::string, dds_instance_handle_t>, std::uint16_t> ros2_channels_;
  std::map<std::string, std::uint32_t> ros2_sequence_;
  std::unique_ptr<Ros2Converter> ros2_;  // with --ros2
  std::uint64_t ros2_refused_{0};  // picket samples that did not convert (malformed): recorded, not converted
  std::uint64_t invalid_{0};  // dispose/unregister notices (no data): not recorded
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_flush_;
  std::chrono::steady_clock::time_point last_progress_;
  std::uint64_t last_progress_bytes_{0};
  std::uint64_t last_progress_file_{0};
};

// rosbag2's metadata.yaml (version 5) for one MCAP file: duration, start, per-topic counts and types.
std::string rosbag2_metadata(const std::string& file_name, std::uint64_t start_ns, std::uint64_t end_ns,
                             const std::map<std::string, TopicCount>& counts);

}  // namespace picket::recorder
