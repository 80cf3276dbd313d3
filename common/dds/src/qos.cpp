#include "mato/dds/qos.hpp"

#include <array>
#include <string>

#include "mato/core/error.hpp"

namespace mato::dds {

QosProfile QosProfile::with_deadline(Nanoseconds period) const {
  ensure(period >= 0, "QoS profile {}: deadline {} ns is negative", name, period);
  QosProfile copy = *this;
  copy.deadline = period;
  return copy;
}

QosProfile QosProfile::with_liveliness_lease(Nanoseconds lease) const {
  ensure(lease >= 0, "QoS profile {}: liveliness lease {} ns is negative", name, lease);
  QosProfile copy = *this;
  copy.liveliness_lease = lease;
  return copy;
}

QosProfile QosProfile::with_history_depth(int depth) const {
  ensure(depth >= 0, "QoS profile {}: history depth {} is negative", name, depth);
  QosProfile copy = *this;
  copy.history_depth = depth;
  return copy;
}

namespace {
constexpr std::array kProfiles{profiles::sensor_data, profiles::command, profiles::latched};
}

std::span<const QosProfile> all_profiles() { return kProfiles; }

const QosProfile& qos_profile(std::string_view name) {
  std::string known;
  for (const QosProfile& profile : kProfiles) {
    if (profile.name == name) return profile;
    known += known.empty() ? "" : ", ";
    known += profile.name;
  }
  fail("unknown QoS profile '{}' (known: {})", name, known);
}

QosPtr make_qos(const QosProfile& profile) {
  QosPtr qos(dds_create_qos());
  ensure(qos != nullptr, "QoS profile {}: out of memory", profile.name);
  dds_qset_reliability(qos.get(),
                       profile.reliability == Reliability::Reliable ? DDS_RELIABILITY_RELIABLE
                                                                    : DDS_RELIABILITY_BEST_EFFORT,
                       profile.max_blocking);
  dds_qset_durability(qos.get(), profile.durability == Durability::TransientLocal
                                     ? DDS_DURABILITY_TRANSIENT_LOCAL
                                     : DDS_DURABILITY_VOLATILE);
  if (profile.history_depth == 0) dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
  else dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, profile.history_depth);
  dds_qset_deadline(qos.get(), profile.deadline > 0 ? profile.deadline : DDS_INFINITY);
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC,
                      profile.liveliness_lease > 0 ? profile.liveliness_lease : DDS_INFINITY);
  return qos;
}

}  // namespace mato::dds
