// picket-responder's one conversion unit: its presence and its answers as wire samples
#pragma once

#include <cstdint>
#include <string>

#include "picket/wire/topics.hpp"

namespace picket::responder {

// The presence of robot `robot_id` driven by this process; borrows `policy` (must outlive the write).
picket_msg_RobotPresence to_presence(std::uint32_t robot_id, std::uint64_t session, std::uint32_t pid,
                                     const std::string& policy);
// The fixed answer of robot `robot_id` to sonar frame `frame`.
picket_msg_WheelCommand to_answer(std::uint32_t robot_id, std::uint64_t session, std::uint64_t frame,
                                  double left_rad_s, double right_rad_s);

}  // namespace picket::responder
