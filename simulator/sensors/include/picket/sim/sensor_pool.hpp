// every robot's sonar and camera of one frame, spread over a fixed pool of threads; the results are
// the bits the single-thread SonarArray and CameraRig give (each robot's noise stream is its own,
// whichever thread reads it)
#pragma once

#include <picket/sim/camera_rig.hpp>
#include <picket/sim/sonar.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <thread>
#include <vector>

namespace picket::sim {

class World;

// what the pool read for one robot in one call
struct RobotSensing {
  std::uint32_t robot_id{0};              // whose sensors
  SonarScan sonar{};                      // its eight sonars (all +inf if there is no such robot)
  const CameraView* camera{nullptr};      // its camera view when cameras were asked for, else null;
                                          // valid until the next sense_all
};

// Senses many robots of one world at once. Not itself thread-safe: one thread calls it.
class SensorPool {
 public:
  // `threads` readers in all, the calling thread included (1: serial, no thread is started;
  // 0: one per hardware thread). The world and the rig must outlive the pool.
  SensorPool(const World& world, CameraRig& cameras, unsigned threads);
  ~SensorPool();
  SensorPool(const SensorPool&) = delete;
  SensorPool& operator=(const SensorPool&) = delete;

  // Reads the sonar (and, if `with_camera`, renders the camera: call cameras.update_scene() first)
  // of every robot in `ids`; results in the order of `ids`. An id given twice is read twice.
  const std::vector<RobotSensing>& sense_all(const std::vector<std::uint32_t>& ids, bool with_camera);
  // The same, handing each robot's result to `on_ready` on the calling thread, in the order of `ids`,
  // as soon as it and every robot before it are read: robot i is published while robot i+1 renders.
  void sense_all(const std::vector<std::uint32_t>& ids, bool with_camera,
                 const std::function<void(const RobotSensing&)>& on_ready);

  // The number of readers, the calling thread included.
  unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1U; }

 private:
  struct Worker;

  void run_job(const std::vector<std::uint32_t>& ids, bool with_camera,
               const std::function<void(const RobotSensing&)>* on_ready);
  void read_one(Sonar& sonar, std::size_t slot);
  bool take_and_read(Sonar& sonar, std::uint32_t generation);
  void worker_loop(Worker& worker);

  const World* world_;
  CameraRig* cameras_;
  Sonar own_sonar_;                                // the calling thread's rays
  std::map<std::uint32_t, RandomStream> noise_;    // each robot's sonar noise, whoever reads it
  std::vector<std::unique_ptr<Worker>> workers_;

  // the job of the current call, written while no job is open
  const std::vector<std::uint32_t>* ids_{nullptr};
  bool with_camera_{false};
  std::vector<RandomStream*> slot_noise_;
  std::vector<RobotSensing> results_;
  std::vector<CameraView> missing_;                // a view per slot for ids the rig has no camera for
  std::vector<std::unique_ptr<std::atomic<bool>[]>> done_arrays_;  // the newest is in use; older ones
                                                   // stay alive for a worker's late notify
  std::atomic<bool>* done_{nullptr};
  std::size_t done_capacity_{0};
  std::atomic<std::size_t> job_size_{0};
  // generation (high 32 bits) and next unclaimed slot (low 32 bits): a slot is claimed by a
  // compare-exchange of the whole word, so a reader late from an earlier job can never claim a slot
  // of the next one; kClosed in the slot half means no job is open
  std::atomic<std::uint64_t> job_{0};
  std::uint32_t job_generation_{0};                // the last job opened to the workers
  std::atomic<std::uint32_t> generation_{0};       // bumped (and notified) when a job opens or to stop
  std::atomic<bool> stopping_{false};              // set before the last bump: workers leave
};

}  // namespace picket::sim
