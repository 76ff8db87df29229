// teammates' footsteps, progress along a trail, and the way to a place: straight, or along a
// guide's footsteps once the straight way stalls
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "picket/robot/footsteps.hpp"

namespace picket::robot {
namespace {

double dist(const WorldPoint& a, const WorldPoint& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// an L: east along y = 0 from x = 0 to 4, then north along x = 4 to y = 4, one step per 0.25 m
std::vector<Step> l_trail() {
  std::vector<Step> out;
  double t = 0.0;
  for (int i = 0; i <= 16; ++i, t += 0.5) out.push_back({{0.25 * i, 0.0}, t});
  for (int i = 1; i <= 16; ++i, t += 0.5) out.push_back({{4.0, 0.25 * i}, t});
  return out;
}

}  // namespace

TEST_CASE("footsteps: a step per spacing, a trail per robot, cut at a time; a clock going back starts over",
          "[coordination]") {
  FootstepsConfig config;
  config.spacing_m = 0.25;
  config.max_steps = 10;
  Footsteps steps(config);
  CHECK(steps.trail(2).empty());
  steps.record(2, 0.0, {0.0, 0.0});
  steps.record(2, 0.1, {0.1, 0.0});  // nearer than the spacing: not a step
  steps.record(2, 0.2, {0.3, 0.0});
  steps.record(3, 0.2, {5.0, 5.0});
  steps.record(2, 0.3, {NAN, 0.0});  // refused
  REQUIRE(steps.trail(2).size() == 2);
  CHECK(steps.trail(2)[1].at.x_m == Approx(0.3));
  CHECK(steps.trail(3).size() == 1);
  CHECK(steps.steps_until(2, 0.1) == 1);
  CHECK(steps.steps_until(2, 0.2) == 2);
  CHECK(steps.steps_until(2, -1.0) == 0);
  CHECK(steps.steps_until(9, 5.0) == 0);
  // at most max_steps: the oldest go
  for (int i = 2; i < 30; ++i) steps.record(2, 0.1 * i + 1.0, {0.3 * i, 0.0});
  CHECK(steps.trail(2).size() == 10);
  CHECK(steps.trail(2).back().at.x_m == Approx(0.3 * 29));
  // another run of the sim (its clock behind the last step): a new trail
  steps.record(2, 0.05, {1.0, 1.0});
  REQUIRE(steps.trail(2).size() == 1);
  CHECK(steps.trail(2)[0].at.y_m == Approx(1.0));
}

TEST_CASE("footsteps: a robot joins a trail at its nearest step, heads look_ahead_m along it, never back",
          "[coordination]") {
  const FootstepsConfig config;  // look ahead 0.8 m, window 4 m, arrive 1.2 m
  const std::vector<Step> trail = l_trail();
  // beside the first leg at x = 2.1: joins at (2, 0), heads for (3, 0) (the first step 0.8 m or more along)
  auto g = trail_goal(trail, trail.size(), {2.1, 0.6}, std::nullopt, config);
  REQUIRE(g);
  CHECK(g->index == 8);
  CHECK(g->goal.x_m == Approx(3.0));
  CHECK(g->goal.y_m == Approx(0.0));
  CHECK_FALSE(g->arrived);
  // near the corner: the goal turns the corner with the trail
  g = trail_goal(trail, trail.size(), {3.9, 0.1}, std::size_t{8}, config);
  REQUIRE(g);
  CHECK(g->goal.x_m == Approx(4.0));
  CHECK(g->goal.y_m > 0.4);
  // having got to step 20 (up the second leg), a place nearer an earlier step does not send it back
  g = trail_goal(trail, trail.size(), {2.0, 0.2}, std::size_t{20}, config);
  REQUIRE(g);
  CHECK(g->index >= 20);
  // the trail cut at step 12 (where the guide saw the place): the goal never lies beyond it
  g = trail_goal(trail, 12, {2.6, 0.0}, std::nullopt, config);
  REQUIRE(g);
  CHECK(g->goal.x_m <= 2.75 + 1e-9);
  // within arrive_m of the cut trail's end: arrived
  CHECK(trail_goal(trail, 12, {2.0, 0.5}, std::nullopt, config)->arrived);
  CHECK(trail_goal(trail, trail.size(), {4.0, 3.2}, std::nullopt, config)->arrived);
  // nothing to follow
  CHECK_FALSE(trail_goal(trail, 0, {0.0, 0.0}, std::nullopt, config));
  CHECK_FALSE(trail_goal({}, 5, {0.0, 0.0}, std::nullopt, config));
}

TEST_CASE("footsteps: progress looks only a window ahead, so a trail that passes by itself again is not cut short",
          "[coordination]") {
  FootstepsConfig config;
  config.window_m = 2.0;
  // out along y = 0 to x = 5, back along y = 0.5 to x = 0: the way back passes the start
  std::vector<Step> trail;
  double t = 0.0;
  for (int i = 0; i <= 20; ++i, t += 0.5) trail.push_back({{0.25 * i, 0.0}, t});
  for (int i = 20; i >= 0; --i, t += 0.5) trail.push_back({{0.25 * i, 0.5}, t});
  // got to step 2 (x = 0.5) and now at y = 0.4: nearer the way back (y = 0.5) than the way out
  const auto g = trail_goal(trail, trail.size(), {0.5, 0.4}, std::size_t{2}, config);
  REQUIRE(g);
  CHECK(g->index < 21);  // still on the way out
  CHECK(g->goal.y_m == Approx(0.0));
}

TEST_CASE("footsteps: the way to a place is straight while it gets nearer, the guide's footsteps once it stalls",
          "[coordination]") {
  FootstepsConfig config;  // stall 3 s, progress 0.3 m
  const std::vector<Step> trail = l_trail();
  const WorldPoint place{3.0, 6.0};  // seen from the trail's end (4, 4), walled off from below
  FootstepRoute route(config);
  // getting nearer: straight at the place
  double t = 0.0;
  for (double y = 0.0; y <= 1.0; y += 0.1, t += 0.1) {
    const WorldPoint to = route.update(t, 7, {2.0, y}, place, 2, trail, trail.size());
    CHECK(dist(to, place) == Approx(0.0));
  }
  CHECK_FALSE(route.on_footsteps());
  // stuck at a wall at y = 1 for less than stall_s: still straight
  for (; t < 3.5; t += 0.1) route.update(t, 7, {2.0, 1.0}, place, 2, trail, trail.size());
  CHECK_FALSE(route.on_footsteps());
  // stalled: along the footsteps, from the step nearest (2, 0) on
  WorldPoint to = route.update(4.2, 7, {2.0, 1.0}, place, 2, trail, trail.size());
  CHECK(route.on_footsteps());
  CHECK(to.y_m == Approx(0.0));
  CHECK(to.x_m > 2.0);
  // up the second leg to its end, then straight at the place again
  to = route.update(8.0, 7, {4.0, 2.0}, place, 2, trail, trail.size());
  CHECK(route.on_footsteps());
  CHECK(to.x_m == Approx(4.0));
  CHECK(to.y_m > 2.0);
  to = route.update(9.0, 7, {4.0, 3.5}, place, 2, trail, trail.size());
  CHECK_FALSE(route.on_footsteps());
  CHECK(dist(to, place) == Approx(0.0));
  // another errand starts straight
  route.update(9.1, 8, {2.0, 1.0}, place, 2, trail, trail.size());
  CHECK_FALSE(route.on_footsteps());
  // stalled near the place (teammates or the target in the way, not a wall): straight on
  FootstepRoute near(config);
  const WorldPoint close{2.0, 4.0};  // 3 m from (2, 1), within min_distance_m
  for (t = 0.0; t < 10.0; t += 0.1) to = near.update(t, 7, {2.0, 1.0}, close, 2, trail, trail.size());
  CHECK_FALSE(near.on_footsteps());
  CHECK(dist(to, close) == Approx(0.0));
  // without a guide's footsteps a stall changes nothing
  FootstepRoute alone(config);
  for (t = 0.0; t < 10.0; t += 0.1) to = alone.update(t, 7, {2.0, 1.0}, place, 0, {}, 0);
  CHECK_FALSE(alone.on_footsteps());
  CHECK(dist(to, place) == Approx(0.0));
}

}  // namespace picket::robot
