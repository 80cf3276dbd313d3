#include "mato/dds/participant.hpp"

#include <array>
#include <memory>
#include <thread>

#include "mato/core/error.hpp"
#include "unverified_participants.hpp"

namespace mato::dds {

Participant::Participant(const DomainConfig& config) : domain_id_(config.domain_id) {
  ensure(config.domain_id <= kMaxDomainId, "DDS domain id {} is outside 0..{}", config.domain_id,
         kMaxDomainId);
  if (!config.cyclone_config.empty()) {
    const dds_entity_t domain = dds_create_domain(config.domain_id, config.cyclone_config.c_str());
    if (domain == DDS_RETCODE_PRECONDITION_NOT_MET)
      fail(
          "DDS domain {} already exists in this process; an explicit Cyclone configuration "
          "needs the first participant of its domain",
          config.domain_id);
    domain_ = check_entity(domain, fmt::format("creating DDS domain {} with configuration '{}'",
                                               config.domain_id, config.cyclone_config));
  }
  if (config.security) {
    const std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> qos(dds_create_qos(),
                                                                    &dds_delete_qos);
    add_security_properties(qos.get(), *config.security);
    const SecurityConfig& s = *config.security;
    participant_ = check_entity(
        dds_create_participant(config.domain_id, qos.get(), nullptr),
        fmt::format("creating a secured participant on DDS domain {} as identity '{}' "
                    "(certificate '{}', CA '{}', permissions '{}'; Cyclone's log above says which "
                    "one it refused)",
                    config.domain_id, s.identity, s.certificate.string(), s.identity_ca.string(),
                    s.permissions.string()));
  } else {
    participant_ = check_entity(dds_create_participant(config.domain_id, nullptr, nullptr),
                                fmt::format("creating a participant on DDS domain {} (check "
                                            "CYCLONEDDS_URI and the Cyclone XML profile)",
                                            config.domain_id));
  }
  participant_reader_ = check_entity(
      dds_create_reader(participant_.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
      "creating the participant discovery reader");
  if (config.security)
    unverified_ = std::make_unique<detail::UnverifiedParticipants>(
        participant_.handle(), config.security->identity, 5'000'000'000);
}

Participant::~Participant() = default;
Participant::Participant(Participant&&) noexcept = default;
Participant& Participant::operator=(Participant&&) noexcept = default;

std::size_t Participant::discovered_participants() const {
  constexpr std::size_t kMax = 256;
  std::array<void*, kMax> samples{};
  std::array<dds_sample_info_t, kMax> infos{};
  // read (not take) keeps the instances; count each alive instance once.
  const dds_return_t n =
      check(dds_read_mask(participant_reader_.handle(), samples.data(), infos.data(), kMax, kMax,
                          DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE),
            "reading discovered participants");
  std::size_t alive = 0;
  for (dds_return_t i = 0; i < n; ++i) {
    bool seen = false;
    for (dds_return_t j = 0; j < i && !seen; ++j)
      seen = infos[j].instance_handle == infos[i].instance_handle;
    if (!seen) ++alive;
  }
  if (n > 0) dds_return_loan(participant_reader_.handle(), samples.data(), n);
  return alive;
}

bool Participant::wait_for_participants(std::size_t count, Nanoseconds timeout) const {
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (discovered_participants() < count) {
    if (monotonic_ns() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace mato::dds
