// the simulator's sensors over one world: every robot's sonar ring and RGB-D camera
#pragma once

#include <picket/sim/camera_rig.hpp>
#include <picket/sim/sonar.hpp>

#include <cstdint>

namespace picket::sim {

class World;

// The sonar rings of every robot of one world (which must outlive it).
class SonarArray {
 public:
  // Binds to `world`; settings come from world.scenario().sonar.
  explicit SonarArray(const World& world);
  // Reads robot `robot_id`'s eight sonars now (metres, +inf = no echo; all +inf if no such robot).
  SonarScan scan(std::uint32_t robot_id);

 private:
  const World* world_;
  Sonar sonar_;
};

}  // namespace picket::sim
