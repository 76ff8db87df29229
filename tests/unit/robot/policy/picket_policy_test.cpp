// the picket and braitenberg policies on constructed frames and claim sets
#include <catch2/catch.hpp>

#include <cmath>

#include "picket/robot/frame_freshness.hpp"
#include "picket/robot/picket_policy.hpp"

#include "../robot_test_support.hpp"

namespace picket::robot {
namespace {

using test::TestFrame;
constexpr double kFx = 147.0;  // 160 px over 57 degrees
constexpr double kPeriod = 0.064;

// a clear 160x120 view with a blue blob centred on column `centre` at `depth_mm`
TestFrame blue_at(int centre, std::uint16_t depth_mm) {
  TestFrame frame(160, 120, test::kFloorGrey, 0);
  frame.fill(centre - 8, 40, 16, 30, test::kBluePaint, depth_mm);
  return frame;
}

ImageView view_of(const TestFrame& frame) {
  ImageView v = frame.view();
  v.fx_px = kFx;
  v.cx_px = 80.0;
  return v;
}

SonarScan scan_at(std::uint64_t frame, double x, double y, double yaw) {
  SonarScan s = test::clear_scan();
  s.frame = frame;
  s.sim_time_s = kPeriod * static_cast<double>(frame);
  s.has_odom = true;
  s.odom_x_m = x;
  s.odom_y_m = y;
  s.odom_yaw_rad = yaw;
  return s;
}

// parameters for tests whose robot never moves: the progress judgement (wedge escape) is off
PicketParams still_params() {
  PicketParams p;
  p.escape.window_s = 1e6;
  return p;
}

double turn_of(const Decision& d) { return d.wheels.right_rad_s - d.wheels.left_rad_s; }  // + = left

PeerClaim peer(std::uint32_t id, double t, double x, double y, double yaw) {
  PeerClaim p;
  p.robot_id = id;
  p.sim_time_s = t;
  p.has_pose = true;
  p.x_m = x;
  p.y_m = y;
  p.yaw_rad = yaw;
  return p;
}

}  // namespace

TEST_CASE("picket: pursues a blob beyond the standoff, backs off when it is nearer, holds at it", "[policy]") {
  PicketPolicy policy(PolicyConfig{});
  policy.observe_fleet(1, {});
  const TestFrame far = blue_at(80, 4000);
  Decision d = policy.decide(scan_at(1, 0, 0, 0), view_of(far));
  CHECK(d.mode == Mode::kPursue);
  REQUIRE(d.target);
  CHECK(*d.target == "blue");
  CHECK(d.wheels.left_rad_s > 0.5);
  CHECK(d.wheels.right_rad_s > 0.5);
  const TestFrame near = blue_at(80, 1200);
  PicketPolicy backing(PolicyConfig{});
  backing.observe_fleet(1, {});
  d = backing.decide(scan_at(2, 0, 0, 0), view_of(near));
  CHECK(d.wheels.left_rad_s < -0.5);  // backing off
  CHECK(d.wheels.right_rad_s < -0.5);
  const TestFrame at = blue_at(80, 1800);
  PicketPolicy holding(PolicyConfig{});
  holding.observe_fleet(1, {});
  d = holding.decide(scan_at(3, 0, 0, 0), view_of(at));
  CHECK(d.mode == Mode::kStop);
  CHECK(std::abs(d.wheels.left_rad_s) < 0.5);
  REQUIRE(d.target_distance_m);
  CHECK(*d.target_distance_m == Approx(1.8));
}

TEST_CASE("picket: a dropout of a few frames is not a loss", "[policy]") {
  PicketPolicy policy(PolicyConfig{});
  policy.observe_fleet(1, {});
  const TestFrame seen = blue_at(80, 3000);
  const TestFrame empty(160, 120, test::kFloorGrey, 0);
  for (std::uint64_t f = 1; f <= 5; ++f) policy.decide(scan_at(f, 0, 0, 0), view_of(seen));
  for (std::uint64_t f = 6; f <= 9; ++f) {
    const Decision d = policy.decide(scan_at(f, 0, 0, 0), view_of(empty));
    CHECK(d.mode == Mode::kPursue);
    CHECK(d.target == std::optional<std::string>("blue"));
  }
}

TEST_CASE("picket: search turns toward the side the target left, then goes where it was", "[policy]") {
  for (int side : {+1, -1}) {
    INFO("left on side " << side);
    PicketPolicy policy(PolicyConfig{}, still_params());
    policy.observe_fleet(1, {});
    // the blob at the image edge on that side, 2 m away (just about the standoff)
    const TestFrame edge = blue_at(side > 0 ? 12 : 148, 1850);
    const TestFrame empty(160, 120, test::kFloorGrey, 0);
    std::uint64_t f = 1;
    for (; f <= 3; ++f) policy.decide(scan_at(f, 0, 0, 0), view_of(edge));
    // gone: after the dropout time it searches, turning toward that side
    Decision d;
    for (; f <= 30; ++f) d = policy.decide(scan_at(f, 0, 0, 0), view_of(empty));
    CHECK(d.mode == Mode::kSearch);
    CHECK(d.target == std::optional<std::string>("blue"));
    CHECK(turn_of(d) * side > 0.5);
  }
}

TEST_CASE("picket: a search that gets no nearer takes the footsteps of the teammate that saw the target", "[policy]") {
  // robot 2 drove east along y = -1 to x = 4, then north to (4, 3), where it saw blue at (2, 5);
  // then it went failsafe (no follower). Robot 1 at the origin, facing +x, must find blue: straight
  // at it (up and left) it gets no nearer (here it never moves: a wall in the way); after stall_s it
  // heads along robot 2's footsteps instead (right, toward (0.x, -1)).
  PicketPolicy r1(PolicyConfig{}, still_params());
  const TestFrame empty(160, 120, test::kFloorGrey, 0);
  std::vector<WorldPoint> way;
  for (int i = 0; i <= 16; ++i) way.push_back({0.25 * i, -1.0});
  for (int i = 1; i <= 16; ++i) way.push_back({4.0, -1.0 + 0.25 * i});
  std::uint64_t f = 1;
  for (const WorldPoint& at : way) {
    PeerClaim c = peer(2, kPeriod * static_cast<double>(f), at.x_m, at.y_m, 0.5 * M_PI);
    if (&at == &way.back()) {
      c.yaw_rad = std::atan2(5.0 - at.y_m, 2.0 - at.x_m);  // facing blue, 2.83 m off
      c.sightings.push_back({"blue", std::hypot(2.0 - at.x_m, 5.0 - at.y_m) - 0.25, 0.0});
    }
    r1.observe_fleet(1, std::vector<PeerClaim>{c});
    r1.decide(scan_at(f, 0, 0, 0), view_of(empty));
    ++f;
  }
  REQUIRE(r1.tracks().size() == 1);
  CHECK(r1.tracks()[0].seer == 2);
  // robot 2 now failsafe at the end of its way: robot 1 is blue's follower, and searches
  auto failsafe = [&](std::uint64_t frame) {
    PeerClaim c = peer(2, kPeriod * static_cast<double>(frame), 4.0, 3.0, 0.0);
    c.active = false;
    return std::vector<PeerClaim>{c};
  };
  Decision d;
  for (int k = 0; k < 10; ++k, ++f) {
    r1.observe_fleet(1, failsafe(f));
    d = r1.decide(scan_at(f, 0, 0, 0), view_of(empty));
  }
  CHECK(d.mode == Mode::kSearch);
  CHECK(d.target == std::optional<std::string>("blue"));
  CHECK_FALSE(r1.on_footsteps());
  CHECK(turn_of(d) > 0.5);  // straight at blue: up and left
  // 3 s without getting nearer: along the footsteps, which start to the right
  const std::uint64_t stalled = f + static_cast<std::uint64_t>(std::ceil(3.0 / kPeriod));
  for (; f <= stalled; ++f) {
    r1.observe_fleet(1, failsafe(f));
    d = r1.decide(scan_at(f, 0, 0, 0), view_of(empty));
  }
  CHECK(d.mode == Mode::kSearch);
  CHECK(r1.on_footsteps());
  CHECK(turn_of(d) < -0.5);
  // the claim still names blue where it is (so teammates and the monitor know what it searches)
  REQUIRE(d.target_bearing_rad);
  CHECK(*d.target_bearing_rad == Approx(std::atan2(5.0, 2.0)).margin(0.1));
}

TEST_CASE("picket: two robots with the same claims split two intruders of one colour", "[policy]") {
  // robots 1 and 2 side by side, facing +x; blue intruders at (6, 1.5) and (6, -1.5)
  const double yaw = 0.0;
  auto bearing_to = [&](double rx, double ry, double tx, double ty) { return std::atan2(ty - ry, tx - rx) - yaw; };
  auto column_of = [](double bearing) { return static_cast<int>(std::lround(80.0 - kFx * std::tan(bearing) - 0.5)); };
  auto frame_for = [&](double rx, double ry) {
    TestFrame f(160, 120, test::kFloorGrey, 0);
    for (double ty : {1.5, -1.5}) {
      const double b = bearing_to(rx + 0.05, ry, 6.0, ty);
      const double depth = (std::hypot(6.0 - rx - 0.05, ty - ry) - 0.2) * std::cos(b);
      f.fill(column_of(b) - 4, 40, 8, 30, test::kBluePaint, static_cast<std::uint16_t>(depth * 1000.0));
    }
    return f;
  };
  const TestFrame f1 = frame_for(0.0, 1.0);
  const TestFrame f2 = frame_for(0.0, -1.0);
  PicketPolicy r1(PolicyConfig{});
  PicketPolicy r2(PolicyConfig{});
  Decision d1;
  Decision d2;
  std::vector<PeerClaim> c1;
  std::vector<PeerClaim> c2;
  for (std::uint64_t f = 1; f <= 6; ++f) {
    r1.observe_fleet(1, c2);
    r2.observe_fleet(2, c1);
    d1 = r1.decide(scan_at(f, 0.0, 1.0, yaw), view_of(f1));
    d2 = r2.decide(scan_at(f, 0.0, -1.0, yaw), view_of(f2));
    // each robot's claim as the other hears it
    auto claim_of = [&](std::uint32_t id, const Decision& d, const TestFrame& frame, double y) {
      PeerClaim p = peer(id, d.sim_time_s, 0.0, y, yaw);
      p.target = d.target.value_or("");
      p.target_distance_m = d.target_distance_m.value_or(NAN);
      p.target_bearing_rad = d.target_bearing_rad.value_or(NAN);
      p.following = d.mode == Mode::kPursue || d.mode == Mode::kStop;
      for (const ColourSighting& s : d.sightings) {
        p.sightings.push_back({s.name, s.distance_m.value_or(NAN), view_of(frame).bearing_of_column(s.centroid_x_px)});
      }
      return p;
    };
    c1 = {claim_of(1, d1, f1, 1.0)};
    c2 = {claim_of(2, d2, f2, -1.0)};
  }
  REQUIRE(d1.target_bearing_rad);
  REQUIRE(d2.target_bearing_rad);
  REQUIRE(r1.tracks().size() == 2);
  CHECK(r1.assigned_track() != 0);
  // robot 1 (north) follows the northern intruder (bearing left), robot 2 the southern
  CHECK(*d1.target_bearing_rad > 0.0);
  CHECK(*d2.target_bearing_rad < 0.0);
}

TEST_CASE("picket: a stale claim is ignored and its intruder taken over", "[policy]") {
  // robot 2 claims to follow the only intruder, but its claim is 1 s old: robot 1 takes it
  // (one follower per intruder here, so robot 1 cannot be a backup)
  const TestFrame seen = blue_at(80, 3000);
  PicketParams one = still_params();
  one.assignment.max_followers = 1;
  PicketPolicy r1(PolicyConfig{}, one);
  PeerClaim old = peer(2, 0.0, 2.8, 0.0, 0.0);  // right next to the intruder (3.25 m ahead of r1)
  old.target = "blue";
  old.target_distance_m = 0.2;
  old.target_bearing_rad = 0.0;
  old.following = true;
  old.sightings.push_back({"blue", 0.2, 0.0});
  const std::vector<PeerClaim> claims{old};
  r1.observe_fleet(1, claims);
  // fresh (frame 2, 0.128 s): robot 2 is far nearer and keeps it; robot 1 has nothing to follow
  Decision d = r1.decide(scan_at(2, 0, 0, 0), view_of(seen));
  CHECK_FALSE(d.target.has_value());
  // 1 s later the claim is dead: robot 1 is the follower, and it is the only one
  r1.observe_fleet(1, claims);
  d = r1.decide(scan_at(16, 0, 0, 0), view_of(seen));
  CHECK(d.mode == Mode::kPursue);
  CHECK(d.target == std::optional<std::string>("blue"));
}

TEST_CASE("picket: a backup watching both intruders follows the orphan in the first frame its follower's claim is dead",
          "[policy]") {
  // robot 3 at the origin sees blue 0.3 rad left and green 0.3 rad right, 4 m away; robots 1 and 2
  // follow them from 1.8 m straight behind (they see them ahead)
  PicketParams params = still_params();
  PicketPolicy r3(PolicyConfig{}, params);
  TestFrame both(160, 120, test::kFloorGrey, 0);
  both.fill(80 - 44 - 6, 40, 12, 30, test::kBluePaint, 4000);
  both.fill(80 + 44 - 6, 40, 12, 30, test::kGreenPaint, 4000);
  const ImageView view = view_of(both);
  const double left = view.bearing_of_column(80 - 44);
  const double right = view.bearing_of_column(80 + 44);
  REQUIRE(left > 0.2);
  REQUIRE(right < -0.2);
  auto at = [&](double bearing) { return *place_sighting(0, 0, 0, 4.0, bearing, 0.05, 0.2); };
  auto follower = [&](std::uint32_t id, double t, const std::string& colour, WorldPoint target) {
    // 2.05 m behind the centre along x: its face 1.8 m ahead of the camera
    PeerClaim p = peer(id, t, target.x_m - 2.05, target.y_m, 0.0);
    p.target = colour;
    p.target_distance_m = 1.8;
    p.target_bearing_rad = 0.0;
    p.following = true;
    p.sightings.push_back({colour, 1.8, 0.0});
    return p;
  };
  const WorldPoint blue = at(left);
  const WorldPoint green = at(right);
  // robots 1 and 2 alive: robot 3 is a backup watching both
  Decision d;
  std::uint64_t f = 1;
  for (; f <= 5; ++f) {
    const double t = kPeriod * static_cast<double>(f);
    r3.observe_fleet(3, std::vector<PeerClaim>{follower(1, t, "blue", blue), follower(2, t, "green", green)});
    d = r3.decide(scan_at(f, 0, 0, 0), view);
  }
  REQUIRE(r3.tracks().size() == 2);
  CHECK(r3.role().backup);
  CHECK(r3.role().watch.size() == 2);
  CHECK(d.mode != Mode::kPursue);
  // robot 2 is killed after frame 5: its last claim ages; robot 1 goes on claiming
  const PeerClaim last_of_2 = follower(2, kPeriod * 5.0, "green", green);
  std::optional<double> taken_s;
  for (; f <= 40 && !taken_s; ++f) {
    const double t = kPeriod * static_cast<double>(f);
    r3.observe_fleet(3, std::vector<PeerClaim>{follower(1, t, "blue", blue), last_of_2});
    d = r3.decide(scan_at(f, 0, 0, 0), view);
    if (d.mode == Mode::kPursue && d.target == std::optional<std::string>("green")) taken_s = t;
  }
  REQUIRE(taken_s);
  // the first frame after the claim's expiry (0.4 s after its last claim), not later
  CHECK(*taken_s - kPeriod * 5.0 > params.claim_expiry_s);
  CHECK(*taken_s - kPeriod * 5.0 <= params.claim_expiry_s + kPeriod + 1e-9);
}

TEST_CASE("picket: a spare robot far from every intruder explores instead of piling on", "[policy]") {
  PicketPolicy r3(PolicyConfig{});
  // robots 1 and 2 follow the one intruder near (10, 0); robot 3 is 9 m away and sees nothing
  PeerClaim p1 = peer(1, 0.064, 8.0, 0.0, 0.0);
  p1.target = "blue";
  p1.target_distance_m = 1.75;
  p1.target_bearing_rad = 0.0;
  p1.following = true;
  p1.sightings.push_back({"blue", 1.75, 0.0});
  PeerClaim p2 = peer(2, 0.064, 8.0, 1.0, 0.0);
  p2.target = "blue";
  const std::vector<PeerClaim> claims{p1, p2};
  r3.observe_fleet(3, claims);
  const TestFrame empty(160, 120, test::kFloorGrey, 0);
  const Decision d = r3.decide(scan_at(1, 1.0, 0.0, 0.0), view_of(empty));
  CHECK_FALSE(d.target.has_value());
  CHECK(d.mode == Mode::kNavigate);
  CHECK(d.wheels.left_rad_s > 0.5);  // exploring, driving
}

namespace {

// robot 1 follows a blue intruder near (10, 0) from (8, 0); the claim of robot 1 at `t`
PeerClaim blue_follower(double t) {
  PeerClaim p = peer(1, t, 8.0, 0.0, 0.0);
  p.target = "blue";
  p.target_distance_m = 1.75;
  p.target_bearing_rad = 0.0;
  p.following = true;
  p.sightings.push_back({"blue", 1.75, 0.0});
  return p;
}

// robot 3's view from the origin facing +x: a green blob beyond depth range (no depth reading)
// on the bearing of (gx, gy)
TestFrame far_green(double gx, double gy) {
  TestFrame f(160, 120, test::kFloorGrey, 0);
  const double b = std::atan2(gy, gx - 0.05);
  const int column = static_cast<int>(std::lround(80.0 - kFx * std::tan(b) - 0.5));
  f.fill(column - 3, 50, 6, 12, test::kGreenPaint, 0);
  return f;
}

}  // namespace

TEST_CASE("picket: a robot without a follower's role approaches a far blob no known track explains", "[policy]") {
  // blue is known and followed (robot 1); robot 3 sees green only from beyond depth range, at
  // (18, +-6) or (18, 0) off blue's bearing: a spare (max one robot per intruder) and a backup
  // (of blue) both turn toward the blob's bearing and drive, instead of exploring or watching
  for (const int followers : {1, 2}) {
    for (const double gy : {6.0, -6.0}) {
      INFO("max_followers " << followers << ", green at y " << gy);
      PicketParams params = still_params();
      params.assignment.max_followers = followers;
      PicketPolicy r3(PolicyConfig{}, params);
      const TestFrame view = far_green(18.0, gy);
      Decision d;
      for (std::uint64_t f = 1; f <= 3; ++f) {
        r3.observe_fleet(3, std::vector<PeerClaim>{blue_follower(kPeriod * static_cast<double>(f))});
        d = r3.decide(scan_at(f, 0.0, 0.0, 0.0), view_of(view));
      }
      REQUIRE(r3.tracks().size() == 1);  // blue only: green has no position yet
      CHECK(r3.role().backup == (followers == 2));
      CHECK(d.mode == Mode::kSearch);
      // claimed by colour and bearing, with no distance (beyond depth range): teammates that see it
      // too leave it to the nearer robot
      REQUIRE(d.target.has_value());
      CHECK(*d.target == "green");
      CHECK_FALSE(d.target_distance_m.has_value());
      REQUIRE(d.target_bearing_rad.has_value());
      CHECK(*d.target_bearing_rad * gy > 0.0);
      CHECK(turn_of(d) * gy > 0.3);       // toward the blob's side
    }
  }
}

TEST_CASE("picket: an unexplained far blob out of view is still approached by its last bearing, for a while",
          "[policy]") {
  PicketParams params = still_params();
  params.assignment.max_followers = 1;
  PicketPolicy r3(PolicyConfig{}, params);
  const TestFrame view = far_green(18.0, 6.0);  // about 0.32 rad left
  const TestFrame empty(160, 120, test::kFloorGrey, 0);
  std::uint64_t f = 1;
  for (; f <= 3; ++f) {
    r3.observe_fleet(3, std::vector<PeerClaim>{blue_follower(kPeriod * static_cast<double>(f))});
    r3.decide(scan_at(f, 0.0, 0.0, 0.0), view_of(view));
  }
  // turned 0.6 rad right (an obstacle avoided), the blob out of the image: it turns back left
  r3.observe_fleet(3, std::vector<PeerClaim>{blue_follower(kPeriod * static_cast<double>(f))});
  Decision d = r3.decide(scan_at(f, 0.0, 0.0, -0.6), view_of(empty));
  CHECK(d.mode == Mode::kSearch);
  CHECK(turn_of(d) > 0.3);
  // past the memory it explores
  const auto late = static_cast<std::uint64_t>(std::ceil((params.far_blob.memory_s + 0.5) / kPeriod)) + f;
  r3.observe_fleet(3, std::vector<PeerClaim>{blue_follower(kPeriod * static_cast<double>(late))});
  d = r3.decide(scan_at(late, 0.0, 0.0, -0.6), view_of(empty));
  CHECK(d.mode == Mode::kNavigate);
}

TEST_CASE("picket: a far blob a teammate's shared sighting explains is no detour", "[policy]") {
  // as above, but robot 4 stands 1.75 m from green's face and shares its sighting: green is a
  // track, followed by robot 4; robot 3 (a spare) explores, it does not drive to the blob
  PicketParams params = still_params();
  params.assignment.max_followers = 1;
  PicketPolicy r3(PolicyConfig{}, params);
  const TestFrame view = far_green(18.0, 6.0);
  auto green_follower = [](double t) {
    PeerClaim p = peer(4, t, 16.0, 6.0, 0.0);  // green's centre at 16 + 0.05 + 1.75 + 0.2 = 18.0
    p.target = "green";
    p.target_distance_m = 1.75;
    p.target_bearing_rad = 0.0;
    p.following = true;
    p.sightings.push_back({"green", 1.75, 0.0});
    return p;
  };
  Decision d;
  for (std::uint64_t f = 1; f <= 3; ++f) {
    const double t = kPeriod * static_cast<double>(f);
    r3.observe_fleet(3, std::vector<PeerClaim>{blue_follower(t), green_follower(t)});
    d = r3.decide(scan_at(f, 0.0, 0.0, 0.0), view_of(view));
  }
  REQUIRE(r3.tracks().size() == 2);
  CHECK_FALSE(r3.role().target.has_value());
  CHECK(d.mode == Mode::kNavigate);  // exploring
  CHECK_FALSE(d.target.has_value());
}

TEST_CASE("picket: a wall straight ahead is not driven into", "[policy]") {
  PicketPolicy policy(PolicyConfig{});
  policy.observe_fleet(1, {});
  // so2..so5 see a wall 0.35 m ahead of the front sonars; the image sees nothing
  SonarScan s = scan_at(1, 0, 0, 0);
  for (std::size_t i = 2; i <= 5; ++i) s.range_m[i] = 0.2;
  const TestFrame empty(160, 120, test::kFloorGrey, 0);
  const Decision d = policy.decide(s, view_of(empty));
  const double forward = 0.5 * (d.wheels.left_rad_s + d.wheels.right_rad_s);
  CHECK(forward < 0.1);
  CHECK(std::abs(turn_of(d)) > 1.0);
}

TEST_CASE("picket: a body closing from the side on a robot holding at the standoff makes it drive out of the way",
          "[policy][movers]") {
  for (const bool yielding : {true, false}) {
    INFO((yielding ? "yielding (picket.movers.clearance_m 0.8)" : "yielding off (the default)"));
    PicketParams params = still_params();
    if (yielding) params.movers.clearance_m = 0.8;
    PicketPolicy policy(PolicyConfig{}, params);
    policy.observe_fleet(1, {});
    const TestFrame frame = blue_at(80, 1800);  // blue dead ahead at the standoff: holding
    Decision d;
    for (std::uint64_t f = 1; f <= 20; ++f) {
      SonarScan s = scan_at(f, 0, 0, 0);
      s.range_m[0] = 1.0 - 0.25 * kPeriod * static_cast<double>(f);  // so0: a body coming from the left, 0.25 m/s
      d = policy.decide(s, view_of(frame));
    }
    const double forward = 0.5 * (d.wheels.left_rad_s + d.wheels.right_rad_s);
    if (yielding) {
      CHECK(policy.yields() > 0);
      REQUIRE(policy.movers().size() == 1);
      CHECK(policy.movers()[0].vy_m_s < -0.15);
      CHECK(std::abs(forward) > 1.0);  // rad/s of the wheels: about 0.1 m/s or more
    } else {
      CHECK(policy.yields() == 0);
      CHECK(std::abs(forward) < 0.1);
      CHECK(d.mode == Mode::kStop);
    }
  }
}

TEST_CASE("braitenberg: an obstacle on the left spins right at 0.7 MAX_SPEED; free space pursues", "[policy]") {
  PicketPolicy policy(PolicyConfig{}, PicketParams{}, Avoidance::kBraitenberg);
  CHECK(policy.name() == "braitenberg");
  policy.observe_fleet(1, {});
  SonarScan s = scan_at(1, 0, 0, 0);
  s.range_m[3] = 0.5;  // so3 (600) at 0.5 m: 300 > 100
  const TestFrame far = blue_at(80, 4000);
  Decision d = policy.decide(s, view_of(far));
  CHECK(d.wheels.left_rad_s == Approx(0.7 * 5.24));
  CHECK(d.wheels.right_rad_s == Approx(-0.7 * 5.24));
  d = policy.decide(scan_at(2, 0, 0, 0), view_of(far));
  CHECK(d.mode == Mode::kPursue);
  CHECK(d.wheels.left_rad_s > 0.5);
  CHECK(d.wheels.right_rad_s > 0.5);
}

TEST_CASE("make_policy knows picket (the default), braitenberg and thesis", "[policy]") {
  CHECK(make_policy("picket", PolicyConfig{})->name() == "picket");
  CHECK(make_policy("braitenberg", PolicyConfig{})->name() == "braitenberg");
  CHECK(make_policy("thesis", PolicyConfig{})->name() == "thesis");
  CHECK_THROWS_AS(make_policy("nope", PolicyConfig{}), std::invalid_argument);
}

TEST_CASE("freshness: a frame behind the newest sim time heard slows, then stops, and is counted", "[policy]") {
  FrameFreshness f(FreshnessConfig{0.25, 0.5, 2.0});
  CHECK_FALSE(f.judge(1.0).stale);
  f.heard(1.3);
  const Freshness slow = f.judge(1.0);
  CHECK(slow.stale);
  CHECK(slow.age_s == Approx(0.3));
  CHECK(slow.speed_scale == Approx(0.8));
  f.heard(1.6);
  CHECK(f.judge(1.05).speed_scale == Approx(0.0));
  CHECK(f.stale_frames() == 2);
  CHECK_FALSE(f.judge(1.6).stale);
  // a restarted sim: its clock starts over, the old newest time is forgotten
  f.heard(10.0);
  CHECK_FALSE(f.judge(0.064).stale);
  CHECK_FALSE(f.judge(0.128).stale);
  CHECK(f.judge(std::numeric_limits<double>::quiet_NaN()).stale);
}

}  // namespace picket::robot
