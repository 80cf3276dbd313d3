#include "mato/dds/entity.hpp"

#include "mato/core/error.hpp"

namespace mato::dds {

dds_return_t check(dds_return_t result, std::string_view what) {
  if (result < 0) fail("{}: {}", what, dds_strretcode(result));
  return result;
}

Entity check_entity(dds_entity_t result, std::string_view what) {
  if (result < 0) fail("{}: {}", what, dds_strretcode(result));
  return Entity(result);
}

}  // namespace mato::dds
