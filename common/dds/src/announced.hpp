#pragma once
// GUIDs as text, and what a remote participant's announcement (its DCPSParticipant QoS) says about
// where it runs: the `__NetworkAddresses`, `__ProcessName`, `__Pid` and `__Hostname` properties
// Cyclone adds.
#include <string>

#include <dds/dds.h>

namespace mato::dds::detail {

// A GUID as 32 hex digits (dds/origin.hpp's form).
std::string guid_hex(const dds_guid_t& guid);
// One property's value, "" when not announced.
std::string announced_property(const dds_qos_t* qos, const char* name);
// "NetworkAddresses=udp/127.0.0.1:7412@1, ProcessName=..., Pid=..., Hostname=..." (what is there).
std::string announced_where(const dds_qos_t* qos);

}  // namespace mato::dds::detail
