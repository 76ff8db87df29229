#include "picket/sim/sensors.hpp"

#include "picket/sim/world.hpp"

namespace picket::sim {

SonarArray::SonarArray(const World& world) : world_(&world), sonar_(world.scenario().sonar) {}

SonarScan SonarArray::scan(std::uint32_t robot_id) { return sonar_.scan(*world_, robot_id); }

}  // namespace picket::sim
