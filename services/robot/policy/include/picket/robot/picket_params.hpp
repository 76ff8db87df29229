// the picket policy's parameters: plain structs with commented defaults; a robot config file
// overrides them key by key in its `picket:` section (policy_config.cpp's key tables: the same
// names, one sub-section per struct, e.g. picket.pursuit.standoff_m)
#pragma once

#include "picket/robot/assignment.hpp"
#include "picket/robot/blob_detector.hpp"
#include "picket/robot/depth_obstacles.hpp"
#include "picket/robot/explorer.hpp"
#include "picket/robot/far_blob.hpp"
#include "picket/robot/footsteps.hpp"
#include "picket/robot/local_planner.hpp"
#include "picket/robot/mover_watch.hpp"
#include "picket/robot/target_board.hpp"
#include "picket/robot/wedge_escape.hpp"
#include "picket/thesis/constants.hpp"

namespace picket::robot {

// keeping the standoff and telling a dropout from a loss
struct PursuitParams {
  double standoff_m{thesis::kFollowDistance_m};  // depth of the target's near face to hold (thesis Table 4)
  double hold_band_m{0.12};         // within this of the standoff: "stop" (holding)
  double gain_per_s{0.9};           // forward speed per metre of standoff error
  double feedforward{1.0};          // share of the target's radial speed added to the command
  double max_speed_m_s{0.45};       // pursuit speed limit (intruders drive up to 0.22 m/s)
  double dropout_s{0.6};            // unseen this long: lost (before that: followed by prediction)
  double search_speed_m_s{0.4};     // driving to where a lost target was
  double arrive_radius_m{1.2};      // this near the remembered position: turn toward its side
  double search_turn_rad_s{0.8};    // turning to look for it
  double camera_forward_m{0.05};    // camera ahead of the robot origin (sightings are placed with it)
  double centre_offset_m{0.2};      // target centre beyond its near face
};

// everything the picket policy is built from
struct PicketParams {
  PursuitParams pursuit;            // standoff and search
  double claim_expiry_s{0.8};       // a teammate's claim older than this (sim time) is dead: about 3 of the
                                    // node's periodic claims (every 4th frame, 0.26 s), so one late is no death
  double teammate_radius_m{0.3};    // a teammate's body, kept clear of like an obstacle
  double teammate_horizon_m{3.0};   // teammates farther than this are not obstacles
  BlobDetectorConfig blobs;         // specks, depth percentile
  DepthObstacleConfig depth;        // depth-image obstacles
  BodyGeometry body;                // Pioneer 3-DX
  PlannerConfig planner;            // local planner
  EscapeConfig escape;              // wedge detection and escape
  ExplorerConfig explorer;          // exploring with nothing to follow
  BoardConfig board;                // world tracks of intruders
  AssignmentConfig assignment;      // the shared assignment rule
  WatchConfig watch;                // where a backup stands
  FarBlobConfig far_blob;           // when a blob beyond depth range is an intruder already known
  FootstepsConfig footsteps;        // a stalled search follows the footsteps of the teammate that saw it
  MoverConfig movers;               // bodies moving toward the robot (sonar range rates) and yielding to them
};

}  // namespace picket::robot
