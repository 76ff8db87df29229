// shutdown on SIGINT/SIGTERM: signals only ask the loop to stop (a guard condition), the loop ends cleanly
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <mutex>
#include <vector>
#include <thread>

#include "picket/wire/entity.hpp"

namespace picket::wire {

// Blocks SIGINT, SIGTERM and SIGHUP in every thread and watches them on a thread of its own. Create it
// first in main, before any participant, so Cyclone's threads inherit the blocked mask.
class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // True once a stop signal arrived (or request() was called).
  bool requested() const { return requested_.load(); }
  // The signal that arrived, 0 for none or a programmatic request.
  int signal_number() const { return signal_.load(); }
  // Asks for shutdown from code.
  void request();
  // Attaches a guard condition to `waitset` that triggers on shutdown; call once per waitset.
  void attach(dds_entity_t participant, dds_entity_t waitset);

 private:
  void trigger_guards();
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  std::atomic<bool> closing_{false};
  std::vector<Entity> guards_;
  std::mutex guards_mutex_;
  std::thread watcher_;
};

}  // namespace picket::wire
