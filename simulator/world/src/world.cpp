#include "picket/sim/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace picket::sim {
namespace {

// collision filtering by category (ODE lets a pair through if either side accepts the other):
// static geoms and kinematic obstacles only meet vehicles; a drive wheel touches the floor with a
// sphere (one contact straight under the axle, no tread scrub when turning) and everything else
// with its cylinder
constexpr unsigned long kFloorCategory = 1UL << 0;
constexpr unsigned long kStaticCategory = 1UL << 1;
constexpr unsigned long kVehicleCategory = 1UL << 2;
constexpr unsigned long kMoverCategory = 1UL << 3;
constexpr unsigned long kWheelGroundCategory = 1UL << 4;
constexpr unsigned long kWheelSideCategory = 1UL << 5;
constexpr unsigned long kFloorCollides = kVehicleCategory | kWheelGroundCategory;
constexpr unsigned long kStaticCollides = kVehicleCategory | kWheelSideCategory;
constexpr unsigned long kVehicleCollides =
    kFloorCategory | kStaticCategory | kVehicleCategory | kMoverCategory | kWheelSideCategory;
constexpr unsigned long kWheelSideCollides =
    kStaticCategory | kVehicleCategory | kMoverCategory | kWheelSideCategory;

// what a geom is to its body (packed into the geom's user data with the body index)
constexpr int kRoleStructure = 0;
constexpr int kRoleWheel = 1;
constexpr int kRoleCaster = 2;
constexpr std::size_t kNoBody = std::numeric_limits<std::size_t>::max();

constexpr int kMaxContactsPerPair = 4;
constexpr std::size_t kMaxKeptContacts = 100000;

// contacts as a spring-damper (ODE manual 3.8): stiff enough to sink 0.3 mm under a Pioneer's
// wheel load, damped near critically for a 9 kg base, so 4 ms steps stay quiet
constexpr double kContactStiffness_N_m = 1e5;
constexpr double kContactDamping_N_s_m = 2e3;
constexpr double kContactSurfaceLayer_m = 0.0005;
constexpr double kContactMaxCorrectingVel_m_s = 1.0;
constexpr double kJointErp = 0.2;
constexpr double kJointCfm = 1e-5;
// solver: dWorldStep (exact LCP per island) while every island is small: a lone base is 3 bodies
// and its wheel speeds come out exact; when more than this many vehicles touch in one island, its
// dense LCP gets slow, and that step uses dWorldQuickStep (linear cost, slightly soft)
constexpr std::size_t kDirectSolverMaxVehicles = 3;
constexpr int kQuickStepIterations = 50;
// bodies are spawned this far above the floor and settle in the first steps
constexpr double kSpawnLift_m = 0.001;

constexpr scenario::Color kRobotColor{190, 30, 30};  // Pioneer red

std::uintptr_t make_tag(std::size_t body_index, int role) {
  return (static_cast<std::uintptr_t>(body_index + 1) << 2) | static_cast<std::uintptr_t>(role);
}

std::size_t body_of_geom(dGeomID geom) {
  const auto tag = reinterpret_cast<std::uintptr_t>(dGeomGetData(geom));
  if (tag == 0) return kNoBody;  // the floor
  return static_cast<std::size_t>(tag >> 2) - 1;
}

int role_of_geom(dGeomID geom) {
  return static_cast<int>(reinterpret_cast<std::uintptr_t>(dGeomGetData(geom)) & 3U);
}

bool finite(double v) { return std::isfinite(v); }

std::string format_value(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void fail(const std::string& what, const std::string& field, double value,
                       const std::string& rule) {
  throw std::invalid_argument(what + ": " + field + " " + rule + " (got " + format_value(value) + ")");
}

void require_positive(const std::string& what, const std::string& field, double value) {
  if (!(finite(value) && value > 0.0)) fail(what, field, value, "must be a positive number");
}

void require_finite(const std::string& what, const std::string& field, double value) {
  if (!finite(value)) fail(what, field, value, "must be finite");
}

void set_yaw(dMatrix3 rotation, double yaw_rad) { dRFromAxisAndAngle(rotation, 0.0, 0.0, 1.0, yaw_rad); }

void validate_layout(const std::string& what, const VehicleLayout& layout) {
  require_positive(what, "length_m", layout.length_m);
  require_positive(what, "width_m", layout.width_m);
  require_positive(what, "wheel_radius_m", layout.wheel_radius_m);
  require_positive(what, "track_m", layout.track_m);
  require_positive(what, "total_mass_kg", layout.total_mass_kg);
  if (!(layout.height_m > layout.chassis_bottom_m + 0.02)) {
    fail(what, "height_m", layout.height_m,
         "must exceed the chassis clearance " + format_value(layout.chassis_bottom_m) + " m by 2 cm");
  }
  if (!(layout.total_mass_kg > 2.0 * layout.wheel_mass_kg)) {
    fail(what, "total_mass_kg", layout.total_mass_kg, "must exceed the two wheels' mass");
  }
}

}  // namespace

VehicleLayout pioneer_layout() { return VehicleLayout{}; }

VehicleLayout intruder_layout(const scenario::Intruder& intruder) {
  // the Pioneer's proportions stretched to the intruder's footprint
  VehicleLayout layout;
  const double stretch = intruder.length_m / scenario::kPioneerLength_m;
  layout.length_m = intruder.length_m;
  layout.width_m = intruder.width_m;
  layout.height_m = intruder.height_m;
  layout.chassis_center_x_m *= stretch;
  layout.caster_x_m *= stretch;
  layout.com_x_m *= stretch;
  layout.track_m = std::max(intruder.width_m - layout.wheel_width_m, 0.5 * intruder.width_m);
  return layout;
}

struct World::BodyRecord {
  std::string name;
  BodyKind kind{BodyKind::kObstacle};
  std::uint32_t robot_id{0};
  scenario::Shape shape{scenario::Shape::kBox};
  double size_x_m{0.0};
  double size_y_m{0.0};
  double radius_m{0.0};
  double height_m{0.0};
  scenario::Color color;
  double x_m{0.0};  // static bodies: footprint centre and yaw
  double y_m{0.0};
  double yaw_rad{0.0};
  std::size_t vehicle{kNoBody};  // index into vehicles_
  std::size_t mover{kNoBody};    // index into movers_
};

// a differential-drive base; members in creation order so joints go first, bodies last
struct World::Vehicle {
  VehicleLayout layout;
  std::size_t body_index{0};
  OdeBody chassis;
  OdeBody wheel_left;
  OdeBody wheel_right;
  OdeGeom chassis_geom;
  OdeGeom caster_geom;
  OdeGeom wheel_left_geom;    // tread cylinder: meets obstacles, walls and other vehicles
  OdeGeom wheel_right_geom;
  OdeGeom wheel_left_ground;  // sphere: meets the floor only
  OdeGeom wheel_right_ground;
  OdeJoint hinge_left;
  OdeJoint hinge_right;
  // intruders only
  std::optional<IntruderScript> script;
  DiffDriveGeometry drive;
  bool overridden{false};
  WheelSpeeds override_wheels;
};

// a kinematic obstacle moved along its waypoints
struct World::Mover {
  OdeBody body;
  OdeGeom geom;
  PolylinePath path;
  double speed_m_s{0.0};
};

World::World(const scenario::Scenario& scenario) : scenario_(scenario), step_s_(scenario.physics.step_s) {
  const scenario::Arena& arena = scenario_.arena;
  const scenario::PhysicsSettings& physics = scenario_.physics;
  // the loader's ranges and rules, from the same key tables (a scenario may be built in code)
  scenario::validate(scenario_);

  world_ = OdeWorld(ode_checked(dWorldCreate(), "dWorldCreate"));
  dWorldID w = world_.get();
  dWorldSetGravity(w, 0.0, 0.0, -physics.gravity_m_s2);
  dWorldSetERP(w, kJointErp);
  dWorldSetCFM(w, kJointCfm);
  dWorldSetContactSurfaceLayer(w, kContactSurfaceLayer_m);
  dWorldSetContactMaxCorrectingVel(w, kContactMaxCorrectingVel_m_s);
  dWorldSetQuickStepNumIterations(w, kQuickStepIterations);
  dWorldSetAutoDisableFlag(w, 0);

  // hash cells from 0.25 m (a wheel) up to the arena (a boundary wall)
  space_ = OdeSpace(ode_checked(dHashSpaceCreate(nullptr), "dHashSpaceCreate"));
  dSpaceSetCleanup(space_.get(), 0);  // every geom has its own owner
  const int max_level = std::max(
      0, static_cast<int>(std::ceil(std::log2(std::max(arena.size_x_m, arena.size_y_m)))));
  dHashSpaceSetLevels(space_.get(), -2, max_level);
  contact_group_ = OdeJointGroup(ode_checked(dJointGroupCreate(0), "dJointGroupCreate"));

  floor_ = OdeGeom(ode_checked(dCreatePlane(space_.get(), 0.0, 0.0, 1.0, 0.0), "dCreatePlane"));
  dGeomSetData(floor_.get(), nullptr);
  dGeomSetCategoryBits(floor_.get(), kFloorCategory);
  dGeomSetCollideBits(floor_.get(), kFloorCollides);

  // boundary walls, inside the rectangle (the floor geometry's arena_walls: the monitor uses the same)
  for (const scenario::Wall& wall : scenario::arena_walls(arena)) {
    const scenario::Footprint& box = wall.footprint;
    add_static_box(std::string(wall.name), BodyKind::kWall, box.centre.x_m, box.centre.y_m, box.yaw_rad,
                   2.0 * box.half_x_m, 2.0 * box.half_y_m, arena.wall_height_m, arena.wall_color);
  }

  for (std::size_t i = 0; i < scenario_.obstacles.size(); ++i) add_obstacle(scenario_.obstacles[i], i);

  const Rect inner = inner_area();
  for (const scenario::Intruder& intruder : scenario_.intruders) {
    const std::string what = "intruder '" + intruder.name + "'";
    if (intruder.name.empty()) throw std::invalid_argument("intruder: name must not be empty");
    require_finite(what, "start.x_m", intruder.start.x_m);
    require_finite(what, "start.y_m", intruder.start.y_m);
    require_finite(what, "start.yaw_rad", intruder.start.yaw_rad);
    const VehicleLayout layout = intruder_layout(intruder);
    const std::size_t vehicle_index = add_vehicle(intruder.name, BodyKind::kIntruder, 0, layout,
                                                  intruder.start, intruder.color);
    // the intruder's origin keeps its whole body inside the walls
    const double reach = std::hypot(
        std::max(std::abs(layout.chassis_center_x_m - 0.5 * layout.length_m),
                 std::abs(layout.chassis_center_x_m + 0.5 * layout.length_m)),
        0.5 * layout.width_m);
    Rect free_area{{inner.lower.x_m + reach, inner.lower.y_m + reach}, {inner.upper.x_m - reach, inner.upper.y_m - reach}};
    if (free_area.lower.x_m > free_area.upper.x_m) free_area.lower.x_m = free_area.upper.x_m = 0.5 * arena.size_x_m;
    if (free_area.lower.y_m > free_area.upper.y_m) free_area.lower.y_m = free_area.upper.y_m = 0.5 * arena.size_y_m;
    Vehicle& vehicle = vehicles_[vehicle_index];
    vehicle.script.emplace(intruder.motion, intruder.start, free_area);
    vehicle.drive = DiffDriveGeometry{layout.wheel_radius_m, layout.track_m, physics.max_wheel_speed_rad_s};
    intruders_.emplace(intruder.name, vehicle_index);
  }
  index_statics();
}

World::World(World&&) noexcept = default;

namespace {
// a geom's axis-aligned box on the floor, as a footprint
scenario::Footprint floor_box(dGeomID geom) {
  dReal aabb[6];
  dGeomGetAABB(geom, aabb);
  return scenario::Footprint::box({0.5 * (aabb[0] + aabb[1]), 0.5 * (aabb[2] + aabb[3]), 0.0}, aabb[1] - aabb[0],
                                  aabb[3] - aabb[2]);
}
// slack around a vehicle's box when looking for static geoms whose AABB may touch it
constexpr double kStaticQueryMargin_m = 0.05;
}  // namespace

void World::index_statics() {
  std::vector<scenario::Footprint> boxes;
  boxes.reserve(static_geoms_.size());
  for (const OdeGeom& g : static_geoms_) boxes.push_back(floor_box(g.get()));
  static_grid_.emplace(scenario::FootprintGrid::cell_for(boxes, kStaticQueryMargin_m));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    static_grid_->insert(i, boxes[i]);
    dGeomDisable(static_geoms_[i].get());
  }
}

void World::enable_statics_near_vehicles() {
  for (const Vehicle& v : vehicles_) {
    // the union of the vehicle's geoms' boxes (as ODE is about to compute them)
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    for (dGeomID g : {v.chassis_geom.get(), v.caster_geom.get(), v.wheel_left_geom.get(), v.wheel_right_geom.get(),
                      v.wheel_left_ground.get(), v.wheel_right_ground.get()}) {
      dReal aabb[6];
      dGeomGetAABB(g, aabb);
      lo_x = std::min(lo_x, static_cast<double>(aabb[0]));
      hi_x = std::max(hi_x, static_cast<double>(aabb[1]));
      lo_y = std::min(lo_y, static_cast<double>(aabb[2]));
      hi_y = std::max(hi_y, static_cast<double>(aabb[3]));
    }
    if (!std::isfinite(lo_x) || !std::isfinite(hi_x) || !std::isfinite(lo_y) || !std::isfinite(hi_y)) {
      // a vehicle ODE lost track of: every static geom may meet it, as before this index
      for (std::size_t i = 0; i < static_geoms_.size(); ++i) {
        if (dGeomIsEnabled(static_geoms_[i].get()) == 0) {
          dGeomEnable(static_geoms_[i].get());
          statics_enabled_.push_back(i);
        }
      }
      return;
    }
    const scenario::Footprint box =
        scenario::Footprint::box({0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y), 0.0}, hi_x - lo_x, hi_y - lo_y);
    for (std::size_t i : static_grid_->near(box, kStaticQueryMargin_m)) {
      if (dGeomIsEnabled(static_geoms_[i].get()) != 0) continue;
      dGeomEnable(static_geoms_[i].get());
      statics_enabled_.push_back(i);
    }
  }
}

void World::disable_statics() {
  for (std::size_t i : statics_enabled_) dGeomDisable(static_geoms_[i].get());
  statics_enabled_.clear();
}

World::~World() = default;

std::size_t World::add_record(BodyRecord record) {
  // a set, not a scan of the records: a world of 50,000 obstacles must not be built in quadratic time
  if (!record_names_.insert(record.name).second) {
    throw std::invalid_argument("body name '" + record.name + "' is used twice");
  }
  records_.push_back(std::move(record));
  return records_.size() - 1;
}

void World::tag_geom(dGeomID geom, std::size_t body_index, int role, unsigned long category,
                     unsigned long collides, bool sensed) {
  dGeomSetData(geom, reinterpret_cast<void*>(make_tag(body_index, role)));
  dGeomSetCategoryBits(geom, category);
  dGeomSetCollideBits(geom, collides);
  if (sensed) sensed_.push_back(SensedGeom{geom, body_index});
}

void World::add_static_box(const std::string& name, BodyKind kind, double cx, double cy, double yaw,
                           double sx, double sy, double height, scenario::Color color) {
  BodyRecord record;
  record.name = name;
  record.kind = kind;
  record.shape = scenario::Shape::kBox;
  record.size_x_m = sx;
  record.size_y_m = sy;
  record.height_m = height;
  record.color = color;
  record.x_m = cx;
  record.y_m = cy;
  record.yaw_rad = yaw;
  const std::size_t index = add_record(std::move(record));
  OdeGeom geom(ode_checked(dCreateBox(space_.get(), sx, sy, height), "dCreateBox"));
  dGeomSetPosition(geom.get(), cx, cy, 0.5 * height);
  dMatrix3 rotation;
  set_yaw(rotation, yaw);
  dGeomSetRotation(geom.get(), rotation);
  tag_geom(geom.get(), index, kRoleStructure, kStaticCategory, kStaticCollides, true);
  static_geoms_.push_back(std::move(geom));
}

void World::add_obstacle(const scenario::Obstacle& obstacle, std::size_t position) {
  const std::string name = obstacle.name.empty() ? "obstacle_" + std::to_string(position) : obstacle.name;
  const std::string what = "obstacle '" + name + "'";
  require_finite(what, "pose.x_m", obstacle.pose.x_m);
  require_finite(what, "pose.y_m", obstacle.pose.y_m);
  require_finite(what, "pose.yaw_rad", obstacle.pose.yaw_rad);
  require_positive(what, "height_m", obstacle.height_m);
  const bool cylinder = obstacle.shape == scenario::Shape::kCylinder;
  if (cylinder) {
    require_positive(what, "radius_m", obstacle.radius_m);
  } else {
    require_positive(what, "size_x_m", obstacle.size_x_m);
    require_positive(what, "size_y_m", obstacle.size_y_m);
  }
  if (obstacle.waypoints.empty()) {
    if (!cylinder) {
      add_static_box(name, BodyKind::kObstacle, obstacle.pose.x_m, obstacle.pose.y_m, obstacle.pose.yaw_rad,
                     obstacle.size_x_m, obstacle.size_y_m, obstacle.height_m, obstacle.color);
      return;
    }
  } else {
    require_positive(what, "speed_m_s", obstacle.speed_m_s);
    for (const scenario::Vec2& waypoint : obstacle.waypoints) {
      require_finite(what, "waypoints.x_m", waypoint.x_m);
      require_finite(what, "waypoints.y_m", waypoint.y_m);
    }
  }

  BodyRecord record;
  record.name = name;
  record.kind = BodyKind::kObstacle;
  record.shape = obstacle.shape;
  record.size_x_m = cylinder ? 2.0 * obstacle.radius_m : obstacle.size_x_m;
  record.size_y_m = cylinder ? 2.0 * obstacle.radius_m : obstacle.size_y_m;
  record.radius_m = cylinder ? obstacle.radius_m : 0.0;
  record.height_m = obstacle.height_m;
  record.color = obstacle.color;
  record.x_m = obstacle.pose.x_m;
  record.y_m = obstacle.pose.y_m;
  record.yaw_rad = cylinder ? 0.0 : obstacle.pose.yaw_rad;
  const bool moving = !obstacle.waypoints.empty();
  if (moving) record.mover = movers_.size();
  const std::size_t index = add_record(std::move(record));

  dSpaceID space = space_.get();
  OdeGeom geom(cylinder ? ode_checked(dCreateCylinder(space, obstacle.radius_m, obstacle.height_m), "dCreateCylinder")
                        : ode_checked(dCreateBox(space, obstacle.size_x_m, obstacle.size_y_m, obstacle.height_m),
                                      "dCreateBox"));
  dMatrix3 rotation;
  set_yaw(rotation, records_[index].yaw_rad);
  if (!moving) {
    dGeomSetPosition(geom.get(), obstacle.pose.x_m, obstacle.pose.y_m, 0.5 * obstacle.height_m);
    tag_geom(geom.get(), index, kRoleStructure, kStaticCategory, kStaticCollides, true);
    static_geoms_.push_back(std::move(geom));
    return;
  }
  Mover mover{OdeBody(ode_checked(dBodyCreate(world_.get()), "dBodyCreate")), std::move(geom),
              PolylinePath({obstacle.pose.x_m, obstacle.pose.y_m}, obstacle.waypoints, obstacle.loop),
              obstacle.speed_m_s};
  dBodySetKinematic(mover.body.get());
  dBodySetPosition(mover.body.get(), obstacle.pose.x_m, obstacle.pose.y_m, 0.5 * obstacle.height_m);
  dBodySetRotation(mover.body.get(), rotation);
  dGeomSetBody(mover.geom.get(), mover.body.get());
  tag_geom(mover.geom.get(), index, kRoleStructure, kMoverCategory, kStaticCollides, true);
  movers_.push_back(std::move(mover));
}

std::size_t World::add_vehicle(const std::string& name, BodyKind kind, std::uint32_t robot_id,
                               const VehicleLayout& layout, const Pose2& pose, scenario::Color color) {
  validate_layout(name, layout);
  BodyRecord record;
  record.name = name;
  record.kind = kind;
  record.robot_id = robot_id;
  record.shape = scenario::Shape::kBox;
  record.size_x_m = layout.length_m;
  record.size_y_m = layout.width_m;
  record.height_m = layout.height_m;
  record.color = color;
  record.vehicle = vehicles_.size();
  const std::size_t body_index = add_record(std::move(record));

  dWorldID w = world_.get();
  dSpaceID space = space_.get();
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  // a point of the vehicle frame in the world
  const auto to_world = [&](double lx, double ly, double lz) {
    return std::array<double, 3>{pose.x_m + c * lx - s * ly, pose.y_m + s * lx + c * ly, lz + kSpawnLift_m};
  };
  dMatrix3 yaw_rotation;
  set_yaw(yaw_rotation, pose.yaw_rad);

  Vehicle vehicle;
  vehicle.layout = layout;
  vehicle.body_index = body_index;

  // the chassis body sits at the centre of mass; its geoms are offset from it
  const double chassis_height = layout.height_m - layout.chassis_bottom_m;
  vehicle.chassis = OdeBody(ode_checked(dBodyCreate(w), "dBodyCreate"));
  dMass mass;
  dMassSetBoxTotal(&mass, layout.total_mass_kg - 2.0 * layout.wheel_mass_kg, layout.length_m, layout.width_m,
                   chassis_height);
  dBodySetMass(vehicle.chassis.get(), &mass);
  const auto com = to_world(layout.com_x_m, 0.0, layout.com_z_m);
  dBodySetPosition(vehicle.chassis.get(), com[0], com[1], com[2]);
  dBodySetRotation(vehicle.chassis.get(), yaw_rotation);

  std::array<OdeBody*, 2> wheel_bodies{&vehicle.wheel_left, &vehicle.wheel_right};
  dQuaternion yaw_q;
  dQuaternion axle_q;
  dQuaternion wheel_q;
  dQFromAxisAndAngle(yaw_q, 0.0, 0.0, 1.0, pose.yaw_rad);
  dQFromAxisAndAngle(axle_q, 1.0, 0.0, 0.0, -0.5 * std::numbers::pi);  // cylinder axis z -> vehicle y
  dQMultiply0(wheel_q, yaw_q, axle_q);
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 0.5 * layout.track_m : -0.5 * layout.track_m;
    OdeBody& wheel = *wheel_bodies[static_cast<std::size_t>(side)];
    wheel = OdeBody(ode_checked(dBodyCreate(w), "dBodyCreate"));
    dMassSetCylinderTotal(&mass, layout.wheel_mass_kg, 3, layout.wheel_radius_m, layout.wheel_width_m);
    dBodySetMass(wheel.get(), &mass);
    const auto centre = to_world(0.0, y, layout.wheel_radius_m);
    dBodySetPosition(wheel.get(), centre[0], centre[1], centre[2]);
    dBodySetQuaternion(wheel.get(), wheel_q);
  }

  vehicle.chassis_geom = OdeGeom(ode_checked(
      dCreateBox(space, layout.length_m, layout.width_m, chassis_height), "dCreateBox"));
  dGeomSetBody(vehicle.chassis_geom.get(), vehicle.chassis.get());
  dGeomSetOffsetPosition(vehicle.chassis_geom.get(), layout.chassis_center_x_m - layout.com_x_m, 0.0,
                         layout.chassis_bottom_m + 0.5 * chassis_height - layout.com_z_m);
  tag_geom(vehicle.chassis_geom.get(), body_index, kRoleStructure, kVehicleCategory, kVehicleCollides, true);

  vehicle.caster_geom = OdeGeom(ode_checked(dCreateSphere(space, layout.caster_radius_m), "dCreateSphere"));
  dGeomSetBody(vehicle.caster_geom.get(), vehicle.chassis.get());
  dGeomSetOffsetPosition(vehicle.caster_geom.get(), layout.caster_x_m - layout.com_x_m, 0.0,
                         layout.caster_radius_m - layout.com_z_m);
  tag_geom(vehicle.caster_geom.get(), body_index, kRoleCaster, kVehicleCategory, kVehicleCollides, true);

  std::array<OdeGeom*, 2> side_geoms{&vehicle.wheel_left_geom, &vehicle.wheel_right_geom};
  std::array<OdeGeom*, 2> ground_geoms{&vehicle.wheel_left_ground, &vehicle.wheel_right_ground};
  for (std::size_t side = 0; side < 2; ++side) {
    OdeGeom& tread = *side_geoms[side];
    tread = OdeGeom(
        ode_checked(dCreateCylinder(space, layout.wheel_radius_m, layout.wheel_width_m), "dCreateCylinder"));
    dGeomSetBody(tread.get(), wheel_bodies[side]->get());
    tag_geom(tread.get(), body_index, kRoleStructure, kWheelSideCategory, kWheelSideCollides, true);
    OdeGeom& ground = *ground_geoms[side];
    ground = OdeGeom(ode_checked(dCreateSphere(space, layout.wheel_radius_m), "dCreateSphere"));
    dGeomSetBody(ground.get(), wheel_bodies[side]->get());
    tag_geom(ground.get(), body_index, kRoleWheel, kWheelGroundCategory, kFloorCategory, false);
  }

  // hinges: body 1 is the wheel, so a positive motor speed spins the wheel forward about +y
  std::array<OdeJoint*, 2> hinges{&vehicle.hinge_left, &vehicle.hinge_right};
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 0.5 * layout.track_m : -0.5 * layout.track_m;
    OdeJoint& hinge = *hinges[static_cast<std::size_t>(side)];
    hinge = OdeJoint(ode_checked(dJointCreateHinge(w, nullptr), "dJointCreateHinge"));
    dJointAttach(hinge.get(), wheel_bodies[static_cast<std::size_t>(side)]->get(), vehicle.chassis.get());
    const auto anchor = to_world(0.0, y, layout.wheel_radius_m);
    dJointSetHingeAnchor(hinge.get(), anchor[0], anchor[1], anchor[2]);
    dJointSetHingeAxis(hinge.get(), -s, c, 0.0);
    dJointSetHingeParam(hinge.get(), dParamFMax, scenario_.physics.wheel_max_torque_nm);
    dJointSetHingeParam(hinge.get(), dParamVel, 0.0);
  }

  vehicles_.push_back(std::move(vehicle));
  return vehicles_.size() - 1;
}

void World::add_robot(std::uint32_t id, const Pose2& pose) {
  const std::string name = "robot_" + std::to_string(id);
  if (robots_.count(id) != 0) throw std::invalid_argument("add_robot(" + std::to_string(id) + "): robot exists");
  require_finite(name, "pose.x_m", pose.x_m);
  require_finite(name, "pose.y_m", pose.y_m);
  require_finite(name, "pose.yaw_rad", pose.yaw_rad);
  if (!scenario::contains(inner_area(), {pose.x_m, pose.y_m})) {
    throw std::invalid_argument("add_robot(" + std::to_string(id) + "): pose (" + format_value(pose.x_m) + ", " +
                                format_value(pose.y_m) + ") is outside the arena's walls");
  }
  const std::size_t vehicle_index = add_vehicle(name, BodyKind::kRobot, id, pioneer_layout(), pose, kRobotColor);
  robots_.emplace(id, vehicle_index);
}

bool World::has_robot(std::uint32_t id) const { return robots_.count(id) != 0; }

std::vector<std::uint32_t> World::robot_ids() const {
  std::vector<std::uint32_t> ids;
  ids.reserve(robots_.size());
  for (const auto& [id, index] : robots_) ids.push_back(id);
  return ids;
}

void World::apply_wheels(Vehicle& vehicle, double left_rad_s, double right_rad_s) {
  // a non-finite speed would poison the solver: treat it as a stop
  dJointSetHingeParam(vehicle.hinge_left.get(), dParamVel, finite(left_rad_s) ? left_rad_s : 0.0);
  dJointSetHingeParam(vehicle.hinge_right.get(), dParamVel, finite(right_rad_s) ? right_rad_s : 0.0);
}

bool World::set_wheel_speeds(std::uint32_t id, double left_rad_s, double right_rad_s) {
  const auto it = robots_.find(id);
  if (it == robots_.end()) return false;
  apply_wheels(vehicles_[it->second], left_rad_s, right_rad_s);
  return true;
}

Pose2 World::vehicle_pose(const Vehicle& vehicle) const {
  const dReal* p = dBodyGetPosition(vehicle.chassis.get());
  const dReal* r = dBodyGetRotation(vehicle.chassis.get());
  // origin = com + R * (-com_x, 0, -com_z); dMatrix3 rows are 4 wide
  const double ox = -vehicle.layout.com_x_m;
  const double oz = -vehicle.layout.com_z_m;
  return Pose2{p[0] + r[0] * ox + r[2] * oz, p[1] + r[4] * ox + r[6] * oz, std::atan2(r[4], r[0])};
}

std::optional<Pose2> World::robot_pose(std::uint32_t id) const {
  const auto it = robots_.find(id);
  if (it == robots_.end()) return std::nullopt;
  return vehicle_pose(vehicles_[it->second]);
}

std::vector<std::string> World::intruder_names() const {
  std::vector<std::string> names;
  for (const scenario::Intruder& intruder : scenario_.intruders) names.push_back(intruder.name);
  return names;
}

std::optional<Pose2> World::intruder_pose(const std::string& name) const {
  const auto it = intruders_.find(name);
  if (it == intruders_.end()) return std::nullopt;
  return vehicle_pose(vehicles_[it->second]);
}

bool World::set_intruder_override(const std::string& name, double left_rad_s, double right_rad_s) {
  const auto it = intruders_.find(name);
  if (it == intruders_.end()) return false;
  Vehicle& vehicle = vehicles_[it->second];
  vehicle.overridden = true;
  vehicle.override_wheels = WheelSpeeds{left_rad_s, right_rad_s};
  return true;
}

bool World::clear_intruder_override(const std::string& name) {
  const auto it = intruders_.find(name);
  if (it == intruders_.end()) return false;
  vehicles_[it->second].overridden = false;
  return true;
}

bool World::intruder_overridden(const std::string& name) const {
  const auto it = intruders_.find(name);
  return it != intruders_.end() && vehicles_[it->second].overridden;
}

std::optional<std::size_t> World::robot_body_index(std::uint32_t id) const {
  const auto it = robots_.find(id);
  if (it == robots_.end()) return std::nullopt;
  return vehicles_[it->second].body_index;
}

std::optional<std::size_t> World::intruder_body_index(const std::string& name) const {
  const auto it = intruders_.find(name);
  if (it == intruders_.end()) return std::nullopt;
  return vehicles_[it->second].body_index;
}

double World::time_s() const { return static_cast<double>(step_count_) * step_s_; }

void World::move_obstacles() {
  for (Mover& mover : movers_) {
    const scenario::Vec2 target = mover.path.advance(mover.speed_m_s * step_s_);
    const dReal* p = dBodyGetPosition(mover.body.get());
    // the velocity that lands exactly on the path point after this step (no drift)
    dBodySetLinearVel(mover.body.get(), (target.x_m - p[0]) / step_s_, (target.y_m - p[1]) / step_s_, 0.0);
    dBodySetAngularVel(mover.body.get(), 0.0, 0.0, 0.0);
  }
}

void World::drive_intruders() {
  const double now_s = time_s();
  for (Vehicle& vehicle : vehicles_) {
    if (!vehicle.script) continue;
    if (vehicle.overridden) {
      apply_wheels(vehicle, vehicle.override_wheels.left_rad_s, vehicle.override_wheels.right_rad_s);
      continue;
    }
    const Pose2 pose = vehicle_pose(vehicle);
    const dReal* v = dBodyGetLinearVel(vehicle.chassis.get());
    const Velocity2 desired = vehicle.script->update(now_s, pose, std::hypot(v[0], v[1]), step_s_);
    const WheelSpeeds wheels = steer(desired, pose.yaw_rad, vehicle.drive);
    apply_wheels(vehicle, wheels.left_rad_s, wheels.right_rad_s);
  }
}

void World::near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->on_near(a, b); }

void World::on_near(dGeomID a, dGeomID b) {
  const std::size_t body_a = body_of_geom(a);
  const std::size_t body_b = body_of_geom(b);
  if (body_a == body_b) return;  // parts of one vehicle
  dBodyID ode_a = dGeomGetBody(a);
  dBodyID ode_b = dGeomGetBody(b);
  const bool dynamic_a = ode_a != nullptr && dBodyIsKinematic(ode_a) == 0;
  const bool dynamic_b = ode_b != nullptr && dBodyIsKinematic(ode_b) == 0;
  if (!dynamic_a && !dynamic_b) return;

  std::array<dContact, kMaxContactsPerPair> contacts{};
  const int count = dCollide(a, b, kMaxContactsPerPair, &contacts[0].geom, sizeof(dContact));
  if (count <= 0) return;
  if (body_a != kNoBody && body_b != kNoBody) {
    record_contact(body_a, body_b);
    const std::size_t vehicle_a = records_[body_a].vehicle;
    const std::size_t vehicle_b = records_[body_b].vehicle;
    if (vehicle_a != kNoBody && vehicle_b != kNoBody) join_islands(vehicle_a, vehicle_b);
  }

  const double kp_h = step_s_ * kContactStiffness_N_m;
  const double erp = kp_h / (kp_h + kContactDamping_N_s_m);
  const double cfm = 1.0 / (kp_h + kContactDamping_N_s_m);
  dGeomID wheel = role_of_geom(a) == kRoleWheel ? a : (role_of_geom(b) == kRoleWheel ? b : nullptr);
  for (int i = 0; i < count; ++i) {
    dContact& contact = contacts[static_cast<std::size_t>(i)];
    dSurfaceParameters& surface = contact.surface;
    surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    // only the drive wheels grip (Coulomb, mu from the scenario); the caster rolls freely and
    // bumpers slide, which also keeps the four coplanar contacts of a face pressed on a face from
    // adding redundant friction rows that make the exact LCP degenerate
    surface.mu = wheel != nullptr ? scenario_.physics.friction_mu : 0.0;
    surface.soft_erp = erp;
    surface.soft_cfm = cfm;
    if (wheel != nullptr) {
      // first friction direction along the tread: the same grip whatever the heading
      const dReal* r = dGeomGetRotation(wheel);
      const double ax = r[2];
      const double ay = r[6];
      const double az = r[10];
      const dReal* n = contact.geom.normal;
      const double fx = ay * n[2] - az * n[1];
      const double fy = az * n[0] - ax * n[2];
      const double fz = ax * n[1] - ay * n[0];
      const double length = std::sqrt(fx * fx + fy * fy + fz * fz);
      if (length > 1e-6) {
        surface.mode |= dContactFDir1;
        contact.fdir1[0] = fx / length;
        contact.fdir1[1] = fy / length;
        contact.fdir1[2] = fz / length;
      }
    }
    dJointID joint = dJointCreateContact(world_.get(), contact_group_.get(), &contact);
    dJointAttach(joint, ode_a, ode_b);
  }
}

void World::record_contact(std::size_t a, std::size_t b) {
  const std::pair<std::size_t, std::size_t> key{std::min(a, b), std::max(a, b)};
  if (std::find(step_pairs_.begin(), step_pairs_.end(), key) == step_pairs_.end()) step_pairs_.push_back(key);
}

std::size_t World::island_root(std::size_t vehicle) {
  while (island_parent_[vehicle] != vehicle) {
    island_parent_[vehicle] = island_parent_[island_parent_[vehicle]];
    vehicle = island_parent_[vehicle];
  }
  return vehicle;
}

void World::join_islands(std::size_t a, std::size_t b) {
  const std::size_t root_a = island_root(a);
  const std::size_t root_b = island_root(b);
  if (root_a != root_b) island_parent_[std::max(root_a, root_b)] = std::min(root_a, root_b);
}

std::size_t World::largest_island() {
  island_size_.assign(vehicles_.size(), 0);
  std::size_t largest = 0;
  for (std::size_t v = 0; v < vehicles_.size(); ++v) largest = std::max(largest, ++island_size_[island_root(v)]);
  return largest;
}

void World::step() {
  OdeLibrary::prepare_thread();
  move_obstacles();
  drive_intruders();
  step_pairs_.clear();
  island_parent_.resize(vehicles_.size());
  for (std::size_t v = 0; v < vehicles_.size(); ++v) island_parent_[v] = v;
  enable_statics_near_vehicles();
  dSpaceCollide(space_.get(), this, &World::near_callback);
  disable_statics();
  if (largest_island() <= kDirectSolverMaxVehicles) {
    dWorldStep(world_.get(), step_s_);
  } else {
    // quickstep shuffles its constraints with ODE's one global random seed: give each world its
    // own continuing sequence so that worlds in one process do not disturb each other
    dRandSetSeed(solver_seed_);
    dWorldQuickStep(world_.get(), step_s_);
    solver_seed_ = dRandGetSeed();
    ++quick_steps_;
  }
  dJointGroupEmpty(contact_group_.get());
  ++step_count_;
  const double now_s = time_s();
  for (const auto& [a, b] : step_pairs_) {
    if (contacts_.size() >= kMaxKeptContacts) {
      ++dropped_contacts_;
      continue;
    }
    contacts_.push_back(ContactEvent{records_[a].name, records_[b].name, step_count_, now_s});
  }
}

std::size_t World::body_count() const { return records_.size(); }

std::vector<ContactEvent> World::take_contacts() {
  std::vector<ContactEvent> out;
  out.swap(contacts_);
  return out;
}

std::vector<BodyState> World::bodies() const {
  std::vector<BodyState> states;
  states.reserve(records_.size());
  for (std::size_t i = 0; i < records_.size(); ++i) {
    const BodyRecord& record = records_[i];
    BodyState state;
    state.name = record.name;
    state.kind = record.kind;
    state.robot_id = record.robot_id;
    state.shape = record.shape;
    state.size_x_m = record.size_x_m;
    state.size_y_m = record.size_y_m;
    state.radius_m = record.radius_m;
    state.height_m = record.height_m;
    state.color = record.color;
    if (record.vehicle != kNoBody) {
      const Vehicle& vehicle = vehicles_[record.vehicle];
      const Pose2 pose = vehicle_pose(vehicle);
      const dReal* p = dBodyGetPosition(vehicle.chassis.get());
      const dReal* r = dBodyGetRotation(vehicle.chassis.get());
      dVector3 velocity;
      dBodyGetPointVel(vehicle.chassis.get(), pose.x_m, pose.y_m,
                       p[2] - r[8] * vehicle.layout.com_x_m - r[10] * vehicle.layout.com_z_m, velocity);
      const dReal* w = dBodyGetAngularVel(vehicle.chassis.get());
      state.x_m = pose.x_m;
      state.y_m = pose.y_m;
      state.yaw_rad = pose.yaw_rad;
      state.vx_m_s = velocity[0];
      state.vy_m_s = velocity[1];
      state.yaw_rate_rad_s = w[2];
    } else if (record.mover != kNoBody) {
      const dBodyID body = movers_[record.mover].body.get();
      const dReal* p = dBodyGetPosition(body);
      const dReal* v = dBodyGetLinearVel(body);
      state.x_m = p[0];
      state.y_m = p[1];
      state.yaw_rad = record.yaw_rad;
      state.vx_m_s = v[0];
      state.vy_m_s = v[1];
    } else {
      state.x_m = record.x_m;
      state.y_m = record.y_m;
      state.yaw_rad = record.yaw_rad;
    }
    const Footprint print = footprint(i);
    state.footprint_x_m = print.centre.x_m;
    state.footprint_y_m = print.centre.y_m;
    states.push_back(std::move(state));
  }
  return states;
}

Footprint World::footprint(std::size_t index) const {
  const BodyRecord& record = records_.at(index);
  Pose2 pose{record.x_m, record.y_m, record.yaw_rad};
  if (record.vehicle != kNoBody) {
    const Vehicle& vehicle = vehicles_[record.vehicle];
    const Pose2 origin = vehicle_pose(vehicle);
    pose = Pose2{origin.x_m + std::cos(origin.yaw_rad) * vehicle.layout.chassis_center_x_m,
                 origin.y_m + std::sin(origin.yaw_rad) * vehicle.layout.chassis_center_x_m, origin.yaw_rad};
  } else if (record.mover != kNoBody) {
    const dReal* p = dBodyGetPosition(movers_[record.mover].body.get());
    pose.x_m = p[0];
    pose.y_m = p[1];
  }
  if (record.shape == scenario::Shape::kCylinder) return Footprint::circle({pose.x_m, pose.y_m}, record.radius_m);
  return Footprint::box(pose, record.size_x_m, record.size_y_m);
}

Rect World::inner_area() const { return scenario::inner_area(scenario_.arena); }

bool World::is_pose_free(const Pose2& pose, double radius_m) const {
  if (!finite(pose.x_m) || !finite(pose.y_m) || !finite(radius_m) || radius_m < 0.0) return false;
  const Rect inner = inner_area();
  const bool inside = pose.x_m - radius_m >= inner.lower.x_m && pose.x_m + radius_m <= inner.upper.x_m &&
                      pose.y_m - radius_m >= inner.lower.y_m && pose.y_m + radius_m <= inner.upper.y_m;
  if (!inside) return false;
  // touching counts as free
  for (std::size_t i = 0; i < records_.size(); ++i) {
    if (scenario::distance_to(footprint(i), {pose.x_m, pose.y_m}) < radius_m) return false;
  }
  return true;
}

std::optional<Pose2> World::free_spawn_point() const {
  for (const Pose2& spawn : scenario_.spawn_points) {
    if (is_pose_free(spawn, scenario::kPioneerFootprintRadius_m)) return spawn;
  }
  return std::nullopt;
}

}  // namespace picket::sim
