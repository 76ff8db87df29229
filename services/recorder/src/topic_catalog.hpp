// The topics picket-record records and the type of each: DDS type name, its IDL text (the MCAP schema,
// encoding omgidl), the idlc descriptor (its CDR ops, for replay) and the QoS profile to read it with.
// The seam for other families of topics (the ROS 2 bridge's `rt/...` topics with ros2msg schemas): a
// RecordedType with another schema encoding and text, and a TopicSpec naming it.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "picket/wire/qos.hpp"

namespace picket::recorder {

struct RecordedType {
  std::string_view name;             // the DDS (and MCAP schema) name, "picket::msg::WorldTruth"
  std::string_view schema_encoding;  // "omgidl"
  std::string_view schema;           // the schema text (the whole .idl file that defines it)
  const dds_topic_descriptor_t* descriptor;
};

struct TopicSpec {
  std::string topic;        // "robot/3/sonar"
  const RecordedType* type;
  wire::Profile profile;
};

// The type of every picket message (each once).
const std::vector<RecordedType>& picket_types();
// The type recorded under `name` ("picket::msg::Claim"), nullptr when none.
const RecordedType* find_type(std::string_view name);

// The fleet-wide topics: sim/truth, sim/events, fleet/robots, fleet/claims.
std::vector<TopicSpec> fleet_topics();
// One robot's topics: robot/<id>/sonar, robot/<id>/rgbd, robot/<id>/wheels.
std::vector<TopicSpec> robot_topics(std::uint32_t robot_id);

// The spec for a topic some writer publishes, when it is one of picket's per-robot or per-intruder
// topics (robot/<id>/sonar|rgbd|wheels, intruder/<name>/wheels) with its picket type; nullopt otherwise.
// `robot_id` is set for a robot topic.
std::optional<TopicSpec> discovered_topic(std::string_view topic, std::string_view type_name,
                                          std::uint32_t& robot_id);

}  // namespace picket::recorder
