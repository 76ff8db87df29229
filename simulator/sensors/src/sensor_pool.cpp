#include "picket/sim/sensor_pool.hpp"

#include <algorithm>

#include "picket/sim/world.hpp"

namespace picket::sim {

// one pool thread and the ODE rays it casts
struct SensorPool::Worker {
  explicit Worker(const scenario::SonarSettings& settings) : sonar(settings) {}
  Sonar sonar;
  std::thread thread;
};

SensorPool::SensorPool(const World& world, CameraRig& cameras, unsigned threads)
    : world_(&world), cameras_(&cameras), own_sonar_(world.scenario().sonar) {
  if (threads == 0) threads = std::max(1U, std::thread::hardware_concurrency());
  for (unsigned i = 1; i < threads; ++i) {
    workers_.push_back(std::make_unique<Worker>(world.scenario().sonar));
  }
  for (auto& worker : workers_) {
    Worker& w = *worker;
    w.thread = std::thread([this, &w] { worker_loop(w); });
  }
}

SensorPool::~SensorPool() {
  stopping_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& worker : workers_) {
    if (worker->thread.joinable()) worker->thread.join();
  }
}

const std::vector<RobotSensing>& SensorPool::sense_all(const std::vector<std::uint32_t>& ids, bool with_camera) {
  run_job(ids, with_camera, nullptr);
  return results_;
}

void SensorPool::sense_all(const std::vector<std::uint32_t>& ids, bool with_camera,
                           const std::function<void(const RobotSensing&)>& on_ready) {
  run_job(ids, with_camera, &on_ready);
}

void SensorPool::run_job(const std::vector<std::uint32_t>& ids, bool with_camera,
                         const std::function<void(const RobotSensing&)>* on_ready) {
  const std::size_t n = ids.size();
  // everything shared is prepared here, on one thread: ODE's lazy geom boxes, the noise streams,
  // the result slots; the readers then only write their own slot and their robot's own state
  Sonar::refresh_geoms(*world_);
  slot_noise_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    slot_noise_[i] = &noise_.try_emplace(ids[i], own_sonar_.noise_stream(ids[i])).first->second;
  }
  results_.assign(n, RobotSensing{});
  if (with_camera) missing_.resize(n);
  if (done_capacity_ < n) {
    done_ = std::make_unique<std::atomic<bool>[]>(n);
    done_capacity_ = n;
  }
  for (std::size_t i = 0; i < n; ++i) done_[i].store(false, std::memory_order_relaxed);
  ids_ = &ids;
  with_camera_ = with_camera;
  next_slot_.store(0, std::memory_order_relaxed);

  // a robot named twice would be read by two threads at once (its noise, its view): serially then
  std::vector<std::uint32_t> sorted(ids);
  std::sort(sorted.begin(), sorted.end());
  const bool distinct = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
  const bool parallel = !workers_.empty() && n > 1 && distinct;
  if (parallel) {
    busy_workers_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
  }
  // the calling thread reads too, and hands results out in order as they complete
  // no worker may still hold this job's state when the call returns (or throws from on_ready)
  auto join_job = [&] {
    if (!parallel) return;
    next_slot_.store(n, std::memory_order_relaxed);
    for (unsigned busy = busy_workers_.load(std::memory_order_acquire); busy != 0;
         busy = busy_workers_.load(std::memory_order_acquire)) {
      busy_workers_.wait(busy, std::memory_order_acquire);
    }
  };
  std::size_t delivered = 0;
  try {
    while (delivered < n) {
      if (done_[delivered].load(std::memory_order_acquire)) {
        if (on_ready != nullptr) (*on_ready)(results_[delivered]);
        ++delivered;
      } else if (!take_and_read(own_sonar_)) {
        done_[delivered].wait(false, std::memory_order_acquire);
      }
    }
  } catch (...) {
    join_job();
    throw;
  }
  join_job();
}

bool SensorPool::take_and_read(Sonar& sonar) {
  const std::size_t slot = next_slot_.fetch_add(1, std::memory_order_relaxed);
  if (slot >= ids_->size()) return false;
  read_one(sonar, slot);
  done_[slot].store(true, std::memory_order_release);
  done_[slot].notify_one();
  return true;
}

void SensorPool::read_one(Sonar& sonar, std::size_t slot) {
  const std::uint32_t id = (*ids_)[slot];
  RobotSensing& result = results_[slot];
  result.robot_id = id;
  result.sonar = sonar.scan(*world_, id, *slot_noise_[slot]);
  if (!with_camera_) return;
  if (cameras_->has_camera(id)) {
    result.camera = &cameras_->render(id);
  } else {
    missing_[slot] = CameraView{};
    missing_[slot].robot_id = id;
    result.camera = &missing_[slot];
  }
}

void SensorPool::worker_loop(Worker& worker) {
  OdeLibrary::prepare_thread();
  std::uint64_t seen = 0;
  for (;;) {
    generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (stopping_.load(std::memory_order_relaxed)) return;
    while (take_and_read(worker.sonar)) {
    }
    if (busy_workers_.fetch_sub(1, std::memory_order_acq_rel) == 1) busy_workers_.notify_one();
  }
}

}  // namespace picket::sim
