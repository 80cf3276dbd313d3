#include "unverified_participants.hpp"

#include <array>
#include <cstring>

#include <spdlog/spdlog.h>

#include "announced.hpp"

namespace mato::dds::detail {

namespace {

constexpr std::size_t kBatch = 64;
// An attacker may announce any number of participants: remember this many, then stop adding.
constexpr std::size_t kMaxTracked = 1024;

std::string key_text(const dds_guid_t& guid) {
  std::string text;
  for (std::size_t i = 0; i < sizeof guid.v; ++i) {
    text += fmt::format("{:02x}", guid.v[i]);
    if (i % 4 == 3 && i + 1 < sizeof guid.v) text += ':';
  }
  return text;
}

}  // namespace

UnverifiedParticipants::UnverifiedParticipants(dds_entity_t participant, std::string identity,
                                               Nanoseconds grace)
    : identity_(std::move(identity)), grace_(grace) {
  dds_guid_t guid{};
  if (dds_get_guid(participant, &guid) == DDS_RETCODE_OK) self_ = key_text(guid);
  participants_ =
      Entity(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr));
  publications_ =
      Entity(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr));
  subscriptions_ =
      Entity(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr));
  if (!participants_ || !publications_ || !subscriptions_) {
    spdlog::warn(
        "DDS security: cannot watch the domain's participants; unauthenticated ones are not logged");
    return;
  }
  thread_ = std::thread([this] { run(); });
}

UnverifiedParticipants::~UnverifiedParticipants() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::size_t UnverifiedParticipants::logged() const {
  std::lock_guard lock(mutex_);
  return logged_.size();
}

void UnverifiedParticipants::run() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    lock.unlock();
    check(monotonic_ns());
    lock.lock();
    wake_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; });
  }
}

void UnverifiedParticipants::check(Nanoseconds now) {
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  // Endpoints first: a participant whose endpoint arrives in this round is not logged.
  for (const Entity* endpoints : {&publications_, &subscriptions_}) {
    for (;;) {
      samples.fill(nullptr);
      const dds_return_t n =
          dds_take(endpoints->handle(), samples.data(), infos.data(), kBatch, kBatch);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i)
        if (infos[i].valid_data)
          with_endpoints_.insert(key_text(
              static_cast<const dds_builtintopic_endpoint_t*>(samples[i])->participant_key));
      dds_return_loan(endpoints->handle(), samples.data(), n);
    }
  }
  std::map<std::string, std::string> announced;  // alive participants: key -> where
  samples.fill(nullptr);
  const dds_return_t n =
      dds_read_mask(participants_.handle(), samples.data(), infos.data(), kBatch, kBatch,
                    DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
    const std::string key = key_text(p->key);
    if (key != self_) announced.emplace(key, announced_where(p->qos));
  }
  if (n > 0) dds_return_loan(participants_.handle(), samples.data(), n);

  std::lock_guard lock(mutex_);
  for (const auto& [key, place] : announced) {
    if (with_endpoints_.count(key) != 0 || logged_.count(key) != 0) continue;
    auto [it, added] = first_seen_.try_emplace(key, now);
    if (added && first_seen_.size() > kMaxTracked) {
      first_seen_.erase(it);
      continue;
    }
    if (now - it->second < grace_) continue;
    logged_.insert(key);
    spdlog::warn(
        "DDS security ({}): participant {} ({}) announced itself {:.0f} s ago, and no reader or "
        "writer of it was accepted: it has no identity signed by this CA, or no permission; "
        "nothing it sends is taken",
        identity_, key, place, static_cast<double>(now - it->second) / 1e9);
  }
  // Forget participants that left (they may come back under the same key only as new ones).
  for (auto it = first_seen_.begin(); it != first_seen_.end();)
    it = announced.count(it->first) == 0 ? first_seen_.erase(it) : std::next(it);
}

}  // namespace mato::dds::detail
