#pragma once
// Ownership of one Cyclone entity handle: deleted exactly once, when the owner goes.
// Deleting an entity deletes its children too (a participant takes its readers with it),
// so a child may already be gone when its owner is destroyed; that is not an error.
#include <string_view>
#include <utility>

#include <dds/dds.h>

namespace mato::dds {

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

  dds_entity_t handle() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

// Throws mato::Error "<what>: <Cyclone's reason>" when a Cyclone call returned an error.
dds_return_t check(dds_return_t result, std::string_view what);
// As check, for calls that return a new entity.
Entity check_entity(dds_entity_t result, std::string_view what);

}  // namespace mato::dds
