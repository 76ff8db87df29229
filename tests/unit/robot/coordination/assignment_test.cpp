// the shared assignment rule on constructed claim sets, and the world tracks it runs on
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "picket/robot/assignment.hpp"
#include "picket/robot/target_board.hpp"

namespace picket::robot {
namespace {

Agent agent(std::uint32_t id, double x, double y, std::vector<std::size_t> sees = {}) {
  Agent a;
  a.id = id;
  a.at = {x, y};
  a.sees = std::move(sees);
  return a;
}

// the index of the agent with `id`'s target
std::optional<std::size_t> target_of(const std::vector<Agent>& agents, const std::vector<std::optional<std::size_t>>& out,
                                     std::uint32_t id) {
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (agents[i].id == id) return out[i];
  }
  FAIL("no agent " << id);
  return std::nullopt;
}

}  // namespace

TEST_CASE("assignment: more robots than intruders: each intruder gets one follower before any gets a second",
          "[coordination]") {
  // two targets; robots 1 and 2 both nearest target 0, robot 3 and 4 far from everything
  const std::vector<WorldPoint> targets{{10, 0}, {10, 10}};
  const std::vector<Agent> agents{agent(1, 9, 0, {0}), agent(2, 8.5, 0, {0}), agent(3, 0, 5, {}),
                                  agent(4, 9, 1, {0})};
  AssignmentConfig config;
  config.backup_max_m = 3.0;
  const auto out = assign_targets(agents, targets, config);
  // target 0: robot 1 (1 m); target 1 gets its one follower before target 0 gets a second: the
  // nearest to it of the rest is robot 4 (9.06 m, +1 unseen) vs 2 (10.1 m +1) vs 3 (11.2 m +1)
  CHECK(target_of(agents, out, 1) == 0u);
  CHECK(target_of(agents, out, 4) == 1u);
  // then spare robots back up the nearest, within backup_max_m: robot 2 (1.5 m from target 0)
  CHECK(target_of(agents, out, 2) == 0u);
  // robot 3 is too far from anything to back up: it explores
  CHECK_FALSE(target_of(agents, out, 3).has_value());
}

TEST_CASE("assignment: fewer robots than intruders: each robot takes the nearest free one", "[coordination]") {
  const std::vector<WorldPoint> targets{{0, 5}, {3, 0}, {20, 20}};
  const std::vector<Agent> agents{agent(7, 0, 0, {0, 1}), agent(2, 4, 0, {1})};
  const auto out = assign_targets(agents, targets, {});
  CHECK(target_of(agents, out, 2) == 1u);  // 1 m
  CHECK(target_of(agents, out, 7) == 0u);  // 5 m (3 m is taken)
}

TEST_CASE("assignment: equal distances go to the lower id, whatever the order of the claims", "[coordination]") {
  const std::vector<WorldPoint> targets{{0, 0}};
  std::vector<Agent> agents{agent(5, 2, 0, {0}), agent(3, -2, 0, {0}), agent(9, 0, 2, {0})};
  AssignmentConfig config;
  config.max_followers = 1;
  for (int perm = 0; perm < 3; ++perm) {
    std::rotate(agents.begin(), agents.begin() + 1, agents.end());
    const auto out = assign_targets(agents, targets, config);
    CHECK(target_of(agents, out, 3) == 0u);
    CHECK_FALSE(target_of(agents, out, 5).has_value());
    CHECK_FALSE(target_of(agents, out, 9).has_value());
  }
}

TEST_CASE("assignment: a robot that sees nothing is still placed by distance, behind one that sees", "[coordination]") {
  const std::vector<WorldPoint> targets{{0, 0}};
  AssignmentConfig config;
  config.max_followers = 1;
  // robot 1 is nearer but blind; robot 2 sees the target from 0.5 m farther: the seer wins
  const std::vector<Agent> agents{agent(1, 2.0, 0, {}), agent(2, 2.5, 0, {0})};
  CHECK(target_of(agents, assign_targets(agents, targets, config), 2) == 0u);
  // with nobody seeing it, the nearer takes it (a remembered intruder is searched for)
  const std::vector<Agent> blind{agent(1, 2.0, 0, {}), agent(2, 2.5, 0, {})};
  CHECK(target_of(blind, assign_targets(blind, targets, config), 1) == 0u);
}

TEST_CASE("assignment: hysteresis keeps the current follower until another is clearly nearer", "[coordination]") {
  const std::vector<WorldPoint> targets{{0, 0}};
  AssignmentConfig config;
  config.max_followers = 1;
  Agent follower = agent(2, 3.0, 0, {0});
  follower.following = WorldPoint{0.2, 0.0};
  // robot 1 is 0.8 m nearer: less than the hysteresis, robot 2 keeps it
  std::vector<Agent> agents{agent(1, 2.2, 0, {0}), follower};
  CHECK(target_of(agents, assign_targets(agents, targets, config), 2) == 0u);
  // robot 1 is 2 m nearer: it takes over
  agents[0].at = {1.0, 0.0};
  CHECK(target_of(agents, assign_targets(agents, targets, config), 1) == 0u);
}

TEST_CASE("assignment: with no target nobody is assigned", "[coordination]") {
  const std::vector<Agent> agents{agent(1, 0, 0), agent(2, 1, 1)};
  const auto out = assign_targets(agents, std::vector<WorldPoint>{}, {});
  CHECK_FALSE(out[0].has_value());
  CHECK_FALSE(out[1].has_value());
}

namespace {

// the role every robot's own run of the rule gives robot `id`, with `self` first in its list
// (as each robot builds it) and the teammates in any order
std::map<std::uint32_t, Role> roles_by_id(const std::vector<Agent>& agents, const std::vector<WorldPoint>& targets,
                                          const AssignmentConfig& config) {
  std::map<std::uint32_t, Role> out;
  const auto roles = assign_roles(agents, targets, config);
  for (std::size_t i = 0; i < agents.size(); ++i) out[agents[i].id] = roles[i];
  return out;
}

bool same(const std::map<std::uint32_t, Role>& a, const std::map<std::uint32_t, Role>& b) {
  if (a.size() != b.size()) return false;
  for (const auto& [id, r] : a) {
    const auto it = b.find(id);
    if (it == b.end() || it->second.target != r.target || it->second.backup != r.backup ||
        it->second.watch != r.watch) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("assignment: a spare robot backs up and watches every intruder with a lone follower", "[coordination]") {
  // blue (0) and green (1) 3.3 m apart, each followed from 2 m; robot 3 is 8 m back and sees both
  const std::vector<WorldPoint> targets{{20.5, 9.2}, {22.0, 6.3}};
  Agent r1 = agent(1, 18.5, 9.2, {0});
  r1.following = targets[0];
  Agent r2 = agent(2, 20.0, 6.3, {1});
  r2.following = targets[1];
  const Agent r3 = agent(3, 13.0, 8.0, {0, 1});
  const auto roles = roles_by_id({r1, r2, r3}, targets, {});
  CHECK(roles.at(1).target == 0u);
  CHECK_FALSE(roles.at(1).backup);
  CHECK(roles.at(2).target == 1u);
  CHECK_FALSE(roles.at(2).backup);
  // robot 3: a backup of the nearer (blue, 7.6 m), watching green as well (nobody else backs it up)
  CHECK(roles.at(3).backup);
  CHECK(roles.at(3).target == 0u);
  CHECK(roles.at(3).watch == std::vector<std::size_t>{0, 1});
}

TEST_CASE("assignment: after a follower's claim expires its intruder goes to the backup, on every robot alike",
          "[coordination]") {
  const std::vector<WorldPoint> targets{{20.5, 9.2}, {22.0, 6.3}};
  Agent r1 = agent(1, 18.5, 9.2, {0});
  r1.following = targets[0];
  Agent r3 = agent(3, 16.8, 7.4, {0, 1});  // the backup, already standing at its watch place
  r3.following = targets[0];
  // robot 2 (green's only follower) was killed: its claim expired, so it is in nobody's list.
  // Each survivor runs the rule on its own list, itself first, the teammates in its own order.
  const auto seen_by_1 = roles_by_id({r1, r3}, targets, {});
  const auto seen_by_3 = roles_by_id({r3, r1}, targets, {});
  CHECK(same(seen_by_1, seen_by_3));
  CHECK(seen_by_3.at(3).target == 1u);  // green, the orphan
  CHECK_FALSE(seen_by_3.at(3).backup);  // it follows it now
  CHECK(seen_by_3.at(1).target == 0u);  // blue keeps its follower (hysteresis)
  // views that differ by less than a millimetre (each robot placed the tracks itself) agree
  std::vector<WorldPoint> moved = targets;
  moved[1].x_m += 0.0004;
  Agent r3_moved = r3;
  r3_moved.at.y_m -= 0.0003;
  CHECK(same(roles_by_id({r3_moved, r1}, moved, {}), seen_by_1));
  // the orphan goes to a spare that does not see it too (a remembered track): there is nobody else
  Agent blind = agent(3, 12.0, 8.0, {});
  const auto blind_roles = roles_by_id({r1, blind}, targets, {});
  CHECK(blind_roles.at(3).target == 1u);
  CHECK_FALSE(blind_roles.at(3).backup);
}

TEST_CASE("assignment: a backup watches only intruders it can keep in view together", "[coordination]") {
  // two intruders 9 m apart: the spare backs up the nearer one and watches only it
  const std::vector<WorldPoint> targets{{0.0, 0.0}, {9.0, 0.0}};
  Agent r1 = agent(1, -2.0, 0.0, {0});
  r1.following = targets[0];
  Agent r2 = agent(2, 11.0, 0.0, {1});
  r2.following = targets[1];
  const Agent r3 = agent(3, 3.0, 4.0, {0, 1});
  const auto roles = roles_by_id({r3, r2, r1}, targets, {});
  CHECK(roles.at(3).backup);
  CHECK(roles.at(3).target == 0u);  // 5 m vs 7.2 m
  CHECK(roles.at(3).watch == std::vector<std::size_t>{0});
  // two spares: each intruder gets its own backup, none watches two
  const Agent r4 = agent(4, 7.0, 4.0, {1});
  const auto four = roles_by_id({r1, r2, r3, r4}, targets, {});
  CHECK(four.at(3).watch == std::vector<std::size_t>{0});
  CHECK(four.at(4).target == 1u);
  CHECK(four.at(4).watch == std::vector<std::size_t>{1});
}

TEST_CASE("watch_goal: one intruder is watched from beside its follower, several all in view", "[coordination]") {
  const WatchConfig config;
  // the follower stands west of the intruder; a backup coming from the same side stands turned away
  const WorldPoint target{0.0, 0.0};
  const WatchGoal one = watch_goal({-6.0, 0.5}, std::vector<WorldPoint>{target}, WorldPoint{-2.0, 0.0}, config);
  CHECK(std::hypot(one.stand.x_m, one.stand.y_m) == Approx(config.distance_m));
  const double angle = std::atan2(one.stand.y_m, one.stand.x_m);
  CHECK(std::abs(std::remainder(angle - M_PI, 2.0 * M_PI)) == Approx(config.min_separation_rad));
  CHECK(one.stand.y_m > 0.0);  // on the backup's own (north) side
  CHECK(one.look_at.x_m == Approx(0.0));
  // two intruders 3.3 m apart: the stand sees both within +-half_view_rad when facing their centre
  const std::vector<WorldPoint> two{{20.5, 9.2}, {22.0, 6.3}};
  const WatchGoal both = watch_goal({13.0, 8.0}, two, std::nullopt, config);
  const double facing = std::atan2(both.look_at.y_m - both.stand.y_m, both.look_at.x_m - both.stand.x_m);
  for (const WorldPoint& p : two) {
    const double bearing = std::remainder(std::atan2(p.y_m - both.stand.y_m, p.x_m - both.stand.x_m) - facing,
                                          2.0 * M_PI);
    CHECK(std::abs(bearing) <= config.half_view_rad + 1e-9);
    CHECK(std::hypot(p.x_m - both.stand.x_m, p.y_m - both.stand.y_m) >= config.distance_m - 1e-9);
  }
  CHECK(both.stand.x_m < 20.5);  // on the robot's (west) side
}

TEST_CASE("board: two intruders of one colour are two tracks, and a teammate's sighting joins the right one",
          "[coordination]") {
  TargetBoard board;
  const std::vector<SeenIntruder> own{{"blue", {5, 0}, 1.0, 1}, {"blue", {5, 3}, 1.0, 1}};
  const std::vector<SeenIntruder> peers{{"blue", {5.3, 3.2}, 0.95, 2}, {"green", {8, 8}, 0.95, 2}};
  const auto mine = board.update(1.0, own, peers);
  REQUIRE(board.tracks().size() == 3);
  REQUIRE(mine.size() == 2);
  CHECK(mine[0] != mine[1]);
  CHECK(board.tracks()[mine[0]].colour == "blue");
  CHECK(board.tracks()[mine[0]].at.y_m == Approx(0.0));
  CHECK(board.tracks()[mine[1]].at.y_m == Approx(3.0));  // its own sighting wins over the teammate's
  CHECK(board.find("green", {8.2, 8.1}) >= 0);
  CHECK(board.find("blue", {8.2, 8.1}) < 0);
}

TEST_CASE("board: a track is remembered for memory_s after the last sighting, then forgotten", "[coordination]") {
  BoardConfig config;
  config.memory_s = 2.0;
  TargetBoard board(config);
  const std::vector<SeenIntruder> own{{"green", {1, 1}, 0.0, 1}};
  board.update(0.0, own, {});
  board.update(1.9, {}, {});
  CHECK(board.tracks().size() == 1);
  CHECK_FALSE(board.tracks()[0].seen_by_self);
  board.update(2.1, {}, {});
  CHECK(board.tracks().empty());
}

TEST_CASE("board: the velocity of a track comes from its own consecutive sightings", "[coordination]") {
  BoardConfig config;
  config.velocity_gain = 1.0;
  TargetBoard board(config);
  board.update(0.0, std::vector<SeenIntruder>{{"blue", {0, 0}, 0.0, 1}}, {});
  board.update(0.5, std::vector<SeenIntruder>{{"blue", {0.1, 0}, 0.5, 1}}, {});
  REQUIRE(board.tracks().size() == 1);
  CHECK(board.tracks()[0].vx_m_s == Approx(0.2));
  const WorldPoint ahead = board.tracks()[0].predicted(1.0, 2.0);
  CHECK(ahead.x_m == Approx(0.2));
}

TEST_CASE("place_sighting: a blob straight ahead lands beyond its face on the robot's heading", "[coordination]") {
  const auto p = place_sighting(1.0, 2.0, 0.5 * 3.141592653589793, 2.0, 0.0, 0.05, 0.2);
  REQUIRE(p);
  CHECK(p->x_m == Approx(1.0).margin(1e-9));
  CHECK(p->y_m == Approx(4.25));
  CHECK_FALSE(place_sighting(0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0.05, 0.2));
}

}  // namespace picket::robot
