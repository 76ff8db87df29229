// far blobs (no depth reading) explained by known tracks, or left to be approached
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "picket/robot/far_blob.hpp"

namespace picket::robot {
namespace {

// the bearing of (x, y) from the origin facing +x
double bearing_of(double x, double y) { return std::atan2(y, x); }

}  // namespace

TEST_CASE("far blob: a track of its colour along its bearing explains it; off the bearing or another colour does not",
          "[coordination]") {
  const FarBlobConfig config;
  const WorldPoint camera{0.0, 0.0};
  const FarBlob green{"green", bearing_of(12.0, 4.0), 0.02, 200};
  const std::vector<KnownTarget> on_bearing{{"green", {12.3, 4.2}}};
  CHECK(far_blob_explained(green, camera, 0.0, on_bearing, config));
  // the same colour, 0.6 rad away (another intruder of that colour): not explained
  const std::vector<KnownTarget> elsewhere{{"green", {10.0, -3.0}}};
  CHECK_FALSE(far_blob_explained(green, camera, 0.0, elsewhere, config));
  // another colour on the bearing: not explained
  const std::vector<KnownTarget> blue_there{{"blue", {12.0, 4.0}}};
  CHECK_FALSE(far_blob_explained(green, camera, 0.0, blue_there, config));
  // the robot's heading counts: facing the blob, its bearing is about 0
  const FarBlob ahead{"green", 0.0, 0.02, 200};
  CHECK(far_blob_explained(ahead, camera, bearing_of(12.0, 4.0), on_bearing, config));
  CHECK_FALSE(far_blob_explained(ahead, camera, 0.0, on_bearing, config));
  // nothing known: nothing explained
  CHECK_FALSE(far_blob_explained(green, camera, 0.0, {}, config));
}

TEST_CASE("far blob: the allowed angle grows with the blob's width and with a nearer track's position error",
          "[coordination]") {
  FarBlobConfig config;
  config.bearing_tolerance_rad = 0.05;
  config.position_error_m = 1.0;
  const WorldPoint camera{0.0, 0.0};
  // a track 0.3 rad off the blob's bearing, 10 m away: atan(1/10) = 0.1 + 0.05 < 0.3
  const std::vector<KnownTarget> known{{"blue", {10.0 * std::cos(0.3), 10.0 * std::sin(0.3)}}};
  const FarBlob thin{"blue", 0.0, 0.01, 100};
  CHECK_FALSE(far_blob_explained(thin, camera, 0.0, known, config));
  // a blob 0.5 rad wide (half 0.25): 0.25 + 0.05 + 0.1 >= 0.3
  const FarBlob wide{"blue", 0.0, 0.25, 100};
  CHECK(far_blob_explained(wide, camera, 0.0, known, config));
  // the same angle at 3 m: atan(1/3) = 0.32 alone covers it
  const std::vector<KnownTarget> near{{"blue", {3.0 * std::cos(0.3), 3.0 * std::sin(0.3)}}};
  CHECK(far_blob_explained(thin, camera, 0.0, near, config));
}

TEST_CASE("far blob: the largest unexplained blob is approached; none when every blob is explained",
          "[coordination]") {
  const FarBlobConfig config;
  const WorldPoint camera{1.0, 1.0};
  // blue (large) is the followed intruder's bearing; green (small) and blue_2 (middle) are not known
  const std::vector<FarBlob> blobs{{"blue", 0.0, 0.05, 900},
                                   {"green", 0.4, 0.02, 100},
                                   {"blue", -0.4, 0.03, 300},
                                   {"green", std::numeric_limits<double>::quiet_NaN(), 0.0, 5000}};
  const std::vector<KnownTarget> followed{{"blue", {9.0, 1.0}}};
  const auto pick = far_blob_to_approach(blobs, camera, 0.0, followed, config);
  REQUIRE(pick);
  CHECK(*pick == 2);  // the second blue, larger than green; the blob without a bearing never
  // every blob with a bearing explained: nothing to approach
  const std::vector<KnownTarget> all{{"blue", {9.0, 1.0}},
                                     {"green", {1.0 + 8.0 * std::cos(0.4), 1.0 + 8.0 * std::sin(0.4)}},
                                     {"blue", {1.0 + 8.0 * std::cos(-0.4), 1.0 + 8.0 * std::sin(-0.4)}}};
  CHECK_FALSE(far_blob_to_approach(blobs, camera, 0.0, all, config));
  // nothing known at all: the largest blob with a bearing
  const auto first = far_blob_to_approach(blobs, camera, 0.0, {}, config);
  REQUIRE(first);
  CHECK(*first == 0);
}

}  // namespace picket::robot

namespace picket::robot {

TEST_CASE("far blob: of two robots whose rays meet at one far blob, the nearer keeps it and the other yields",
          "[coordination]") {
  const FarBlobConfig config;
  // the blob at (14, 0); robot 1's camera at (0, 0), robot 2's at (4, 6): both far beyond 8 m depth range
  const WorldPoint c1{0.0, 0.0};
  const WorldPoint c2{4.0, 6.0};
  const double b1 = std::atan2(0.0, 14.0);
  const double b2 = std::atan2(0.0 - 6.0, 14.0 - 4.0);
  const FarBlob seen_by_1{"green", b1, 0.02, 100};
  const FarBlob seen_by_2{"green", b2, 0.02, 100};
  const std::vector<FarClaim> claim_of_1{{1, "green", c1, b1}};
  const std::vector<FarClaim> claim_of_2{{2, "green", c2, b2}};
  // robot 2 is nearer (11.7 m vs 14 m): robot 1 yields, robot 2 keeps it
  CHECK(far_blob_yielded(seen_by_1, c1, 0.0, 1, claim_of_2, config));
  CHECK_FALSE(far_blob_yielded(seen_by_2, c2, 0.0, 2, claim_of_1, config));
  // another colour, or a ray that meets mine behind me or beyond ray_max_m: not the same blob
  const std::vector<FarClaim> blue{{2, "blue", c2, b2}};
  CHECK_FALSE(far_blob_yielded(seen_by_1, c1, 0.0, 1, blue, config));
  // toward (-10, 0): it meets my ray 10 m behind me
  const std::vector<FarClaim> away{{2, "green", c2, std::atan2(-6.0, -14.0)}};
  CHECK_FALSE(far_blob_yielded(seen_by_1, c1, 0.0, 1, away, config));
  // a claim of its own is never a reason to yield
  CHECK_FALSE(far_blob_yielded(seen_by_1, c1, 0.0, 1, claim_of_1, config));
  // far_blob_to_approach skips the yielded blob and takes the next one
  const std::vector<FarBlob> blobs{seen_by_1, {"blue", 0.3, 0.02, 50}};
  const auto pick = far_blob_to_approach(blobs, c1, 0.0, {}, config, 1, claim_of_2);
  REQUIRE(pick);
  CHECK(*pick == 1);
}

TEST_CASE("far blob: side-by-side rays are one blob, the robot farther along keeps it; a tie goes to the lower id",
          "[coordination]") {
  const FarBlobConfig config;
  const WorldPoint me{0.0, 0.0};
  const FarBlob ahead{"green", 0.0, 0.02, 100};
  // a teammate 3 m ahead of me on a parallel ray 0.8 m to the side: it is nearer
  const std::vector<FarClaim> in_front{{5, "green", {3.0, 0.8}, 0.0}};
  CHECK(far_blob_yielded(ahead, me, 0.0, 7, in_front, config));
  // 3 m behind me: I keep it
  const std::vector<FarClaim> behind{{5, "green", {-3.0, 0.8}, 0.0}};
  CHECK_FALSE(far_blob_yielded(ahead, me, 0.0, 7, behind, config));
  // 3 m to the side (beyond lane_m): another blob
  const std::vector<FarClaim> beside{{5, "green", {3.0, 3.0}, 0.0}};
  CHECK_FALSE(far_blob_yielded(ahead, me, 0.0, 7, beside, config));
  // level with me: the lower id keeps it, whichever robot applies the rule
  const std::vector<FarClaim> level_low{{5, "green", {0.2, 0.5}, 0.0}};
  const std::vector<FarClaim> level_high{{9, "green", {0.2, 0.5}, 0.0}};
  CHECK(far_blob_yielded(ahead, me, 0.0, 7, level_low, config));
  CHECK_FALSE(far_blob_yielded(ahead, me, 0.0, 7, level_high, config));
  // not a number anywhere: no reason to yield
  const std::vector<FarClaim> nan_claim{{5, "green", {std::nan(""), 0.0}, 0.0}};
  CHECK_FALSE(far_blob_yielded(ahead, me, 0.0, 7, nan_claim, config));
}

}  // namespace picket::robot
