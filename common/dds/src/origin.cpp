#include "mato/dds/origin.hpp"

#include <memory>

#include <fmt/format.h>

#include "announced.hpp"
#include "mato/core/error.hpp"

namespace mato::dds {

std::optional<std::string> writer_participant(const ReaderBase& reader,
                                              dds_instance_handle_t publication) {
  const std::unique_ptr<dds_builtintopic_endpoint_t, void (*)(dds_builtintopic_endpoint_t*)>
      endpoint(dds_get_matched_publication_data(reader.handle(), publication),
               &dds_builtintopic_free_endpoint);
  if (!endpoint) return std::nullopt;
  return detail::guid_hex(endpoint->participant_key);
}

std::string participant_guid(const Participant& participant) {
  dds_guid_t guid;
  const dds_return_t rc = dds_get_guid(participant.handle(), &guid);
  ensure(rc == DDS_RETCODE_OK, "DDS: cannot read the participant's GUID: {}", dds_strretcode(rc));
  return detail::guid_hex(guid);
}

}  // namespace mato::dds
