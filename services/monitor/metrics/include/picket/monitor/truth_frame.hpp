// what the monitor hears, as plain structs: one truth frame, one claim, one event (no DDS in here;
// wire_convert.cpp converts the wire samples into these)
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace picket::monitor {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// what a body is (mirrors picket_msg_BodyKind)
enum class BodyKind { kRobot, kIntruder, kObstacle, kWall };

// the true planar state of one moving body
struct BodySample {
  std::string name;                    // "robot_3", "blue", "cart_1"
  BodyKind kind{BodyKind::kObstacle};  // what it is
  std::uint32_t robot_id{0};           // robots: their id; others 0
  double x_m{0.0};                     // robots/intruders: origin (mid-axle); obstacles: footprint centre
  double y_m{0.0};                     // as x_m
  double yaw_rad{0.0};                 // heading
  double vx_m_s{0.0};                  // velocity x
  double vy_m_s{0.0};                  // velocity y
  // ground speed
  double speed_m_s() const { return std::hypot(vx_m_s, vy_m_s); }
};

// one intruder as one robot's camera truly sees it
struct ViewSample {
  std::uint32_t robot_id{0};  // whose camera
  std::string intruder;       // which intruder
  std::uint32_t pixels{0};    // visible pixels
  double distance_m{kNaN};    // true distance camera -> intruder centre
};

// two bodies touching since the previous truth frame
struct ContactSample {
  std::string a;  // first body name
  std::string b;  // second body name
};

// the simulator's view of one robot process
struct RobotSample {
  std::uint32_t robot_id{0};             // which robot
  bool online{false};                    // a live process drives it
  std::uint64_t session{0};              // that process's session (0 when none)
  std::uint64_t frames_published{0};     // sensor frames sent to it
  std::uint64_t frames_answered{0};      // frames it answered
  std::uint64_t frames_late{0};          // lockstep frames stepped without its answer
  std::uint64_t last_answered_frame{0};  // the newest frame it answered
  double last_latency_ms{kNaN};          // sensor publish -> the answer's write (its source time), NaN before any
  std::uint32_t commands_rejected{0};    // non-finite commands
  std::uint32_t commands_clamped{0};     // commands beyond the wheel limit
  bool watchdog_stopped{false};          // wheels stopped for lack of commands
};

// the world at one sensor frame
struct TruthFrame {
  std::uint64_t frame{0};               // sensor frame number
  double t_s{0.0};                      // sim time
  double wall_time_s{0.0};              // sim's wall clock since start
  double rtf{kNaN};                     // real-time factor so far
  std::vector<BodySample> bodies;       // robots, intruders, moving obstacles
  std::vector<ViewSample> views;        // per robot camera, per visible intruder
  std::vector<ContactSample> contacts;  // pairs touching since the previous frame
  std::vector<RobotSample> robots;      // per robot process state
};

// one intruder in a robot's claim (what the robot itself measured)
struct SightingSample {
  std::string intruder;           // intruder name
  std::uint32_t pixels_left{0};   // its pixels in the image's left half
  std::uint32_t pixels_right{0};  // and in the right half
  double distance_m{kNaN};        // the robot's distance estimate (NaN without depth)
  double bearing_rad{kNaN};       // bearing of the blob in the robot's frame, + = left (NaN if unknown)
};

// one robot's decision for one frame
struct ClaimSample {
  std::uint32_t robot_id{0};             // who decides
  std::uint64_t session{0};              // its session
  std::uint64_t seq{0};                  // claim number within the session (from 0)
  std::uint64_t frame{0};                // the sensor frame decided on
  double t_s{0.0};                       // that frame's sim time
  std::string mode;                      // navigate | pursue | search | stop | escape | failsafe
  std::string target;                    // intruder followed; empty for none
  double target_distance_m{kNaN};        // the robot's distance estimate to it
  double target_bearing_rad{kNaN};       // its bearing in the robot's frame, + = left
  bool has_pose{false};                  // the robot reported its odometry pose
  double x_m{0.0};                       // that pose
  double y_m{0.0};
  double yaw_rad{0.0};
  std::vector<SightingSample> sightings; // every intruder it sees
  double decision_us{kNaN};              // time the robot spent deciding
  // what the robot itself refused so far in its session, by reason ("frames_not_the_sim", "claims_not_owner",
  // ...; the wire's RobotRefusals field names): counts only grow within a session
  std::map<std::string, std::uint64_t> robot_refused;
};

// one simulator event
struct EventSample {
  std::uint64_t seq{0};       // event number
  double t_s{0.0};            // sim time
  std::uint64_t frame{0};     // sensor frame at the time
  std::string kind;           // "sim_stopping", "collision", ... (EVENT_ prefix dropped, lowercase)
  std::uint32_t robot_id{0};  // robot concerned (0 if none)
  std::string subject;        // body names or intruder concerned
  std::string detail;         // human-readable detail
};

}  // namespace picket::monitor
