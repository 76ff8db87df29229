#include "picket/sim/sensor_pool.hpp"

#include <algorithm>

#include "picket/sim/world.hpp"

namespace picket::sim {
namespace {

constexpr std::uint64_t kClosed = 0xFFFFFFFFULL;  // the slot half of job_ while no job is open

constexpr std::uint64_t job_word(std::uint32_t generation, std::uint64_t slot) {
  return (static_cast<std::uint64_t>(generation) << 32) | slot;
}

}  // namespace

// one pool thread and the ODE rays it casts
struct SensorPool::Worker {
  explicit Worker(const scenario::SonarSettings& settings) : sonar(settings) {}
  Sonar sonar;
  std::thread thread;
};

SensorPool::SensorPool(const World& world, CameraRig& cameras, unsigned threads)
    : world_(&world), cameras_(&cameras), own_sonar_(world.scenario().sonar) {
  job_.store(job_word(0, kClosed), std::memory_order_relaxed);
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
  // everything shared is prepared here, on one thread, while no job is open: ODE's lazy geom boxes,
  // the noise streams, the result slots; the readers then only write their own slot and their
  // robot's own state
  Sonar::refresh_geoms(*world_);
  slot_noise_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    slot_noise_[i] = &noise_.try_emplace(ids[i], own_sonar_.noise_stream(ids[i])).first->second;
  }
  results_.assign(n, RobotSensing{});
  if (with_camera) missing_.resize(n);
  if (done_capacity_ < n) {
    // the old flags stay allocated: a worker may still be inside its notify of the last job
    done_capacity_ = std::max<std::size_t>(n, 2 * done_capacity_);
    done_arrays_.push_back(std::make_unique<std::atomic<bool>[]>(done_capacity_));
    done_ = done_arrays_.back().get();
  }
  for (std::size_t i = 0; i < n; ++i) done_[i].store(false, std::memory_order_relaxed);
  ids_ = &ids;
  with_camera_ = with_camera;
  job_size_.store(n, std::memory_order_relaxed);

  // a robot named twice would be read by two threads at once (its noise, its view): serially then
  std::vector<std::uint32_t> sorted(ids);
  std::sort(sorted.begin(), sorted.end());
  const bool distinct = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
  if (workers_.empty() || n < 2 || !distinct) {
    for (std::size_t i = 0; i < n; ++i) {
      read_one(own_sonar_, i);
      if (on_ready != nullptr) (*on_ready)(results_[i]);
    }
    return;
  }
  const std::uint32_t generation = ++job_generation_;
  job_.store(job_word(generation, 0), std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  // the calling thread reads too, and hands results out in order as they complete; it never waits
  // for a worker that has not claimed a slot (one the scheduler has not woken yet costs nothing)
  std::size_t delivered = 0;
  try {
    while (delivered < n) {
      if (done_[delivered].load(std::memory_order_acquire)) {
        if (on_ready != nullptr) (*on_ready)(results_[delivered]);
        ++delivered;
      } else if (!take_and_read(own_sonar_, generation)) {
        done_[delivered].wait(false, std::memory_order_acquire);
      }
    }
  } catch (...) {
    // no slot is claimed after this, and the claimed ones finish before the job's state changes
    const std::uint64_t claimed = job_.exchange(job_word(generation, kClosed), std::memory_order_acq_rel) & kClosed;
    for (std::size_t i = delivered; i < std::min<std::uint64_t>(claimed, n); ++i) {
      done_[i].wait(false, std::memory_order_acquire);
    }
    throw;
  }
  job_.store(job_word(generation, kClosed), std::memory_order_release);
}

bool SensorPool::take_and_read(Sonar& sonar, std::uint32_t generation) {
  std::uint64_t word = job_.load(std::memory_order_acquire);
  for (;;) {
    const std::uint64_t slot = word & kClosed;
    if ((word >> 32) != generation || slot >= job_size_.load(std::memory_order_relaxed)) return false;
    if (job_.compare_exchange_weak(word, word + 1, std::memory_order_acq_rel, std::memory_order_acquire)) {
      read_one(sonar, static_cast<std::size_t>(slot));
      std::atomic<bool>& done = done_[slot];
      done.store(true, std::memory_order_release);
      done.notify_one();
      return true;
    }
  }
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
  std::uint32_t seen = 0;
  for (;;) {
    generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (stopping_.load(std::memory_order_relaxed)) return;
    // whichever job is open now (a late wake-up may find a newer one, or none)
    const auto open = static_cast<std::uint32_t>(job_.load(std::memory_order_acquire) >> 32);
    while (take_and_read(worker.sonar, open)) {
    }
  }
}

}  // namespace picket::sim
