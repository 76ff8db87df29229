#include "topic_catalog.hpp"

#include "picket/wire/topics.hpp"
#include "picket_idl_schemas.hpp"

namespace picket::recorder {

const std::vector<RecordedType>& picket_types() {
  static const std::vector<RecordedType> types = {
      {"picket::msg::SonarScan", "omgidl", kSensorsIdl, &picket_msg_SonarScan_desc},
      {"picket::msg::RgbdFrame", "omgidl", kSensorsIdl, &picket_msg_RgbdFrame_desc},
      {"picket::msg::WheelCommand", "omgidl", kControlIdl, &picket_msg_WheelCommand_desc},
      {"picket::msg::IntruderOverride", "omgidl", kControlIdl, &picket_msg_IntruderOverride_desc},
      {"picket::msg::RobotPresence", "omgidl", kFleetIdl, &picket_msg_RobotPresence_desc},
      {"picket::msg::Claim", "omgidl", kFleetIdl, &picket_msg_Claim_desc},
      {"picket::msg::WorldTruth", "omgidl", kSimIdl, &picket_msg_WorldTruth_desc},
      {"picket::msg::SimEvent", "omgidl", kSimIdl, &picket_msg_SimEvent_desc},
  };
  return types;
}

const RecordedType* find_type(std::string_view name) {
  for (const RecordedType& t : picket_types()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

namespace {
const RecordedType& type(std::string_view name) { return *find_type(name); }
}  // namespace

std::vector<TopicSpec> fleet_topics() {
  return {
      {std::string(wire::kSimTruthTopic), &type("picket::msg::WorldTruth"), wire::Profile::kTruth},
      {std::string(wire::kSimEventsTopic), &type("picket::msg::SimEvent"), wire::Profile::kEvent},
      {std::string(wire::kFleetRobotsTopic), &type("picket::msg::RobotPresence"), wire::Profile::kPresence},
      {std::string(wire::kFleetClaimsTopic), &type("picket::msg::Claim"), wire::Profile::kClaim},
      {std::string(wire::kFleetTelemetryTopic), &type("picket::msg::Claim"), wire::Profile::kClaim},
  };
}

std::vector<TopicSpec> robot_topics(std::uint32_t robot_id) {
  return {
      {wire::sonar_topic(robot_id), &type("picket::msg::SonarScan"), wire::Profile::kSensor},
      {wire::rgbd_topic(robot_id), &type("picket::msg::RgbdFrame"), wire::Profile::kSensor},
      {wire::wheels_topic(robot_id), &type("picket::msg::WheelCommand"), wire::Profile::kCommand},
  };
}

std::optional<TopicSpec> discovered_topic(std::string_view topic, std::string_view type_name,
                                          std::uint32_t& robot_id) {
  robot_id = 0;
  auto starts = [&](std::string_view p) { return topic.substr(0, p.size()) == p; };
  if (starts("robot/")) {
    const std::string_view rest = topic.substr(6);
    const auto slash = rest.find('/');
    if (slash == std::string_view::npos || slash == 0 || slash > 9) return std::nullopt;
    std::uint64_t id = 0;
    for (char ch : rest.substr(0, slash)) {
      if (ch < '0' || ch > '9') return std::nullopt;
      id = id * 10 + static_cast<std::uint64_t>(ch - '0');
    }
    if (id == 0 || id > 0xFFFFFFFFULL) return std::nullopt;
    for (TopicSpec& t : robot_topics(static_cast<std::uint32_t>(id))) {
      if (t.topic == topic && t.type->name == type_name) {
        robot_id = static_cast<std::uint32_t>(id);
        return t;
      }
    }
    return std::nullopt;
  }
  if (starts("intruder/") && topic.size() > 16 && topic.substr(topic.size() - 7) == "/wheels" &&
      type_name == "picket::msg::IntruderOverride" && topic.size() <= 128) {
    return TopicSpec{std::string(topic), find_type(type_name), wire::Profile::kOverride};
  }
  return std::nullopt;
}

}  // namespace picket::recorder
