// the shared assignment rule on constructed claim sets, and the world tracks it runs on
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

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
