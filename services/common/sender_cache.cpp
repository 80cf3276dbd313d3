#include "sender_cache.hpp"

#include "mato/dds/origin.hpp"

namespace mato::planning {

std::string short_guid(const std::string& participant) {
  return participant.empty() ? "(a writer that has left)" : participant.substr(0, 16) + "...";
}

std::string SenderCache::participant(const dds::ReaderBase& reader,
                                     dds_instance_handle_t publication) {
  if (auto it = known_.find(publication); it != known_.end()) return it->second;
  const std::optional<std::string> guid = dds::writer_participant(reader, publication);
  if (!guid) return "";
  if (known_.size() >= kCapacity) known_.clear();
  known_.emplace(publication, *guid);
  return *guid;
}

}  // namespace mato::planning
