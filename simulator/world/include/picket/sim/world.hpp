// the ODE world built from a scenario: floor, boundary walls, static and moving obstacles, Pioneer
// 3-DX robots and scripted intruders; stepped at a fixed step, deterministic, DDS-free
#pragma once

#include <picket/scenario/scenario.hpp>
#include <picket/scenario/footprint.hpp>
#include <picket/sim/motion.hpp>
#include <picket/sim/ode_handles.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace picket::sim {

using scenario::Pose2;

enum class BodyKind : std::uint8_t { kRobot, kIntruder, kObstacle, kWall };

// the truth about one body, as the monitor and the tests see it
struct BodyState {
  std::string name;                               // unique: robot_<id>, intruder name, obstacle name, wall_<side>
  BodyKind kind{BodyKind::kObstacle};             // what it is
  std::uint32_t robot_id{0};                      // robots only, else 0
  double x_m{0.0};                                // robots/intruders: origin (mid-axle); others: footprint centre
  double y_m{0.0};                                // as x_m
  double yaw_rad{0.0};                            // heading
  double vx_m_s{0.0};                             // velocity of (x_m, y_m)
  double vy_m_s{0.0};                             // velocity of (x_m, y_m)
  double yaw_rate_rad_s{0.0};                     // turn rate
  scenario::Shape shape{scenario::Shape::kBox};   // footprint shape
  double footprint_x_m{0.0};                      // footprint centre (ahead of/behind the origin for vehicles)
  double footprint_y_m{0.0};                      // footprint centre
  double size_x_m{0.0};                           // box: length along its heading
  double size_y_m{0.0};                           // box: width
  double radius_m{0.0};                           // cylinder: radius
  double height_m{0.0};                           // top above the floor
  scenario::Color color;                          // painted colour
};

// two bodies touching during one physics step (a robot or an intruder with anything but the floor)
struct ContactEvent {
  std::string body_a_name;  // first body
  std::string body_b_name;  // second body
  std::uint64_t step{0};    // the step in which they touched (step_count() after it)
  double time_s{0.0};       // sim time at the end of that step
};

// where the parts of a differential-drive base sit, in its own frame: x forward, y left, z up,
// origin at mid-axle on the floor
struct VehicleLayout {
  double length_m{scenario::kPioneerLength_m};         // chassis length
  double width_m{scenario::kPioneerWidth_m};           // chassis width (covers the wheels)
  double height_m{scenario::kPioneerHeight_m};         // chassis top above the floor
  double chassis_bottom_m{0.045};                      // chassis underside above the floor
  double chassis_center_x_m{0.0};                      // footprint centre: on the axle, so the body
                                                       // fits kPioneerFootprintRadius_m (0.294 m corners)
  double wheel_radius_m{scenario::kPioneerWheelRadius_m};  // drive wheel radius
  double wheel_width_m{0.05};                          // tyre width
  double track_m{scenario::kPioneerAxleTrack_m};       // distance between the wheel centres
  double caster_radius_m{0.04};                        // rear caster sphere
  double caster_x_m{-0.18};                            // caster centre, behind the axle
  double com_x_m{-0.07};                               // centre of mass: behind the axle ...
  double com_z_m{0.09};                                // ... and low, so hard braking cannot tip it
  double total_mass_kg{scenario::kPioneerMass_kg};     // whole base
  double wheel_mass_kg{0.4};                           // each drive wheel
};

// Pioneer 3-DX (SEED.md).
VehicleLayout pioneer_layout();
// An intruder: a Pioneer-like base with the intruder's footprint and height.
VehicleLayout intruder_layout(const scenario::Intruder& intruder);

// The physics world. Not thread-safe: one thread at a time calls it.
class World {
 public:
  // a geom sensors may hit, with the index in bodies() of the body that owns it
  struct SensedGeom {
    dGeomID geom;            // owned by the World
    std::size_t body_index;  // index into bodies()
  };

  // Builds floor, walls, obstacles and intruders (robots come with add_robot); throws
  // std::invalid_argument naming the offending field when the scenario cannot be built.
  explicit World(const scenario::Scenario& scenario);
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) = delete;  // member-wise assignment would free the ODE world first
  ~World();

  // Adds robot `id` (named robot_<id>) with its origin at `pose`; throws std::invalid_argument if
  // the id exists or the pose is outside the arena. Bodies are never removed.
  void add_robot(std::uint32_t id, const Pose2& pose);
  // True if robot `id` has a body.
  bool has_robot(std::uint32_t id) const;
  // The ids of every robot, ascending.
  std::vector<std::uint32_t> robot_ids() const;
  // Sets robot `id`'s wheel motor targets (rad/s, already validated); false if there is no such robot.
  bool set_wheel_speeds(std::uint32_t id, double left_rad_s, double right_rad_s);
  // Robot `id`'s origin pose (mid-axle on the floor) read from its chassis, if it exists.
  std::optional<Pose2> robot_pose(std::uint32_t id) const;

  // The intruders' names, in scenario order.
  std::vector<std::string> intruder_names() const;
  // Intruder `name`'s origin pose, if it exists.
  std::optional<Pose2> intruder_pose(const std::string& name) const;
  // Drives intruder `name` with these wheel speeds (rad/s) instead of its script until cleared.
  bool set_intruder_override(const std::string& name, double left_rad_s, double right_rad_s);
  // Hands intruder `name` back to its script; false if there is no such intruder.
  bool clear_intruder_override(const std::string& name);
  // True while intruder `name` is overridden.
  bool intruder_overridden(const std::string& name) const;

  // Advances one fixed step: moving obstacles and intruder scripts, collide, step, empty contacts.
  void step();
  // Sim time: step_count() * step_s().
  double time_s() const;
  // Physics steps taken so far.
  std::uint64_t step_count() const { return step_count_; }
  // The fixed physics step (scenario physics.step_s).
  double step_s() const { return step_s_; }
  // Steps solved with dWorldQuickStep because many vehicles touched in one island.
  std::uint64_t quick_steps() const { return quick_steps_; }

  // The state of every body: walls, obstacles, intruders, then robots in the order they were added;
  // an index into this vector is stable for the World's lifetime.
  std::vector<BodyState> bodies() const;
  // The number of bodies (bodies().size() without building the states).
  std::size_t body_count() const;
  // Contacts recorded since the last take_contacts(), oldest first (one per pair per step).
  const std::vector<ContactEvent>& contacts() const { return contacts_; }
  // Returns the recorded contacts and starts a new record.
  std::vector<ContactEvent> take_contacts();
  // Contacts dropped because nobody took them (the record keeps at most 100000).
  std::uint64_t dropped_contacts() const { return dropped_contacts_; }

  // True if a circle of `radius_m` at the pose lies inside the walls and overlaps no body's footprint.
  bool is_pose_free(const Pose2& pose, double radius_m) const;
  // The first of the scenario's spawn points where a Pioneer fits (kPioneerFootprintRadius_m).
  std::optional<Pose2> free_spawn_point() const;
  // The footprint of body `index` (as in bodies()) now.
  Footprint footprint(std::size_t index) const;
  // The floor inside the boundary walls.
  Rect inner_area() const;

  // The scenario the world was built from.
  const scenario::Scenario& scenario() const { return scenario_; }

  // --- for picket_sensors: ODE geometry, still owned by the World ---
  // Every geom but the floor, in creation order.
  const std::vector<SensedGeom>& sensed_geoms() const { return sensed_; }
  // The index in bodies() of robot `id`, if it exists.
  std::optional<std::size_t> robot_body_index(std::uint32_t id) const;
  // The index in bodies() of intruder `name`, if it exists.
  std::optional<std::size_t> intruder_body_index(const std::string& name) const;

 private:
  struct BodyRecord;
  struct Vehicle;
  struct Mover;

  std::size_t add_record(BodyRecord record);
  void add_static_box(const std::string& name, BodyKind kind, double cx, double cy, double yaw,
                      double sx, double sy, double height, scenario::Color color);
  void add_obstacle(const scenario::Obstacle& obstacle, std::size_t index);
  std::size_t add_vehicle(const std::string& name, BodyKind kind, std::uint32_t robot_id,
                          const VehicleLayout& layout, const Pose2& pose, scenario::Color color);
  Pose2 vehicle_pose(const Vehicle& vehicle) const;
  void apply_wheels(Vehicle& vehicle, double left_rad_s, double right_rad_s);
  void drive_intruders();
  void move_obstacles();
  void index_statics();
  void enable_statics_near_vehicles();
  void disable_statics();
  void tag_geom(dGeomID geom, std::size_t body_index, int role, unsigned long category,
                unsigned long collides, bool sensed);
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void on_near(dGeomID a, dGeomID b);
  void record_contact(std::size_t a, std::size_t b);
  std::size_t island_root(std::size_t vehicle);
  void join_islands(std::size_t a, std::size_t b);
  std::size_t largest_island();

  // members in creation order: destroyed in reverse (vehicles, movers, geoms, group, space, world)
  OdeLibrary library_;
  scenario::Scenario scenario_;
  double step_s_;
  OdeWorld world_;
  OdeSpace space_;
  OdeJointGroup contact_group_;
  OdeGeom floor_;
  std::vector<OdeGeom> static_geoms_;
  // ODE's hash space clears an n x n bit matrix on every collide, n its enabled geoms (312 MB a step at
  // 50,000 obstacles): the static geoms stay disabled, and each step enables only those that come near a
  // vehicle (the only bodies whose contacts count), so ODE reports the same pairs, in the same order
  std::optional<scenario::FootprintGrid> static_grid_;  // static_geoms_ by index, over their AABBs
  std::vector<std::size_t> statics_enabled_;           // indices enabled for this step
  std::vector<Mover> movers_;
  std::vector<Vehicle> vehicles_;

  std::vector<BodyRecord> records_;
  std::unordered_set<std::string> record_names_;  // every record's name (names are unique)
  std::vector<SensedGeom> sensed_;
  std::map<std::uint32_t, std::size_t> robots_;        // id -> vehicle index
  std::map<std::string, std::size_t> intruders_;       // name -> vehicle index
  std::uint64_t step_count_{0};
  unsigned long solver_seed_{0};  // ODE's dRand state for this world's quickstep
  std::uint64_t quick_steps_{0};
  std::vector<std::size_t> island_parent_;  // union-find over vehicles touching in this step
  std::vector<std::size_t> island_size_;
  std::vector<std::pair<std::size_t, std::size_t>> step_pairs_;  // contacts of this step, deduped
  std::vector<ContactEvent> contacts_;
  std::uint64_t dropped_contacts_{0};
};

}  // namespace picket::sim
