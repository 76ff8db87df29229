// the numbers of the thesis picket reproduces, each named once with where it comes from
// (/work/shared/seed/000_61d092ada2734ec2.txt; SEED.md distils it). Header-only (CMake target
// picket_thesis): every layer may depend on it. Values picket chose itself do not belong here.
#pragma once

#include <array>

namespace picket::thesis {

// ---- the controller (Fig. 14, lines 18-21 of the thesis's C code) ----
// TIME_STEP: the control period, ms (Fig. 14 line 19; every device is enabled with it, Fig. 15)
inline constexpr int kTimeStep_ms = 64;
// the same period in seconds
inline constexpr double kTimeStep_s = kTimeStep_ms / 1000.0;
// MAX_SPEED: the wheel speed cap, rad/s (Fig. 14 line 21)
inline constexpr double kMaxSpeed_rad_s = 5.24;
// both wheels cruise at 0.5 MAX_SPEED (Fig. 16 line 69, Fig. 17 lines 131-132)
inline constexpr double kCruiseFraction = 0.5;
// a turn adds/takes 0.5 rad/s on the wheels (Fig. 17 lines 133-138, Fig. 20)
inline constexpr double kTurnDelta_rad_s = 0.5;

// ---- the sonars (3.2.2, Fig. 2-3; Fig. 14 line 18) ----
// MAX_SENSOR_VALUE: a Webots sonar reads 1024 at 0 m (Fig. 14 line 18)
inline constexpr double kSonarMaxValue = 1024.0;
// the sonars detect obstacles within 5 m (3.2.2; 4.1 before Table 1); the raw value reaches 0 there
// (Fig. 17 line 124: `distance = 5.0 * (1.0 - average / MAX_SENSOR_VALUE)`)
inline constexpr double kSonarRange_m = 5.0;
// no echo from a surface met at more than half the 45 deg reflection cone (3.2.2, Fig. 3)
inline constexpr double kSonarMaxIncidence_deg = 22.5;
// 8 front sonars (3.2.2, Fig. 2)
inline constexpr int kFrontSonars = 8;

// ---- arithmetic-mean navigation (3.3, Fig. 16-17) ----
// obstacles around when the midpoint P is nearer than 3.2 m (Fig. 17 line 130)
inline constexpr double kObstacleTrigger_m = 3.2;
// the dead band around the midpoint, m (eq. 12-13; Fig. 17 lines 133, 136)
inline constexpr double kBalanceBand_m = 0.015;
// "no obstacle": every raw sonar value below 700 (Fig. 17 lines 142-149)
inline constexpr double kNoObstacleRaw = 700.0;

// ---- colour segmentation and the probability of danger (3.4-3.5, Fig. 12, 18-20) ----
// the image the pixel thresholds were written for (Fig. 18 line 158: total_pixel = 32768)
inline constexpr double kReferenceImagePixels = 32768.0;
// fewer pixels than this in total: turn to search (Fig. 12 step 6)
inline constexpr double kSearchBelowPixels = 10.0;
// more pixels than this of the followed intruder: stop (Fig. 11, Fig. 12 step 6)
inline constexpr double kStopAbovePixels = 3000.0;

// ---- the Kinect (3.2.3; 4.2 before Table 2) ----
// the range finder's maximum is set to 10 m (4.2, before Table 2; Fig. 18 line 162)
inline constexpr double kRangeFinderMax_m = 10.0;

// ---- the Pioneer 3-DX (3.2.2, Fig. 1; manufacturer's figures as SEED.md gives them) ----
inline constexpr double kPioneerWheelRadius_m = 0.0975;  // 195 mm wheels
inline constexpr double kPioneerAxleTrack_m = 0.33;      // wheel to wheel
inline constexpr double kPioneerLength_m = 0.45;         // body footprint along its heading
inline constexpr double kPioneerWidth_m = 0.38;          // body footprint across
inline constexpr double kPioneerHeight_m = 0.24;         // body height
inline constexpr double kPioneerMass_kg = 9.0;           // body mass

// one sonar of the front ring (robot frame: x forward, y left, origin mid-axle)
struct SonarMount {
  double x_m;        // position
  double y_m;        // position
  double angle_deg;  // beam axis, counter-clockwise from forward
};
// the ring, so0 on the left side (+90 deg) round the front to so7 on the right side (-90 deg) (3.2.2, Fig. 2;
// the mounts as SEED.md gives them)
inline constexpr std::array<SonarMount, kFrontSonars> kPioneerSonars{{{0.061, 0.140, 90.0},
                                                                      {0.110, 0.121, 50.0},
                                                                      {0.146, 0.079, 30.0},
                                                                      {0.164, 0.028, 10.0},
                                                                      {0.164, -0.028, -10.0},
                                                                      {0.146, -0.079, -30.0},
                                                                      {0.110, -0.121, -50.0},
                                                                      {0.061, -0.140, -90.0}}};
// the sonar ring's height above the floor (SEED.md)
inline constexpr double kSonarHeight_m = 0.11;

// ---- the intruders (4.3, Table 4: 1.45 m in about 13 s) ----
inline constexpr double kIntruderSpeed_m_s = 0.11;
// the followers of a moving intruder hold 1.79-1.82 m from it (4.3, Table 4)
inline constexpr double kFollowDistance_m = 1.8;

}  // namespace picket::thesis
