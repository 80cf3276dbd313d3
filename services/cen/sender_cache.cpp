#include "sender_cache.hpp"

#include "mato/dds/origin.hpp"

namespace mato::cen_service {

std::string SenderCache::participant(const dds::ReaderBase& reader, dds_instance_handle_t publication) {
  if (auto it = known_.find(publication); it != known_.end()) return it->second;
  const std::optional<std::string> guid = dds::writer_participant(reader, publication);
  if (!guid) return "";
  if (known_.size() >= kCapacity) known_.clear();
  known_.emplace(publication, *guid);
  return *guid;
}

}  // namespace mato::cen_service
