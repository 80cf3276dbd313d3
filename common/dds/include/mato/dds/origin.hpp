#pragma once
// Where a received sample came from: the DDS participant of the writer that published it.
// Its GUID is assigned by discovery (with DDS Security: bound to the participant's certificate),
// so, unlike a name in the sample's data, a sender cannot pick it to pose as another one.
#include <optional>
#include <string>

#include "mato/dds/participant.hpp"
#include "mato/dds/reader.hpp"

namespace mato::dds {

// The participant GUID of the writer `publication` (SampleMeta::publication) matched with
// `reader`, as 32 hex digits; nullopt when the writer is no longer matched (it left).
std::optional<std::string> writer_participant(const ReaderBase& reader,
                                              dds_instance_handle_t publication);

// `participant`'s own GUID in the same form: what writer_participant() gives for its writers.
std::string participant_guid(const Participant& participant);

}  // namespace mato::dds
