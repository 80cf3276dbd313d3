#include "plan_id.hpp"

#include <unistd.h>

#include <random>

namespace mato::cli {

std::uint64_t fresh_plan_id() {
  std::random_device device;
  std::uint64_t id = 0;
  while (id == 0)
    id = (static_cast<std::uint64_t>(device()) << 32) ^ device() ^
         static_cast<std::uint64_t>(getpid());
  return id;
}

}  // namespace mato::cli
