// picket-teleop --intruder NAME: a person drives one intruder from the keyboard, as the thesis did by hand.
// Keys: w forward, s back, a left, d right, space stop, q quit (hands the intruder back to its script).
// Reads stdin (raw mode when it is a terminal, so keys act at once; a pipe works too, for tests).
#include <CLI/CLI.hpp>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <string>

#include "picket/wire/log.hpp"
#include "picket/wire/sample.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/waitset.hpp"

namespace wire = picket::wire;

namespace {

// keeps the terminal in raw mode while it lives
class RawTerminal {
 public:
  RawTerminal() {
    if (::isatty(STDIN_FILENO) == 0 || ::tcgetattr(STDIN_FILENO, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = ::tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) (void)::tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

 private:
  termios saved_{};
  bool active_{false};
};

}  // namespace

int main(int argc, char** argv) {
  wire::ShutdownSignal shutdown;
  CLI::App app{"picket-teleop: drive one intruder from the keyboard (w/a/s/d, space stops, q quits)"};
  std::string intruder;
  double speed_rad_s = 3.0;  // wheel speed for "forward"
  double turn_rad_s = 1.0;   // added to one wheel, taken from the other, for a turn
  app.add_option("--intruder", intruder, "intruder name (as in the scenario)")->required();
  app.add_option("--speed", speed_rad_s, "forward wheel speed, rad/s")->check(CLI::PositiveNumber);
  app.add_option("--turn", turn_rad_s, "turning difference, rad/s")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  wire::init_logging("picket-teleop");
  if (intruder.size() > picket_msg_MAX_INTRUDER_NAME_LENGTH) {  // no scenario has such a name (the loader refuses it)
    spdlog::error("--intruder: a name of at most {} characters (it has {})", picket_msg_MAX_INTRUDER_NAME_LENGTH,
                  intruder.size());
    return 2;
  }
  try {
    wire::Participant participant;
    wire::Writer<picket_msg_IntruderOverride> writer(participant, wire::intruder_wheels_topic(intruder),
                                                     wire::Profile::kOverride);
    RawTerminal terminal;
    spdlog::info("driving intruder '{}': w/a/s/d, space stops, q quits", intruder);
    double forward = 0.0, turn = 0.0;
    bool active = false;
    auto publish = [&] {
      picket_msg_IntruderOverride o{};
      wire::assign(o.name, intruder);
      o.active = active;
      o.left_rad_s = forward - turn;
      o.right_rad_s = forward + turn;
      writer.write(o);
    };
    constexpr int kRepublishMs = 200;  // a standing override is repeated, so a late-joining sim gets it
    bool quit = false;
    while (!quit && !shutdown.requested()) {
      pollfd in{STDIN_FILENO, POLLIN, 0};
      const int ready = ::poll(&in, 1, kRepublishMs);
      if (ready > 0) {
        char c = 0;
        const ssize_t n = ::read(STDIN_FILENO, &c, 1);
        if (n <= 0) break;  // end of input: stop like q
        active = true;
        switch (c) {
          case 'w': forward = std::min(forward + speed_rad_s, 2.0 * speed_rad_s); turn = 0.0; break;
          case 's': forward = std::max(forward - speed_rad_s, -2.0 * speed_rad_s); turn = 0.0; break;
          case 'a': turn = turn_rad_s; break;
          case 'd': turn = -turn_rad_s; break;
          case ' ': forward = 0.0; turn = 0.0; break;
          case 'q': quit = true; break;
          default: continue;
        }
      }
      if (active) publish();
    }
    // hand the intruder back to its script
    active = false;
    forward = turn = 0.0;
    publish();
    // the release reaches the sim before the participant goes; a sim that is gone cannot acknowledge: bounded
    constexpr dds_duration_t kReleaseAckTimeout = DDS_SECS(1);
    if (!writer.wait_for_acks(kReleaseAckTimeout)) {
      spdlog::warn("the sim did not acknowledge the release of intruder '{}' within 1 s", intruder);
      return 1;
    }
    spdlog::info("released intruder '{}'", intruder);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
