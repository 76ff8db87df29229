// picket-responder: a trivial stand-in for N robot processes (benchmarks, lockstep tests). It announces
// robots FIRST..FIRST+N-1 and answers every sonar frame with a fixed wheel command, at once.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <memory>
#include <vector>

#include "picket/wire/log.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/waitset.hpp"
#include "responder_convert.hpp"

namespace wire = picket::wire;

namespace {
const std::string kPolicy = "responder";  // the policy name its presence carries
constexpr dds_duration_t kAckTimeout = DDS_SECS(2);  // at exit: the last answers reach the sim
}  // namespace

int main(int argc, char** argv) {
  wire::ShutdownSignal shutdown;
  CLI::App app{"picket-responder: answers every sonar frame of N robots with a fixed command"};
  std::uint32_t first = 1, count = 1;
  double left = 0.0, right = 0.0;
  app.add_option("--first", first, "first robot id");
  app.add_option("--robots", count, "number of robots")->check(CLI::PositiveNumber);
  app.add_option("--left", left, "left wheel rad/s");
  app.add_option("--right", right, "right wheel rad/s");
  CLI11_PARSE(app, argc, argv);
  wire::init_logging("picket-responder");
  try {
    wire::Participant participant;
    wire::WaitSet waitset(participant);
    shutdown.attach(participant.handle(), waitset.handle());
    wire::Writer<picket_msg_RobotPresence> presence(participant, std::string(wire::kFleetRobotsTopic),
                                                    wire::Profile::kPresence);
    struct Link {
      std::unique_ptr<wire::Reader<picket_msg_SonarScan>> sonar;
      std::unique_ptr<wire::Writer<picket_msg_WheelCommand>> wheels;
    };
    std::vector<Link> links;
    const std::uint64_t session = static_cast<std::uint64_t>(::getpid()) << 20;
    for (std::uint32_t id = first; id < first + count; ++id) {
      Link l;
      l.sonar = std::make_unique<wire::Reader<picket_msg_SonarScan>>(participant, wire::sonar_topic(id),
                                                                     wire::Profile::kSensor);
      l.wheels = std::make_unique<wire::Writer<picket_msg_WheelCommand>>(participant, wire::wheels_topic(id),
                                                                         wire::Profile::kCommand);
      l.sonar->attach_to(waitset.handle());
      links.push_back(std::move(l));
      presence.write(picket::responder::to_presence(id, session + id, static_cast<std::uint32_t>(::getpid()), kPolicy));
    }
    spdlog::info("answering robots {}..{} with ({}, {}) rad/s", first, first + count - 1, left, right);
    std::uint64_t answered = 0;
    while (!shutdown.requested()) {
      waitset.wait(DDS_MSECS(200));
      for (std::uint32_t i = 0; i < count; ++i) {
        auto samples = links[i].sonar->take();
        for (std::size_t k = 0; k < samples.size(); ++k) {
          if (!samples.info(k).valid_data) continue;
          links[i].wheels->write(
              picket::responder::to_answer(first + i, session + first + i, samples[k].frame, left, right));
          ++answered;
        }
      }
    }
    spdlog::info("stopping after {} answers", answered);
    for (const Link& l : links) (void)l.wheels->wait_for_acks(kAckTimeout);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
