// the wire layer on its own: entities, QoS profiles, errors that name the call, topic names
#include <catch2/catch.hpp>
#include <algorithm>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "picket/wire/error.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "picket/wire/waitset.hpp"
#include "process.hpp"

namespace wire = picket::wire;

TEST_CASE("topic names follow robot/<id>/<stream>", "[wire]") {
  CHECK(wire::sonar_topic(3) == "robot/3/sonar");
  CHECK(wire::rgbd_topic(12) == "robot/12/rgbd");
  CHECK(wire::wheels_topic(0) == "robot/0/wheels");
  CHECK(wire::intruder_wheels_topic("blue") == "intruder/blue/wheels");
}

TEST_CASE("entities are created and deleted with their owners", "[wire]") {
  picket::testing::isolate_dds();
  dds_entity_t writer_handle = 0;
  {
    wire::Participant participant;
    REQUIRE(participant.handle() > 0);
    wire::Writer<picket_msg_SonarScan> writer(participant, wire::sonar_topic(1), wire::Profile::kSensor);
    writer_handle = writer.handle();
    REQUIRE(writer_handle > 0);
    wire::Writer<picket_msg_SonarScan> moved = std::move(writer);
    CHECK(moved.handle() == writer_handle);
    CHECK(writer.handle() == 0);
  }
  // the writer went with its owner: using its handle now fails
  dds_qos_t* q = dds_create_qos();
  CHECK(dds_get_qos(writer_handle, q) < 0);
  dds_delete_qos(q);
}

TEST_CASE("a reader and writer in one process exchange a sample; wait times out when empty", "[wire]") {
  picket::testing::isolate_dds();
  wire::Participant participant;
  wire::Reader<picket_msg_WheelCommand> reader(participant, wire::wheels_topic(5), wire::Profile::kCommand);
  wire::Writer<picket_msg_WheelCommand> writer(participant, wire::wheels_topic(5), wire::Profile::kCommand);
  REQUIRE(writer.wait_for_readers(1, std::chrono::seconds(5)));
  CHECK_FALSE(reader.wait(DDS_MSECS(20)));
  picket_msg_WheelCommand cmd{};
  cmd.robot_id = 5;
  cmd.answers_frame = 42;
  cmd.left_rad_s = 1.5;
  cmd.right_rad_s = -0.5;
  REQUIRE(writer.write(cmd));
  REQUIRE(reader.wait(DDS_SECS(2)));
  auto samples = reader.take();
  REQUIRE(samples.size() == 1);
  CHECK(samples[0].answers_frame == 42);
  CHECK(samples[0].left_rad_s == 1.5);
  CHECK(samples[0].right_rad_s == -0.5);
}

TEST_CASE("QoS profiles carry what the topics need", "[wire]") {
  auto reliability = [](wire::Profile p) {
    dds_reliability_kind_t kind{};
    dds_duration_t blocking = 0;
    REQUIRE(dds_qget_reliability(wire::make_qos(p).get(), &kind, &blocking));
    return std::pair{kind, blocking};
  };
  auto durability = [](wire::Profile p) {
    dds_durability_kind_t kind{};
    REQUIRE(dds_qget_durability(wire::make_qos(p).get(), &kind));
    return kind;
  };
  auto history = [](wire::Profile p) {
    dds_history_kind_t kind{};
    int32_t depth = 0;
    REQUIRE(dds_qget_history(wire::make_qos(p).get(), &kind, &depth));
    return std::pair{kind, depth};
  };
  for (auto p : {wire::Profile::kSensor, wire::Profile::kCommand, wire::Profile::kPresence, wire::Profile::kClaim,
                 wire::Profile::kTruth, wire::Profile::kEvent, wire::Profile::kOverride}) {
    INFO(wire::profile_name(p));
    CHECK(reliability(p).first == DDS_RELIABILITY_RELIABLE);
    // writers never block a control loop for long
    CHECK(reliability(p).second <= DDS_MSECS(20));
    CHECK(history(p).first == DDS_HISTORY_KEEP_LAST);
  }
  CHECK(history(wire::Profile::kSensor).second == 1);
  // deeper than one, so a second writer on a robot's wheels cannot displace the owner's newest command
  CHECK(history(wire::Profile::kCommand).second > 1);
  CHECK(durability(wire::Profile::kPresence) == DDS_DURABILITY_TRANSIENT_LOCAL);
  CHECK(durability(wire::Profile::kEvent) == DDS_DURABILITY_TRANSIENT_LOCAL);
  CHECK(durability(wire::Profile::kSensor) == DDS_DURABILITY_VOLATILE);
  dds_liveliness_kind_t lk{};
  dds_duration_t lease = 0;
  REQUIRE(dds_qget_liveliness(wire::make_qos(wire::Profile::kPresence).get(), &lk, &lease));
  CHECK(lk == DDS_LIVELINESS_AUTOMATIC);
  CHECK(lease == DDS_SECS(1));
}

TEST_CASE("errors name the call, the subject and the return code", "[wire]") {
  CHECK_NOTHROW(wire::check(0, "dds_write"));
  try {
    wire::check(DDS_RETCODE_BAD_PARAMETER, "dds_create_writer", "robot/3/wheels");
    FAIL("check did not throw");
  } catch (const wire::DdsError& e) {
    CHECK(std::string(e.what()) == "dds_create_writer(robot/3/wheels): BAD_PARAMETER");
    CHECK(e.code() == DDS_RETCODE_BAD_PARAMETER);
  }
  picket::testing::isolate_dds();
  wire::Participant participant;
  // an invalid topic name is refused by Cyclone and the error names our call and the topic
  try {
    wire::Topic<picket_msg_SonarScan> bad(participant, "robot/1/so*nar", wire::Profile::kSensor);
    FAIL("invalid topic name accepted");
  } catch (const wire::DdsError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("dds_create_topic(robot/1/so*nar): "));
  }
}

TEST_CASE("PICKET_DDS_DOMAIN is validated", "[wire]") {
  ::setenv("PICKET_DDS_DOMAIN", "banana", 1);
  CHECK_THROWS_WITH(wire::domain_from_env(), Catch::Contains("PICKET_DDS_DOMAIN='banana'"));
  ::setenv("PICKET_DDS_DOMAIN", "7", 1);
  CHECK(wire::domain_from_env() == 7);
  ::unsetenv("PICKET_DDS_DOMAIN");
  CHECK(wire::domain_from_env() == 0);
}

TEST_CASE("a shutdown request triggers an attached waitset", "[wire]") {
  wire::ShutdownSignal shutdown;
  picket::testing::isolate_dds();
  wire::Participant participant;
  wire::Reader<picket_msg_SonarScan> reader(participant, wire::sonar_topic(9), wire::Profile::kSensor);
  shutdown.attach(participant.handle(), reader.waitset());
  CHECK_FALSE(reader.wait(DDS_MSECS(10)));
  shutdown.request();
  CHECK(shutdown.requested());
  CHECK(reader.wait(DDS_SECS(1)));
}

// the wire helpers' own tests read the raw fields the helpers set (_length, _buffer, _release), and build a
// sequence that names elements it has no buffer for on purpose: the one place tests touch them directly
TEST_CASE("strings and vectors are borrowed into samples; sequences are viewed as spans", "[wire]") {
  std::string name = "robot_3";
  const std::string scenario = "thesis";
  picket_msg_BodyTruth body{};
  body.name = wire::borrow(name);
  CHECK(body.name == name.data());
  picket_msg_WorldTruth truth{};
  truth.scenario = wire::borrow(scenario);
  CHECK(wire::view(truth.scenario) == "thesis");
  CHECK(wire::view(static_cast<const char*>(nullptr)).empty());

  const std::vector<picket_msg_BodyTruth> bodies{body, body};
  truth.bodies = wire::borrow_seq(bodies);
  CHECK(truth.bodies._length == 2);
  CHECK(truth.bodies._maximum == 2);
  CHECK_FALSE(truth.bodies._release);  // Cyclone must never free what we lend it
  const auto span = wire::view(truth.bodies);
  REQUIRE(span.size() == 2);
  CHECK(span.data() == bodies.data());
  CHECK(wire::view(span[1].name) == "robot_3");

  const std::vector<picket_msg_CameraTruth> none;
  truth.views = wire::borrow_seq(none);
  CHECK(truth.views._length == 0);
  CHECK(truth.views._buffer == nullptr);
  CHECK(wire::view(truth.views).empty());

  const std::vector<std::uint8_t> rgb{1, 2, 3, 4, 5, 6};
  picket_msg_RgbdFrame frame{};
  frame.color = wire::borrow_seq(std::span<const std::uint8_t>(rgb).subspan(3));
  CHECK(frame.color._length == 3);
  CHECK(wire::view(frame.color)[0] == 4);
  CHECK(wire::length(frame.color) == 3);
}

TEST_CASE("a sequence naming elements it has no buffer for views as empty; length says what it claims", "[wire]") {
  picket_msg_Claim claim{};
  CHECK(wire::length(claim.sightings) == 0);
  CHECK(wire::view(claim.sightings).empty());
  claim.sightings._length = 5;  // what a broken or hostile sample may say
  claim.sightings._buffer = nullptr;
  CHECK(wire::length(claim.sightings) == 5);
  CHECK(wire::view(claim.sightings).empty());  // never a span over nothing
  picket_msg_Sighting two[2]{};
  wire::assign(two[1].intruder, "green");
  claim.sightings = wire::borrow_seq(std::span<const picket_msg_Sighting>(two));
  CHECK(wire::length(claim.sightings) == 2);
  REQUIRE(wire::view(claim.sightings).size() == 2);
  CHECK(wire::view(wire::view(claim.sightings)[1].intruder) == "green");
}

TEST_CASE("a borrowed sample survives the write: the reader gets every byte", "[wire]") {
  picket::testing::isolate_dds();
  wire::Participant participant;
  wire::Reader<picket_msg_WorldTruth> reader(participant, std::string(wire::kSimTruthTopic), wire::Profile::kTruth);
  wire::Writer<picket_msg_WorldTruth> writer(participant, std::string(wire::kSimTruthTopic), wire::Profile::kTruth);
  REQUIRE(writer.wait_for_readers(1, std::chrono::seconds(5)));
  const std::string scenario = "borrowed";
  std::vector<std::string> names{"robot_1", "blue"};
  std::vector<picket_msg_BodyTruth> bodies(2);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    bodies[i].name = wire::borrow(names[i]);
    bodies[i].x_m = static_cast<double>(i) + 0.5;
  }
  picket_msg_WorldTruth t{};
  t.frame = 7;
  t.scenario = wire::borrow(scenario);
  t.bodies = wire::borrow_seq(bodies);
  REQUIRE(writer.write(t));
  CHECK(writer.wait_for_acks(DDS_SECS(2)));
  REQUIRE(reader.wait(DDS_SECS(2)));
  auto samples = reader.take();
  REQUIRE(samples.size() == 1);
  CHECK(wire::view(samples[0].scenario) == "borrowed");
  const auto got = wire::view(samples[0].bodies);
  REQUIRE(got.size() == 2);
  CHECK(wire::view(got[1].name) == "blue");
  CHECK(got[1].x_m == 1.5);
  CHECK(writer.failed_writes() == 0);
}

TEST_CASE("a sample's writer is known by its GUID and its participant's", "[wire]") {
  picket::testing::isolate_dds();
  wire::Participant mine;
  wire::Participant other;
  wire::Reader<picket_msg_WheelCommand> reader(mine, wire::wheels_topic(4), wire::Profile::kCommand);
  wire::Writer<picket_msg_WheelCommand> own(mine, wire::wheels_topic(4), wire::Profile::kCommand);
  wire::Writer<picket_msg_WheelCommand> foreign(other, wire::wheels_topic(4), wire::Profile::kCommand);
  REQUIRE(own.wait_for_readers(1, std::chrono::seconds(5)));
  REQUIRE(foreign.wait_for_readers(1, std::chrono::seconds(5)));
  picket_msg_WheelCommand c{};
  c.robot_id = 4;
  c.answers_frame = 1;
  REQUIRE(own.write(c));
  c.answers_frame = 2;
  REQUIRE(foreign.write(c));
  std::map<std::uint64_t, wire::PublicationIdentity> by_frame;
  for (int i = 0; i < 100 && by_frame.size() < 2; ++i) {
    reader.wait(DDS_MSECS(50));
    auto s = reader.take();
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (!s.info(k).valid_data) continue;
      auto id = reader.publication_identity(s.info(k).publication_handle);
      REQUIRE(id);
      by_frame[s[k].answers_frame] = *id;
    }
  }
  REQUIRE(by_frame.size() == 2);
  // both sent on the same key with the same payload fields; only DDS tells them apart
  CHECK(by_frame[1].participant != by_frame[2].participant);
  CHECK(by_frame[1].writer != by_frame[2].writer);
  // a GUID's first 12 bytes are its participant's prefix
  CHECK(std::equal(by_frame[1].writer.begin(), by_frame[1].writer.begin() + 12, by_frame[1].participant.begin()));
  CHECK(wire::guid_text(by_frame[1].writer).size() == 35);
}
