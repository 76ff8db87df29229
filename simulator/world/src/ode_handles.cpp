#include "picket/sim/ode_handles.hpp"

#include <cstdarg>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>

namespace picket::sim {
namespace {

constexpr std::size_t kMaxKeptMessages = 256;

struct LibraryState {
  std::mutex mutex;
  int references{0};
  std::uint64_t message_count{0};
  std::deque<std::string> messages;
};

LibraryState& state() {
  static LibraryState instance;
  return instance;
}

// ODE's message handler: keeps the text instead of printing it (library code never prints)
void on_ode_message(int errnum, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  LibraryState& s = state();
  std::lock_guard lock(s.mutex);
  ++s.message_count;
  s.messages.push_back("ODE message " + std::to_string(errnum) + ": " + text);
  if (s.messages.size() > kMaxKeptMessages) s.messages.pop_front();
}

void acquire() {
  LibraryState& s = state();
  std::lock_guard lock(s.mutex);
  if (s.references == 0) {
    if (dInitODE2(0) == 0) throw std::runtime_error("dInitODE2(0): ODE failed to initialise");
    dSetMessageHandler(&on_ode_message);
  }
  ++s.references;
}

void release() noexcept {
  LibraryState& s = state();
  std::lock_guard lock(s.mutex);
  if (--s.references == 0) dCloseODE();
}

}  // namespace

OdeLibrary::OdeLibrary() {
  acquire();
  if (!prepare_thread()) {
    release();
    throw std::runtime_error("dAllocateODEDataForThread(dAllocateMaskAll): out of memory");
  }
}

// a copy only adds a reference: ODE is already initialised by `other`
OdeLibrary::OdeLibrary(const OdeLibrary&) noexcept {
  LibraryState& s = state();
  std::lock_guard lock(s.mutex);
  ++s.references;
}

OdeLibrary& OdeLibrary::operator=(const OdeLibrary&) noexcept { return *this; }

OdeLibrary::~OdeLibrary() { release(); }

bool OdeLibrary::prepare_thread() noexcept {
  thread_local bool prepared = false;
  if (!prepared) prepared = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  return prepared;
}

std::uint64_t OdeLibrary::message_count() {
  LibraryState& s = state();
  std::lock_guard lock(s.mutex);
  return s.message_count;
}

std::vector<std::string> OdeLibrary::take_messages() {
  LibraryState& s = state();
  std::lock_guard lock(s.mutex);
  std::vector<std::string> out(s.messages.begin(), s.messages.end());
  s.messages.clear();
  return out;
}

void throw_ode_failure(const char* call) {
  throw std::runtime_error(std::string(call) + ": ODE returned no handle");
}

}  // namespace picket::sim
