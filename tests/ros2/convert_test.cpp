// the ROS 2 bridge's pure conversions: names, stamps, quaternions, sonar readings, camera matrices, and
// cmd_vel -> wheel speeds by the Pioneer's kinematics
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "picket/ros2_bridge/convert.hpp"
#include "picket/thesis/constants.hpp"

using namespace picket::ros2_bridge;

TEST_CASE("ROS names: rt/ prefix, robot namespaces, Pioneer sonar names", "[ros2][convert]") {
  CHECK(dds_topic(robot_name(3, "camera/image_raw")) == "rt/robot_3/camera/image_raw");
  CHECK(dds_topic("tf") == "rt/tf");
  CHECK(robot_name(12, "base_link") == "robot_12/base_link");
  CHECK(sonar_name(0) == "so0");
  CHECK(sonar_name(7) == "so7");
}

TEST_CASE("stamps split sim nanoseconds into sec and nanosec", "[ros2][convert]") {
  const Stamp a = stamp_from_ns(64'000'000);
  CHECK(a.sec == 0);
  CHECK(a.nanosec == 64'000'000U);
  const Stamp b = stamp_from_ns(12'345'678'901);
  CHECK(b.sec == 12);
  CHECK(b.nanosec == 345'678'901U);
  const Stamp c = stamp_from_ns(-1);
  CHECK(c.sec == -1);
  CHECK(c.nanosec == 999'999'999U);
  const Stamp far = stamp_from_ns(std::numeric_limits<std::int64_t>::max());
  CHECK(far.sec == std::numeric_limits<std::int32_t>::max());
}

TEST_CASE("a yaw becomes a unit quaternion about +z", "[ros2][convert]") {
  const Quat q0 = yaw_quaternion(0.0);
  CHECK(q0.w == Approx(1.0));
  CHECK(q0.z == Approx(0.0));
  const Quat q = yaw_quaternion(M_PI / 2.0);
  CHECK(q.x == 0.0);
  CHECK(q.y == 0.0);
  CHECK(q.z == Approx(std::sqrt(0.5)));
  CHECK(q.w == Approx(std::sqrt(0.5)));
  const Quat back = yaw_quaternion(-M_PI);
  CHECK(back.z * back.z + back.w * back.w == Approx(1.0));
  CHECK(2.0 * std::atan2(back.z, back.w) == Approx(-M_PI));
}

TEST_CASE("a world velocity is expressed in the body frame", "[ros2][convert]") {
  const BodyVelocity ahead = body_velocity(0.0, 0.3, M_PI / 2.0);  // heading +y, moving +y
  CHECK(ahead.forward_m_s == Approx(0.3));
  CHECK(ahead.left_m_s == Approx(0.0).margin(1e-12));
  const BodyVelocity side = body_velocity(0.2, 0.0, M_PI / 2.0);  // heading +y, moving +x: to its right
  CHECK(side.forward_m_s == Approx(0.0).margin(1e-12));
  CHECK(side.left_m_s == Approx(-0.2));
}

TEST_CASE("sonar readings follow REP 117", "[ros2][convert]") {
  CHECK(ros_range(1.25F) == 1.25F);
  CHECK(std::isinf(ros_range(std::numeric_limits<float>::infinity())));
  CHECK(ros_range(std::numeric_limits<float>::infinity()) > 0.0F);
  CHECK(std::isnan(ros_range(std::numeric_limits<float>::quiet_NaN())));
  CHECK(std::isnan(ros_range(-0.5F)));
}

TEST_CASE("camera K and P of a pinhole, R the identity", "[ros2][convert]") {
  const Pinhole p{640, 480, 525.0, 520.0, 319.5, 239.5};
  REQUIRE(valid_pinhole(p));
  const auto k = camera_k(p);
  CHECK(k == std::array<double, 9>{525.0, 0.0, 319.5, 0.0, 520.0, 239.5, 0.0, 0.0, 1.0});
  const auto pr = camera_p(p);
  CHECK(pr == std::array<double, 12>{525.0, 0.0, 319.5, 0.0, 0.0, 520.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0});
  CHECK(identity_r() == std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1});
  CHECK_FALSE(valid_pinhole({0, 480, 525.0, 525.0, 0.0, 0.0}));
  CHECK_FALSE(valid_pinhole({640, 480, 0.0, 525.0, 0.0, 0.0}));
  CHECK_FALSE(valid_pinhole({640, 480, 525.0, std::nan(""), 0.0, 0.0}));
  CHECK_FALSE(valid_pinhole({640, 480, 525.0, 525.0, std::numeric_limits<double>::infinity(), 0.0}));
}

TEST_CASE("the Pioneer's drive comes from the thesis constants", "[ros2][convert]") {
  const DiffDrive d = pioneer_drive();
  CHECK(d.wheel_radius_m == picket::thesis::kPioneerWheelRadius_m);
  CHECK(d.axle_track_m == picket::thesis::kPioneerAxleTrack_m);
  CHECK(d.max_wheel_speed_rad_s == picket::thesis::kMaxSpeed_rad_s);
}

TEST_CASE("cmd_vel -> wheel speeds by differential-drive kinematics", "[ros2][convert]") {
  const DiffDrive d = pioneer_drive();
  const double r = d.wheel_radius_m;
  const double half = 0.5 * d.axle_track_m;
  SECTION("straight ahead: both wheels v / r") {
    const WheelCommand w = wheels_from_twist({.linear_x = 0.2}, d);
    CHECK(w.verdict == TwistVerdict::kAccepted);
    CHECK(w.left_rad_s == Approx(0.2 / r));
    CHECK(w.right_rad_s == Approx(0.2 / r));
  }
  SECTION("turning left in place: left wheel back, right forward") {
    const WheelCommand w = wheels_from_twist({.angular_z = 1.0}, d);
    CHECK(w.verdict == TwistVerdict::kAccepted);
    CHECK(w.left_rad_s == Approx(-half / r));
    CHECK(w.right_rad_s == Approx(half / r));
  }
  SECTION("an arc: the wheels' mean is v / r, their difference w * track / r") {
    const WheelCommand w = wheels_from_twist({.linear_x = 0.15, .angular_z = -0.4}, d);
    CHECK(0.5 * (w.left_rad_s + w.right_rad_s) * r == Approx(0.15));
    CHECK((w.right_rad_s - w.left_rad_s) * r / d.axle_track_m == Approx(-0.4));
  }
  SECTION("components a planar base cannot drive are ignored") {
    const WheelCommand w = wheels_from_twist({.linear_x = 0.1, .linear_y = 5.0, .angular_x = 2.0}, d);
    CHECK(w.verdict == TwistVerdict::kAccepted);
    CHECK(w.left_rad_s == Approx(0.1 / r));
  }
  SECTION("beyond the wheel limit: saturated, curvature kept") {
    const WheelCommand w = wheels_from_twist({.linear_x = 1.0, .angular_z = 1.0}, d);
    CHECK(w.verdict == TwistVerdict::kSaturated);
    CHECK(std::max(std::abs(w.left_rad_s), std::abs(w.right_rad_s)) == Approx(d.max_wheel_speed_rad_s));
    const double ratio_asked = (1.0 - half) / (1.0 + half);
    CHECK(w.left_rad_s / w.right_rad_s == Approx(ratio_asked));
  }
  SECTION("NaN or infinity anywhere: refused") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(wheels_from_twist({.linear_x = nan}, d).verdict == TwistVerdict::kNonFinite);
    CHECK(wheels_from_twist({.angular_z = inf}, d).verdict == TwistVerdict::kNonFinite);
    CHECK(wheels_from_twist({.linear_z = -inf}, d).verdict == TwistVerdict::kNonFinite);
    CHECK(wheels_from_twist({.angular_y = nan}, d).verdict == TwistVerdict::kNonFinite);
    CHECK(refused(TwistVerdict::kNonFinite));
  }
  SECTION("absurd: far beyond the limit (a unit slip), or overflowing") {
    const double limit_speed_m_s = d.max_wheel_speed_rad_s * r;
    CHECK(wheels_from_twist({.linear_x = 0.99 * kAbsurdFactor * limit_speed_m_s}, d).verdict ==
          TwistVerdict::kSaturated);
    CHECK(wheels_from_twist({.linear_x = 1.01 * kAbsurdFactor * limit_speed_m_s}, d).verdict ==
          TwistVerdict::kAbsurd);
    CHECK(wheels_from_twist({.linear_x = 200.0}, d).verdict == TwistVerdict::kAbsurd);  // mm/s for m/s
    CHECK(wheels_from_twist({.linear_x = 1e308, .angular_z = 1e308}, d).verdict == TwistVerdict::kAbsurd);
    CHECK(refused(TwistVerdict::kAbsurd));
    CHECK_FALSE(refused(TwistVerdict::kSaturated));
  }
  CHECK(twist_verdict_name(TwistVerdict::kAbsurd) == "absurd");
}
