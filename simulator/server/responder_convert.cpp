#include "responder_convert.hpp"

#include "picket/wire/sample.hpp"

namespace picket::responder {

picket_msg_RobotPresence to_presence(std::uint32_t robot_id, std::uint64_t session, std::uint32_t pid,
                                     const std::string& policy) {
  picket_msg_RobotPresence p{};
  p.robot_id = robot_id;
  p.session = session;
  p.pid = pid;
  wire::assign(p.policy, policy);
  return p;
}

picket_msg_WheelCommand to_answer(std::uint32_t robot_id, std::uint64_t session, std::uint64_t frame,
                                  double left_rad_s, double right_rad_s) {
  picket_msg_WheelCommand c{};
  c.robot_id = robot_id;
  c.session = session;
  c.answers_frame = frame;
  c.left_rad_s = left_rad_s;
  c.right_rad_s = right_rad_s;
  return c;
}

}  // namespace picket::responder
