// the cadence of a robot's claims to its teammates: periodic, and at once on a change that matters
#include <catch2/catch.hpp>

#include <stdexcept>

#include "picket/robot/claim_cadence.hpp"

namespace picket::robot {

TEST_CASE("claim cadence: the first claim goes out, then one every n-th frame while nothing changes",
          "[coordination]") {
  ClaimCadence cadence(4);
  const ClaimGist quiet{0, "", true, {}};
  std::vector<int> sent;
  for (int frame = 0; frame < 12; ++frame) {
    if (cadence.due(quiet)) sent.push_back(frame);
  }
  CHECK(sent == std::vector<int>{0, 4, 8});
}

TEST_CASE("claim cadence: a change of mode, target, pose or what is seen goes out at once, and restarts the count",
          "[coordination]") {
  ClaimCadence cadence(4);
  const ClaimGist base{1, "blue", true, {"blue"}};
  REQUIRE(cadence.due(base));
  CHECK_FALSE(cadence.due(base));
  ClaimGist mode = base;
  mode.mode = 3;
  CHECK(cadence.due(mode));
  CHECK_FALSE(cadence.due(mode));
  CHECK_FALSE(cadence.due(mode));
  ClaimGist target = mode;
  target.target = "green";
  CHECK(cadence.due(target));
  ClaimGist lost_pose = target;
  lost_pose.has_pose = false;
  CHECK(cadence.due(lost_pose));
  ClaimGist sees_more = lost_pose;
  sees_more.seen = {"blue", "green"};
  CHECK(cadence.due(sees_more));
  // back to a gist seen before is a change too (teammates hold the newest one)
  CHECK(cadence.due(base));
  // the count restarted at the change: three quiet frames, then the periodic claim
  CHECK_FALSE(cadence.due(base));
  CHECK_FALSE(cadence.due(base));
  CHECK_FALSE(cadence.due(base));
  CHECK(cadence.due(base));
}

TEST_CASE("claim cadence: every 1 is every frame; 0 is refused", "[coordination]") {
  ClaimCadence every(1);
  const ClaimGist g{0, "", false, {}};
  for (int i = 0; i < 5; ++i) CHECK(every.due(g));
  CHECK_THROWS_AS(ClaimCadence(0), std::invalid_argument);
}

}  // namespace picket::robot
