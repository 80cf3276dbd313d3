#pragma once
// The DDS participant behind each matched writer (dds::writer_participant, its GUID assigned by
// discovery), remembered per writer: a writer's last samples can be taken just after it left,
// when Cyclone no longer knows its participant. Bounded; not thread-safe (one per thread).
// Shared by mato-cen and mato-wbd (mato_planning_service): both bind names to senders.
#include <map>
#include <optional>
#include <string>

#include "mato/dds/reader.hpp"

namespace mato::planning {

// A participant GUID shortened for a log line ("0110a3f2c4d5e6f7..."), or "(a writer that has
// left)".
std::string short_guid(const std::string& participant);

class SenderCache {
 public:
  static constexpr std::size_t kCapacity = 4096;  // writers remembered before the cache starts over

  // The participant GUID of the writer `publication`; "" when unknown (it left unseen).
  std::string participant(const dds::ReaderBase& reader, dds_instance_handle_t publication);

 private:
  std::map<dds_instance_handle_t, std::string> known_;
};

}  // namespace mato::planning
