#include "mato/dds/intruder_watch.hpp"

#include <array>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "announced.hpp"
#include "mato/core/error.hpp"
#include "mato/dds/origin.hpp"

namespace mato::dds {

namespace {

constexpr std::size_t kBatch = 64;
constexpr std::size_t kMaxPending = 1024;  // writers waiting for their participant's announcement

std::string base_name(const std::string& process) {
  return process.empty() ? process : std::filesystem::path(process).filename().string();
}

}  // namespace

std::string Intruder::describe() const {
  return fmt::format("{} is written by participant {} ({}), not by {}", topic,
                     participant.substr(0, 16) + "...", where, expected);
}

IntruderWatch::IntruderWatch(const Participant& participant, std::vector<ExpectedWriters> expected,
                             Callback on_intruder, Nanoseconds period)
    : self_(participant_guid(participant)), on_intruder_(std::move(on_intruder)), period_(period) {
  for (ExpectedWriters& e : expected)
    expected_[e.topic].insert(e.processes.begin(), e.processes.end());
  participants_ = Entity(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr));
  publications_ = Entity(
      dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr));
  ensure(participants_ && publications_,
         "DDS: cannot read the built-in topics to watch the writers of {} topic(s)",
         expected_.size());
  thread_ = std::thread([this] { run(); });
}

IntruderWatch::~IntruderWatch() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t IntruderWatch::count() const {
  std::lock_guard lock(mutex_);
  return count_;
}

std::optional<Intruder> IntruderWatch::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void IntruderWatch::run() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    lock.unlock();
    try {
      check();
    } catch (const std::exception& e) {  // never the end of the service
      spdlog::warn("DDS: watching the writers: {}", e.what());
    }
    lock.lock();
    wake_.wait_for(lock, std::chrono::nanoseconds(period_), [this] { return stop_; });
  }
}

void IntruderWatch::check() {
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  // Participants first, so that a writer announced in this round finds its participant.
  for (;;) {
    samples.fill(nullptr);
    const dds_return_t n =
        dds_take(participants_.handle(), samples.data(), infos.data(), kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      const std::string key = detail::guid_hex(p->key);
      if (infos[i].instance_state != DDS_IST_ALIVE) {
        announced_.erase(key);
      } else if (infos[i].valid_data && announced_.size() < kMaxReported) {
        announced_[key] = {base_name(detail::announced_property(p->qos, "__ProcessName")),
                           detail::announced_where(p->qos)};
      }
    }
    dds_return_loan(participants_.handle(), samples.data(), n);
  }
  std::vector<Pending> writers = std::move(pending_);
  pending_.clear();
  for (;;) {
    samples.fill(nullptr);
    const dds_return_t n =
        dds_take(publications_.handle(), samples.data(), infos.data(), kBatch, kBatch);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
      const auto* w = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      if (w->topic_name == nullptr || !expected_.contains(w->topic_name)) continue;
      writers.push_back({w->topic_name, detail::guid_hex(w->participant_key)});
    }
    dds_return_loan(publications_.handle(), samples.data(), n);
  }
  for (Pending& w : writers) {
    if (w.participant == self_) continue;
    auto who = announced_.find(w.participant);
    if (who == announced_.end()) {  // its announcement comes later (or never: dropped at the bound)
      if (pending_.size() < kMaxPending) pending_.push_back(std::move(w));
      continue;
    }
    if (expected_.at(w.topic).contains(who->second.process)) continue;
    std::string allowed;
    for (const std::string& name : expected_.at(w.topic))
      allowed += (allowed.empty() ? "" : " or ") + name;
    Intruder intruder{w.topic, w.participant, who->second.process, who->second.where, allowed};
    {
      std::lock_guard lock(mutex_);
      if (reported_.size() >= kMaxReported || !reported_.insert({w.participant, w.topic}).second)
        continue;
      ++count_;
      latest_ = intruder;
    }
    spdlog::warn("DDS: {}", intruder.describe());
    if (on_intruder_) on_intruder_(intruder);
  }
}

}  // namespace mato::dds
