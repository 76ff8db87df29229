#include "picket/wire/topics.hpp"

namespace picket::wire {

std::string sonar_topic(std::uint32_t robot_id) { return "robot/" + std::to_string(robot_id) + "/sonar"; }
std::string rgbd_topic(std::uint32_t robot_id) { return "robot/" + std::to_string(robot_id) + "/rgbd"; }
std::string wheels_topic(std::uint32_t robot_id) { return "robot/" + std::to_string(robot_id) + "/wheels"; }
std::string intruder_wheels_topic(std::string_view intruder) {
  return "intruder/" + std::string(intruder) + "/wheels";
}

}  // namespace picket::wire
