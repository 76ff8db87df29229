// one owning C++ object per DDS entity handle: move-only, deleted on destruction
#pragma once

#include <dds/dds.h>

#include <utility>

namespace picket::wire {

// owns one dds_entity_t; deleting a parent deletes its children (Cyclone's entity tree)
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  // The raw handle, for C calls; stays owned by this object.
  dds_entity_t handle() const { return handle_; }
  // Deletes the entity now (never throws; a failure here can only mean it is already gone).
  void reset() noexcept {
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }
  explicit operator bool() const { return handle_ > 0; }

 protected:
  dds_entity_t handle_{0};
};

}  // namespace picket::wire
