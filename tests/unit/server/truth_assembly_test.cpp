// the truth frame's bodies: what moves goes every frame, the rest once; whose collision a contact is
#include <catch2/catch.hpp>

#include "truth_assembly.hpp"

using namespace picket::sim;

namespace {
BodyState body(std::string name, BodyKind kind, std::uint32_t robot_id = 0) {
  BodyState b;
  b.name = std::move(name);
  b.kind = kind;
  b.robot_id = robot_id;
  return b;
}
std::vector<std::string> names(const std::vector<BodyState>& bodies) {
  std::vector<std::string> out;
  for (const BodyState& b : bodies) out.push_back(b.name);
  return out;
}
}  // namespace

TEST_CASE("frame 0 carries every body, later frames what moves", "[server][truth]") {
  const std::vector<BodyState> world{body("robot_1", BodyKind::kRobot, 1), body("wall_north", BodyKind::kWall),
                                     body("cart", BodyKind::kObstacle), body("crate", BodyKind::kObstacle),
                                     body("alice", BodyKind::kIntruder), body("robot_4", BodyKind::kRobot, 4)};
  const std::set<std::string> moving{"cart"};
  CHECK(names(truth_bodies(world, moving, 0).carried) ==
        std::vector<std::string>{"robot_1", "wall_north", "cart", "crate", "alice", "robot_4"});
  const TruthBodies later = truth_bodies(world, moving, 1);
  CHECK(names(later.carried) == std::vector<std::string>{"robot_1", "cart", "alice", "robot_4"});
  CHECK(later.robot_of == std::map<std::string, std::uint32_t>{{"robot_1", 1}, {"robot_4", 4}});
  CHECK(later.robot_in({"alice", "robot_4"}) == 4);
  CHECK(later.robot_in({"robot_1", "robot_4"}) == 1);
  CHECK(later.robot_in({"cart", "crate"}) == 0);
}
