#pragma once
// The DDS participant behind each matched writer (dds::writer_participant, its GUID assigned by
// discovery), remembered per writer: a writer's last samples can be taken just after it left,
// when Cyclone no longer knows its participant. Bounded; not thread-safe (one per thread).
#include <map>
#include <string>

#include "mato/dds/reader.hpp"

namespace mato::cen_service {

class SenderCache {
 public:
  static constexpr std::size_t kCapacity = 4096;  // writers remembered before the cache starts over

  // The participant GUID of the writer `publication`; "" when unknown (it left unseen).
  std::string participant(const dds::ReaderBase& reader, dds_instance_handle_t publication);

 private:
  std::map<dds_instance_handle_t, std::string> known_;
};

}  // namespace mato::cen_service
