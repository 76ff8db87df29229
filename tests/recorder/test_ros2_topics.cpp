// the ROS-typed channels of a recording: picket samples (serialised as the sim sends them) convert to the
// ROS 2 messages the bridge publishes, whose CDR is laid out as XCDR1 (checked against bytes built by
// hand) and decodes back to the values; the ros2msg schemas carry every dependency, once, in the MCAP
// convention (checked by a small reader of the .msg grammar written here), and are byte for byte the
// definitions vendored in tests/recorder/ros2msg (ROS 2 Humble's, composed as rosbag2 does: README there)
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "cdr_decode.hpp"
#include "picket/ros2/types.hpp"
#include "picket/wire/sample.hpp"
#include "ros2_topics.hpp"

using namespace picket::recorder;

namespace {

struct Cdr {
  std::vector<std::uint8_t> b{0x00, 0x01, 0x00, 0x00};
  void align(std::size_t n) {
    while ((b.size() - 4) % n != 0) b.push_back(0);
  }
  template <class T>
  void put(T v) {
    align(sizeof(T));
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    b.insert(b.end(), raw, raw + sizeof(T));
  }
  void str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
};

const Ros2Message* find(const Ros2Conversion& c, const std::string& topic) {
  for (const Ros2Message& m : c.messages) {
    if (m.topic == topic) return &m;
  }
  return nullptr;
}

template <class T>
DecodedSample decode(const Ros2Message& m) {
  std::string error;
  auto d = decode_cdr(m.type->descriptor, m.cdr, error);
  INFO(error);
  REQUIRE(d.has_value());
  return std::move(*d);
}

// ros2msg: blocks split at lines of '='; the first is the main type, each other starts `MSG: pkg/Type`
struct MsgFile {
  std::string main;
  std::map<std::string, std::string> deps;  // name -> text
  std::vector<std::string> order;
};
MsgFile split(const std::string& schema, std::string& error) {
  MsgFile f;
  std::istringstream in(schema);
  std::string line;
  std::string* cur = &f.main;
  bool expect_msg = false;
  while (std::getline(in, line)) {
    if (line.size() >= 3 && line.find_first_not_of('=') == std::string::npos) {
      expect_msg = true;
      continue;
    }
    if (expect_msg) {
      expect_msg = false;
      if (line.rfind("MSG: ", 0) != 0) {
        error = "a separator not followed by MSG: (" + line + ")";
        return f;
      }
      const std::string name = line.substr(5);
      if (f.deps.contains(name)) error = "dependency " + name + " twice";
      f.order.push_back(name);
      cur = &f.deps[name];
      continue;
    }
    *cur += line + "\n";
  }
  return f;
}
// every non-primitive field type of `text` (in package `pkg`), as pkg/Type
std::set<std::string> used_types(const std::string& text, const std::string& pkg) {
  static const std::set<std::string> prim = {"bool",   "byte",   "char",   "float32", "float64", "int8",
                                             "uint8",  "int16",  "uint16", "int32",   "uint32",  "int64",
                                             "uint64", "string", "wstring"};
  std::set<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string type, name;
    if (!(ls >> type >> name) || type[0] == '#' || name.find('=') != std::string::npos) continue;
    type = type.substr(0, type.find('['));
    if (prim.contains(type)) continue;
    out.insert(type.find('/') == std::string::npos ? pkg + "/" + type : type);
  }
  return out;
}

}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const picket::ros2_bridge::SensorModel kDefaults{};

TEST_CASE("ros2msg schemas are the vendored ROS 2 definitions, composed as rosbag2 composes them", "[ros2][record]") {
  REQUIRE(ros2_types().size() == 6);
  for (const RecordedType& t : ros2_types()) {
    std::string file(t.name);
    for (std::size_t p; (p = file.find('/')) != std::string::npos;) file.replace(p, 1, "__");
    const std::string path = std::string(PICKET_SOURCE_DIR) + "/tests/recorder/ros2msg/" + file + ".msg";
    INFO(t.name << " vs " << path);
    const std::string want = read_text(path);
    REQUIRE_FALSE(want.empty());
    CHECK(std::string(t.schema) == want);
    CHECK(ros2msg_definition(t.name) == want);
  }
  // a dependency's own name form works too; an unknown type is an error, not an empty schema
  CHECK(ros2msg_definition("rosgraph_msgs/Clock") == ros2msg_definition("rosgraph_msgs/msg/Clock"));
  CHECK_THROWS_AS(ros2msg_definition("sensor_msgs/msg/LaserScan"), std::out_of_range);
}

TEST_CASE("ros2msg schemas carry every dependency once, in the MCAP convention", "[ros2][record]") {
  REQUIRE(ros2_types().size() == 6);
  for (const RecordedType& t : ros2_types()) {
    INFO(t.name);
    CHECK(t.schema_encoding == "ros2msg");
    std::string error;
    const MsgFile f = split(std::string(t.schema), error);
    CHECK(error.empty());
    const std::string name(t.name);
    const std::string pkg = name.substr(0, name.find('/'));
    std::set<std::string> needed = used_types(f.main, pkg);
    std::set<std::string> seen;
    // closure: every type used anywhere has its block, and every block is used
    while (!needed.empty()) {
      const std::string n = *needed.begin();
      needed.erase(needed.begin());
      if (!seen.insert(n).second) continue;
      INFO("needs " << n);
      REQUIRE(f.deps.contains(n));
      for (const std::string& u : used_types(f.deps.at(n), n.substr(0, n.find('/')))) needed.insert(u);
    }
    CHECK(seen.size() == f.deps.size());
  }
  CHECK(find_ros2_type("sensor_msgs/msg/Image") != nullptr);
  CHECK(find_ros2_type("sensor_msgs/Image") == nullptr);
}

TEST_CASE("a sonar scan becomes eight sensor_msgs/Range, laid out as XCDR1", "[ros2][record]") {
  picket_msg_SonarScan s{};
  s.robot_id = 3;
  s.frame = 12;
  s.sim_time_ns = 1'500'000'000;
  for (int k = 0; k < 8; ++k) s.range_m[k] = 0.5f + 0.25f * static_cast<float>(k);
  s.range_m[2] = INFINITY;
  const auto cdr = serialize_cdr(picket::wire::TypeSupport<picket_msg_SonarScan>::descriptor(), &s);
  picket::ros2_bridge::SensorModel model;
  model.sonar.cone_half_angle_deg = 10.0;  // the scenario's, not a default
  const picket::scenario::SonarSettings& set = model.sonar;
  Ros2Converter conv(model);
  const Ros2Conversion c = conv.convert("picket::msg::SonarScan", cdr);
  REQUIRE(c.error.empty());
  REQUIRE(c.messages.size() == 8);
  const Ros2Message* m = find(c, "/robot_3/sonar/so1");
  REQUIRE(m != nullptr);
  CHECK(m->type->name == "sensor_msgs/msg/Range");
  // by hand: Header{Time{sec, nanosec}, frame_id}, radiation_type, fov, min, max, range
  Cdr want;
  want.put<std::int32_t>(1);
  want.put<std::uint32_t>(500'000'000);
  want.str("robot_3/so1");
  want.put<std::uint8_t>(0);
  want.put<float>(static_cast<float>(2.0 * set.cone_half_angle_deg * M_PI / 180.0));
  want.put<float>(static_cast<float>(set.min_range_m));
  want.put<float>(static_cast<float>(set.max_range_m));
  want.put<float>(0.75f);
  CHECK(m->cdr == want.b);
  const auto d = decode<picket::ros2::Range>(*find(c, "/robot_3/sonar/so2"));
  CHECK(std::isinf(d.as<picket::ros2::Range>().range));
}

TEST_CASE("a camera frame becomes sensor_msgs/Image rgb8; a malformed one is refused", "[ros2][record]") {
  std::vector<std::uint8_t> rgb(4 * 3 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 7);
  std::vector<std::uint16_t> depth(4 * 3, 1234);
  picket_msg_RgbdFrame f{};
  f.robot_id = 2;
  f.sim_time_ns = 2'000'000'016;
  f.intrinsics.width_px = 4;
  f.intrinsics.height_px = 3;
  f.intrinsics.fx_px = f.intrinsics.fy_px = 3.0;
  f.intrinsics.cx_px = 2.0;
  f.intrinsics.cy_px = 1.5;
  f.color = picket::wire::borrow_seq(rgb);
  f.depth_mm = picket::wire::borrow_seq(depth);
  const auto* desc = picket::wire::TypeSupport<picket_msg_RgbdFrame>::descriptor();
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(1000 + 300 * i);
  depth[5] = 0;  // no reading
  f.depth_mm = picket::wire::borrow_seq(depth);
  Ros2Converter conv(kDefaults);
  const Ros2Conversion c = conv.convert("picket::msg::RgbdFrame", serialize_cdr(desc, &f));
  REQUIRE(c.error.empty());
  REQUIRE(c.messages.size() == 4);
  REQUIRE(c.messages[0].topic == "/robot_2/camera/image_raw");
  const auto d = decode<picket::ros2::Image>(c.messages[0]);
  const auto& im = d.as<picket::ros2::Image>();
  CHECK(im.header.stamp.sec == 2);
  CHECK(im.header.stamp.nanosec == 16);
  CHECK(std::string(im.header.frame_id) == "robot_2/camera_optical_frame");
  CHECK(std::string(im.encoding) == "rgb8");
  CHECK(im.width == 4);
  CHECK(im.height == 3);
  CHECK(im.step == 12);
  const auto data = picket::wire::view(im.data);
  CHECK(std::vector<std::uint8_t>(data.begin(), data.end()) == rgb);
  // depth: 16UC1, millimetres as the sim sent them (0 stays 0: REP 118's "no reading")
  const Ros2Message* dm = find(c, "/robot_2/camera/depth/image_raw");
  REQUIRE(dm != nullptr);
  CHECK(dm->type->name == "sensor_msgs/msg/Image");
  const auto dd = decode<picket::ros2::Image>(*dm);
  const auto& di = dd.as<picket::ros2::Image>();
  CHECK(std::string(di.encoding) == "16UC1");
  CHECK(std::string(di.header.frame_id) == "robot_2/camera_optical_frame");
  CHECK(di.step == 8);
  CHECK(di.is_bigendian == 0);  // x86 and arm64 hosts: little-endian, as the bytes are
  const auto draw = picket::wire::view(di.data);
  REQUIRE(draw.size() == 2 * depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    CHECK(static_cast<std::uint16_t>(draw[2 * i] | (draw[2 * i + 1] << 8)) == depth[i]);
  }
  // CameraInfo on both topics: K and P from the frame's pinhole, R = I, no distortion
  for (const char* topic : {"/robot_2/camera/camera_info", "/robot_2/camera/depth/camera_info"}) {
    INFO(topic);
    const Ros2Message* im2 = find(c, topic);
    REQUIRE(im2 != nullptr);
    CHECK(im2->type->name == "sensor_msgs/msg/CameraInfo");
    const auto ci = decode<picket::ros2::CameraInfo>(*im2);
    const auto& info = ci.as<picket::ros2::CameraInfo>();
    CHECK(info.width == 4);
    CHECK(info.height == 3);
    CHECK(std::string(info.header.frame_id) == "robot_2/camera_optical_frame");
    CHECK(std::string(info.distortion_model) == "plumb_bob");
    CHECK(picket::wire::view(info.d).size() == 5);
    CHECK(info.k[0] == 3.0);
    CHECK(info.k[2] == 2.0);
    CHECK(info.k[4] == 3.0);
    CHECK(info.k[5] == 1.5);
    CHECK(info.k[8] == 1.0);
    CHECK(info.p[3] == 0.0);
    CHECK(info.p[10] == 1.0);
    CHECK(info.r[0] == 1.0);
    CHECK(info.r[4] == 1.0);
    CHECK(info.header.stamp.nanosec == 16);
  }

  rgb.pop_back();  // one byte short of 4x3 RGB
  f.color = picket::wire::borrow_seq(rgb);
  const Ros2Conversion bad = conv.convert("picket::msg::RgbdFrame", serialize_cdr(desc, &f));
  CHECK(bad.messages.empty());
  CHECK_THAT(bad.error, Catch::Contains("35 colour bytes and 12 depths for 4x3"));
  rgb.push_back(0);
  depth.pop_back();  // the colour is whole, the depth one short
  f.color = picket::wire::borrow_seq(rgb);
  f.depth_mm = picket::wire::borrow_seq(depth);
  const Ros2Conversion short_depth = conv.convert("picket::msg::RgbdFrame", serialize_cdr(desc, &f));
  CHECK(short_depth.messages.empty());
  CHECK_THAT(short_depth.error, Catch::Contains("11 depths"));
  // bytes that are no RgbdFrame at all
  const std::vector<std::uint8_t> junk{0, 1, 0, 0, 9, 9};
  const Ros2Conversion junked = conv.convert("picket::msg::RgbdFrame", junk);
  CHECK(junked.messages.empty());
  CHECK_FALSE(junked.error.empty());
  // types without ROS counterparts: nothing, and no error
  CHECK(conv.convert("picket::msg::Claim", junk).messages.empty());
  CHECK(conv.convert("picket::msg::Claim", junk).error.empty());
}

TEST_CASE("ground truth becomes an Odometry per robot and one /tf with robots and intruders", "[ros2][record]") {
  std::vector<picket_msg_BodyTruth> bodies(4);
  auto body = [](picket_msg_BodyTruth& b, const char* name, picket_msg_BodyKind kind, std::uint32_t id, double x,
                 double yaw) {
    b.name = const_cast<char*>(name);
    b.kind = kind;
    b.robot_id = id;
    b.x_m = x;
    b.y_m = -1.0;
    b.yaw_rad = yaw;
    b.vx_m_s = 0.0;
    b.vy_m_s = 0.5;  // sideways in the world: forward for a body heading +y
    b.yaw_rate_rad_s = 0.25;
  };
  body(bodies[0], "robot_1", picket_msg_BODY_ROBOT, 1, 1.0, M_PI / 2);
  body(bodies[1], "blue", picket_msg_BODY_INTRUDER, 0, 2.0, 0.0);
  body(bodies[2], "obstacle_7", picket_msg_BODY_OBSTACLE, 0, 3.0, 0.0);
  body(bodies[3], "robot_4", picket_msg_BODY_ROBOT, 4, 4.0, NAN);  // not finite: left out
  picket_msg_WorldTruth w{};
  w.sim_time_ns = 64'000'000;
  w.scenario = const_cast<char*>("t");
  w.bodies = picket::wire::borrow_seq(bodies);
  const auto cdr = serialize_cdr(picket::wire::TypeSupport<picket_msg_WorldTruth>::descriptor(), &w);
  picket::ros2_bridge::SensorModel model;
  model.camera.mount_height_m = 0.5;  // the scenario's camera mount, not the default
  Ros2Converter conv(model);
  const Ros2Conversion c = conv.convert("picket::msg::WorldTruth", cdr);
  REQUIRE(c.error.empty());
  // odometry for robot 1, /tf, /clock, and /tf_static for the robot seen first
  REQUIRE(c.messages.size() == 4);
  const Ros2Message* odom = find(c, "/robot_1/odom");
  REQUIRE(odom != nullptr);
  const auto d = decode<picket::ros2::Odometry>(*odom);
  const auto& o = d.as<picket::ros2::Odometry>();
  CHECK(std::string(o.header.frame_id) == "world");
  CHECK(std::string(o.child_frame_id) == "robot_1/base_link");
  CHECK(o.header.stamp.nanosec == 64'000'000);
  CHECK(o.pose.pose.position.x == 1.0);
  CHECK(o.pose.pose.orientation.z == Approx(std::sqrt(0.5)));
  CHECK(o.twist.twist.linear.x == Approx(0.5));
  CHECK(o.twist.twist.linear.y == Approx(0.0).margin(1e-12));
  CHECK(o.twist.twist.angular.z == 0.25);
  const Ros2Message* tf = find(c, "/tf");
  REQUIRE(tf != nullptr);
  CHECK(tf->type->name == "tf2_msgs/msg/TFMessage");
  const auto t = decode<picket::ros2::TFMessage>(*tf);
  const auto tfs = picket::wire::view(t.as<picket::ros2::TFMessage>().transforms);
  REQUIRE(tfs.size() == 2);
  CHECK(std::string(tfs[0].child_frame_id) == "robot_1/base_link");
  CHECK(std::string(tfs[1].child_frame_id) == "blue/base_link");
  CHECK(tfs[1].transform.translation.x == 2.0);
  // the clock: the frame's sim time
  const Ros2Message* clk = find(c, "/clock");
  REQUIRE(clk != nullptr);
  CHECK(clk->type->name == "rosgraph_msgs/msg/Clock");
  const auto k = decode<picket::ros2::Clock>(*clk);
  CHECK(k.as<picket::ros2::Clock>().clock.sec == 0);
  CHECK(k.as<picket::ros2::Clock>().clock.nanosec == 64'000'000);
  // /tf_static: robot 1's eight sonars at their mounts, its camera at the scenario's mount height and the
  // optical frame turned so its z looks along base_link's x
  const Ros2Message* st = find(c, "/tf_static");
  REQUIRE(st != nullptr);
  const auto sd = decode<picket::ros2::TFMessage>(*st);
  const auto stf = picket::wire::view(sd.as<picket::ros2::TFMessage>().transforms);
  REQUIRE(stf.size() == 10);
  for (std::size_t i = 0; i < 8; ++i) {
    INFO("sonar " << i);
    const auto& m = picket::thesis::kPioneerSonars[i];
    CHECK(std::string(stf[i].header.frame_id) == "robot_1/base_link");
    CHECK(std::string(stf[i].child_frame_id) == "robot_1/so" + std::to_string(i));
    CHECK(stf[i].transform.translation.x == m.x_m);
    CHECK(stf[i].transform.translation.y == m.y_m);
    CHECK(stf[i].transform.translation.z == picket::thesis::kSonarHeight_m);
    CHECK(2.0 * std::atan2(stf[i].transform.rotation.z, stf[i].transform.rotation.w) == Approx(m.angle_deg * M_PI / 180.0));
  }
  CHECK(std::string(stf[8].child_frame_id) == "robot_1/camera_link");
  CHECK(stf[8].transform.translation.z == 0.5);
  CHECK(stf[8].transform.translation.x == model.camera.mount_forward_m);
  CHECK(std::string(stf[9].header.frame_id) == "robot_1/camera_link");
  CHECK(std::string(stf[9].child_frame_id) == "robot_1/camera_optical_frame");
  {
    // rotate the optical z axis (0, 0, 1) by q: it must come out as camera_link's x (forward), the optical
    // x (right) as -y, the optical y (down) as -z
    const auto& q = stf[9].transform.rotation;
    auto rotate = [&](double vx, double vy, double vz) {
      // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
      const double cx = q.y * vz - q.z * vy, cy = q.z * vx - q.x * vz, cz = q.x * vy - q.y * vx;
      const double ccx = q.y * cz - q.z * cy, ccy = q.z * cx - q.x * cz, ccz = q.x * cy - q.y * cx;
      return std::array<double, 3>{vx + 2 * (q.w * cx + ccx), vy + 2 * (q.w * cy + ccy), vz + 2 * (q.w * cz + ccz)};
    };
    const auto z = rotate(0, 0, 1);
    const auto x = rotate(1, 0, 0);
    const auto y = rotate(0, 1, 0);
    CHECK(z[0] == Approx(1.0));
    CHECK(x[1] == Approx(-1.0));
    CHECK(y[2] == Approx(-1.0));
  }
  // the same robots again: nothing new is latched
  const Ros2Conversion again = conv.convert("picket::msg::WorldTruth", cdr);
  CHECK(find(again, "/tf_static") == nullptr);
  CHECK(again.messages.size() == 3);
}
