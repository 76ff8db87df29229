// the wire layer on its own: entities, QoS profiles, errors that name the call, topic names
#include <catch2/catch.hpp>
#include <string>

#include "picket/wire/error.hpp"
#include "picket/wire/participant.hpp"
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
  CHECK(history(wire::Profile::kCommand).second == 1);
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
