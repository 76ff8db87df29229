// picket-ros2-fastdds-peer: a ROS 2 node's DDS as code we did not write sees it. Fast DDS (the DDS that
// ROS 2 uses by default), with the shipped loopback profile, subscribes to one robot's colour image
// (sensor-data QoS: best effort), depth image and one sonar Range (ROS's default QoS: reliable), and
// publishes geometry_msgs/Twist on its cmd_vel (default QoS) for a while, then a zero Twist. The ROS
// types are written here by hand with Fast CDR (fastddsgen is a Java tool; see docs/DECISIONS.md), from
// the same .msg field lists, so nothing of picket's IDL or Cyclone's code is in this program.
//
// usage: picket-ros2-fastdds-peer PROFILE_XML DOMAIN ROBOT_ID SECONDS LINEAR_X ANGULAR_Z
// prints "summary images N width W height H encoding E image_bytes B depth N depth_encoding E ranges N
// range R frame F twists N" and exits 0 when it received at least one image, depth image and range.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace eprosima::fastdds::dds;
using eprosima::fastcdr::Cdr;
using eprosima::fastcdr::FastBuffer;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// ---- the ROS 2 messages, as plain structs
struct Header {
  std::int32_t sec{0};
  std::uint32_t nanosec{0};
  std::string frame_id;
};
struct Image {
  Header header;
  std::uint32_t height{0};
  std::uint32_t width{0};
  std::string encoding;
  std::uint8_t is_bigendian{0};
  std::uint32_t step{0};
  std::vector<std::uint8_t> data;
};
struct Range {
  Header header;
  std::uint8_t radiation_type{0};
  float field_of_view{0};
  float min_range{0};
  float max_range{0};
  float range{0};
};
struct Twist {
  double lx{0}, ly{0}, lz{0}, ax{0}, ay{0}, az{0};
};

void read(Cdr& c, Header& h) { c >> h.sec >> h.nanosec >> h.frame_id; }
void read(Cdr& c, Image& m) {
  read(c, m.header);
  c >> m.height >> m.width >> m.encoding >> m.is_bigendian >> m.step >> m.data;
}
void read(Cdr& c, Range& m) {
  read(c, m.header);
  c >> m.radiation_type >> m.field_of_view >> m.min_range >> m.max_range >> m.range;
}
void write(Cdr& c, const Twist& t) { c << t.lx << t.ly << t.lz << t.ax << t.ay << t.az; }

// a TopicDataType for one of them: XCDR1 (plain CDR) with its encapsulation header, no key
template <class T>
class RosType : public TopicDataType {
 public:
  RosType(const char* dds_name, std::uint32_t initial_size) {
    setName(dds_name);
    m_typeSize = initial_size;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    if constexpr (std::is_same_v<T, Twist>) {
      FastBuffer fb(reinterpret_cast<char*>(payload->data), payload->max_size);
      Cdr c(fb, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
      payload->encapsulation = c.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      try {
        c.serialize_encapsulation();
        write(c, *static_cast<const Twist*>(data));
      } catch (const eprosima::fastcdr::exception::Exception&) {
        return false;
      }
      payload->length = static_cast<std::uint32_t>(c.getSerializedDataLength());
      return true;
    } else {
      (void)data;
      (void)payload;
      return false;  // only read here
    }
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    FastBuffer fb(reinterpret_cast<char*>(payload->data), payload->length);
    Cdr c(fb, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
    try {
      c.read_encapsulation();
      payload->encapsulation = c.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      if constexpr (!std::is_same_v<T, Twist>) read(c, *static_cast<T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void*) override {
    return [this] { return m_typeSize; };
  }
  void* createData() override { return new T(); }
  void deleteData(void* data) override { delete static_cast<T*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

constexpr std::uint32_t kTwistSize = 4 + 6 * 8;  // encapsulation + six doubles

DataReaderQos reader_qos(bool reliable) {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  q.reliability().kind = reliable ? RELIABLE_RELIABILITY_QOS : BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = reliable ? 10 : 5;  // rclcpp's default and sensor-data depths
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return q;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s PROFILE_XML DOMAIN ROBOT_ID SECONDS LINEAR_X ANGULAR_Z\n", argv[0]);
    return 2;
  }
  const std::string profile = argv[1];
  const int domain = std::stoi(argv[2]);
  const std::string ns = std::string("rt/robot_") + argv[3] + "/";
  const double seconds = std::stod(argv[4]);
  Twist drive;
  drive.lx = std::stod(argv[5]);
  drive.az = std::stod(argv[6]);

  auto* factory = DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "could not load the Fast DDS profile %s\n", profile.c_str());
    return 1;
  }
  DomainParticipant* p = factory->create_participant_with_profile(domain, "picket_loopback");
  if (p == nullptr) {
    std::fprintf(stderr, "could not create a Fast DDS participant in domain %d\n", domain);
    return 1;
  }
  TypeSupport image_type(new RosType<Image>("sensor_msgs::msg::dds_::Image_", 4096));
  TypeSupport range_type(new RosType<Range>("sensor_msgs::msg::dds_::Range_", 256));
  TypeSupport twist_type(new RosType<Twist>("geometry_msgs::msg::dds_::Twist_", kTwistSize));
  image_type.register_type(p);
  range_type.register_type(p);
  twist_type.register_type(p);
  Topic* image_topic = p->create_topic(ns + "camera/image_raw", image_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* depth_topic = p->create_topic(ns + "camera/depth/image_raw", image_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* range_topic = p->create_topic(ns + "sonar/so3", range_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* twist_topic = p->create_topic(ns + "cmd_vel", twist_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataReader* image_reader = sub->create_datareader(image_topic, reader_qos(false));  // sensor data
  DataReader* depth_reader = sub->create_datareader(depth_topic, reader_qos(true));   // ROS default
  DataReader* range_reader = sub->create_datareader(range_topic, reader_qos(true));
  DataWriterQos wq = DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  wq.history().kind = KEEP_LAST_HISTORY_QOS;
  wq.history().depth = 10;
  DataWriter* twist_writer = pub->create_datawriter(twist_topic, wq);
  if (image_reader == nullptr || depth_reader == nullptr || range_reader == nullptr || twist_writer == nullptr) {
    std::fprintf(stderr, "could not create the Fast DDS endpoints\n");
    return 1;
  }

  std::uint64_t images = 0, depths = 0, ranges = 0, twists = 0;
  Image last_image, last_depth;
  Range last_range;
  const auto start = std::chrono::steady_clock::now();
  auto next_twist = start;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    if (std::chrono::steady_clock::now() >= next_twist) {
      twist_writer->write(&drive);  // 10 Hz, as a teleop node sends
      ++twists;
      next_twist += std::chrono::milliseconds(100);
    }
    SampleInfo info;
    Image im;
    while (image_reader->take_next_sample(&im, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        ++images;
        last_image = std::move(im);
      }
    }
    while (depth_reader->take_next_sample(&im, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        ++depths;
        last_depth = std::move(im);
      }
    }
    Range r;
    while (range_reader->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        ++ranges;
        last_range = r;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const Twist stop;
  for (int i = 0; i < 3; ++i) {
    twist_writer->write(const_cast<Twist*>(&stop));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::printf("summary images %llu width %u height %u encoding %s image_bytes %zu step %u depth %llu depth_encoding %s "
              "depth_bytes %zu ranges %llu range %.3f max_range %.3f frame %s twists %llu\n",
              static_cast<unsigned long long>(images), last_image.width, last_image.height,
              last_image.encoding.empty() ? "-" : last_image.encoding.c_str(), last_image.data.size(), last_image.step,
              static_cast<unsigned long long>(depths), last_depth.encoding.empty() ? "-" : last_depth.encoding.c_str(),
              last_depth.data.size(), static_cast<unsigned long long>(ranges), static_cast<double>(last_range.range),
              static_cast<double>(last_range.max_range),
              last_range.header.frame_id.empty() ? "-" : last_range.header.frame_id.c_str(),
              static_cast<unsigned long long>(twists));
  std::fflush(stdout);
  p->delete_contained_entities();
  factory->delete_participant(p);
  return images > 0 && depths > 0 && ranges > 0 ? 0 : 1;
}
