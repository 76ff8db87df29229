// one owning, move-only C++ type per ODE handle (world, space, body, geom, joint, joint group), and
// the process-wide ODE initialisation they all depend on
#pragma once

#include <ode/ode.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

static_assert(sizeof(dReal) == 8, "picket needs the double-precision build of ODE (dDOUBLE)");

namespace picket::sim {

// Keeps ODE initialised while any instance lives: dInitODE2 with the first, dCloseODE after the last.
// Copying takes one more reference. ODE's warnings are collected here instead of printed.
class OdeLibrary {
 public:
  OdeLibrary();
  OdeLibrary(const OdeLibrary& other) noexcept;
  OdeLibrary& operator=(const OdeLibrary& other) noexcept;
  ~OdeLibrary();

  // Makes the calling thread ready to call ODE (a no-op after its first success on a thread);
  // false if ODE could not allocate the thread's data.
  static bool prepare_thread() noexcept;
  // Number of ODE messages (warnings such as LCP failures) since the process started.
  static std::uint64_t message_count();
  // Returns the ODE messages not yet taken, oldest first, and forgets them (at most 256 are kept).
  static std::vector<std::string> take_messages();
};

// An owning ODE handle: destroys the handle with `Destroy` exactly once; move-only; never throws.
template <typename Id, void (*Destroy)(Id)>
class OdeHandle {
 public:
  OdeHandle() noexcept = default;
  explicit OdeHandle(Id id) noexcept : id_(id) {}
  OdeHandle(const OdeHandle&) = delete;
  OdeHandle& operator=(const OdeHandle&) = delete;
  OdeHandle(OdeHandle&& other) noexcept : id_(std::exchange(other.id_, nullptr)) {}
  OdeHandle& operator=(OdeHandle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, nullptr);
    }
    return *this;
  }
  ~OdeHandle() { reset(); }

  // The raw ODE id (still owned by this object).
  Id get() const noexcept { return id_; }
  // True while a handle is held.
  explicit operator bool() const noexcept { return id_ != nullptr; }
  // Destroys the held handle now, if any.
  void reset() noexcept {
    if (id_ != nullptr) {
      Destroy(id_);
      id_ = nullptr;
    }
  }

 private:
  Id id_{nullptr};
};

using OdeWorld = OdeHandle<dWorldID, &dWorldDestroy>;
using OdeSpace = OdeHandle<dSpaceID, &dSpaceDestroy>;
using OdeBody = OdeHandle<dBodyID, &dBodyDestroy>;
using OdeGeom = OdeHandle<dGeomID, &dGeomDestroy>;
using OdeJoint = OdeHandle<dJointID, &dJointDestroy>;
using OdeJointGroup = OdeHandle<dJointGroupID, &dJointGroupDestroy>;

// Throws std::runtime_error naming the ODE call that failed to create a handle.
[[noreturn]] void throw_ode_failure(const char* call);

// Returns `id`, or throws naming `call` if an ODE create function returned null.
template <typename Id>
Id ode_checked(Id id, const char* call) {
  if (id == nullptr) throw_ode_failure(call);
  return id;
}

}  // namespace picket::sim
