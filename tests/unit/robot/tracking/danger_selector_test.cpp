// Algorithm 3's "probability of danger": the nearest intruder, with switching only when strictly
// nearer
#include "picket/robot/danger_selector.hpp"

#include <catch2/catch.hpp>

namespace picket::robot {
namespace {

ColourSighting seen(const std::string& name, int pixels, std::optional<double> distance_m) {
  ColourSighting s;
  s.name = name;
  s.pixels_left = pixels;
  s.distance_m = distance_m;
  return s;
}

ColourSighting unseen(const std::string& name) { return seen(name, 0, std::nullopt); }

TEST_CASE("a single visible intruder is followed", "[tracking]") {
  DangerSelector selector;
  CHECK(selector.update(std::vector{seen("blue", 50, 3.0), unseen("green")}) == "blue");
  CHECK(selector.current() == "blue");
}

TEST_CASE("of two intruders the nearer is followed", "[tracking]") {
  DangerSelector selector;
  CHECK(selector.update(std::vector{seen("blue", 50, 4.0), seen("green", 20, 2.5)}) == "green");
}

TEST_CASE("switch when the other comes strictly nearer, never on equal", "[tracking]") {
  DangerSelector selector;
  REQUIRE(selector.update(std::vector{seen("blue", 50, 4.0), seen("green", 50, 2.5)}) == "green");
  // blue closes in to exactly green's distance: no switch
  CHECK(selector.update(std::vector{seen("blue", 50, 2.5), seen("green", 50, 2.5)}) == "green");
  // blue strictly nearer: switch
  CHECK(selector.update(std::vector{seen("blue", 50, 2.4), seen("green", 50, 2.5)}) == "blue");
  // green back to equal: blue is kept
  CHECK(selector.update(std::vector{seen("blue", 50, 2.4), seen("green", 50, 2.4)}) == "blue");
}

TEST_CASE("with no current target an exact tie goes to the first class", "[tracking]") {
  DangerSelector selector;
  CHECK(selector.update(std::vector{seen("blue", 5, 3.0), seen("green", 500, 3.0)}) == "blue");
}

TEST_CASE("pixels without depth rank farther than any measured intruder", "[tracking]") {
  DangerSelector selector;
  SECTION("a measured one is preferred even if smaller") {
    CHECK(selector.update(std::vector{seen("blue", 900, std::nullopt), seen("green", 20, 9.5)}) ==
          "green");
  }
  SECTION("an unmeasured one is followed when it is all there is") {
    CHECK(selector.update(std::vector{seen("blue", 900, std::nullopt), unseen("green")}) ==
          "blue");
    // and dropped as soon as a measured one appears
    CHECK(selector.update(std::vector{seen("blue", 900, std::nullopt), seen("green", 20, 9.5)}) ==
          "green");
  }
  SECTION("between unmeasured ones, more pixels ranks nearer; equal pixels keep the current") {
    CHECK(selector.update(std::vector{seen("blue", 30, std::nullopt),
                                      seen("green", 60, std::nullopt)}) == "green");
    CHECK(selector.update(std::vector{seen("blue", 60, std::nullopt),
                                      seen("green", 60, std::nullopt)}) == "green");
  }
}

TEST_CASE("a target out of view is lost; the other visible one is taken", "[tracking]") {
  DangerSelector selector;
  REQUIRE(selector.update(std::vector{seen("blue", 50, 2.0), seen("green", 50, 3.0)}) == "blue");
  CHECK(selector.update(std::vector{unseen("blue"), seen("green", 50, 3.0)}) == "green");
  CHECK_FALSE(selector.update(std::vector{unseen("blue"), unseen("green")}));
  CHECK_FALSE(selector.current());
  // blue reappearing farther than green is not preferred just because it was followed before
  REQUIRE(selector.update(std::vector{seen("blue", 50, 2.0), unseen("green")}) == "blue");
  selector.reset();
  CHECK_FALSE(selector.current());
}

}  // namespace
}  // namespace picket::robot
