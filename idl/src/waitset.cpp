#include "picket/wire/waitset.hpp"

#include <pthread.h>
#include <signal.h>
#include <time.h>

#include "picket/wire/error.hpp"

namespace picket::wire {

namespace {
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}
constexpr long kPollNs = 100'000'000;  // how often the watcher checks for its own close
}  // namespace

ShutdownSignal::ShutdownSignal() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([this] {
    const sigset_t watched = stop_signals();
    const timespec poll{0, kPollNs};
    while (!closing_.load()) {
      const int sig = sigtimedwait(&watched, nullptr, &poll);
      if (sig > 0) {
        signal_.store(sig);
        request();
      }
    }
  });
}

ShutdownSignal::~ShutdownSignal() {
  closing_.store(true);
  if (watcher_.joinable()) watcher_.join();
  std::lock_guard lock(guards_mutex_);
  guards_.clear();
}

void ShutdownSignal::request() {
  requested_.store(true);
  trigger_guards();
}

void ShutdownSignal::trigger_guards() {
  std::lock_guard lock(guards_mutex_);
  for (const Entity& g : guards_) (void)dds_set_guardcondition(g.handle(), true);
}

void ShutdownSignal::attach(dds_entity_t participant, dds_entity_t waitset) {
  Entity guard(check(dds_create_guardcondition(participant), "dds_create_guardcondition", "shutdown"));
  check(dds_waitset_attach(waitset, guard.handle(), 0), "dds_waitset_attach", "shutdown");
  std::lock_guard lock(guards_mutex_);
  if (requested_.load()) (void)dds_set_guardcondition(guard.handle(), true);
  guards_.push_back(std::move(guard));
}

}  // namespace picket::wire
