#include "mato/dds/reader.hpp"

#include <thread>

#include <spdlog/spdlog.h>

#include "listener.hpp"

namespace mato::dds {

ReaderBase::ReaderBase(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                       std::string_view topic_name, const QosProfile& qos, ReaderEvents events,
                       ArrivalFilter filter)
    : topic_name_(topic_name), events_(std::make_unique<ReaderEvents>(std::move(events))),
      arrival_(std::make_unique<ArrivalRejections>()) {
  arrival_->topic_name = topic_name_;
  const QosPtr dds_qos = make_qos(qos);
  // The topic keeps Cyclone's default QoS: a participant's handles on one topic must all agree
  // on it, while readers and writers on the topic may use different profiles.
  topic_ = check_entity(
      dds_create_topic(participant.handle(), descriptor, topic_name_.c_str(), nullptr, nullptr),
      fmt::format("creating topic {}", topic_name_));
  // This topic entity is the reader's own: its filter applies to this reader only, and is set
  // before the reader exists (Cyclone's filters are not thread-safe against deliveries).
  if (filter != nullptr)
    check(dds_set_topic_filter_and_arg(topic_.handle(), filter, arrival_.get()),
          fmt::format("setting the arrival filter of {}", topic_name_));
  const detail::ListenerPtr listener = detail::make_listener(events_.get());
  reader_ = check_entity(
      dds_create_reader(participant.handle(), topic_.handle(), dds_qos.get(), listener.get()),
      fmt::format("creating a reader on {} with QoS {}", topic_name_, qos.name));
  data_condition_ = check_entity(dds_create_readcondition(reader_.handle(), DDS_ANY_STATE),
                                 fmt::format("creating a read condition on {}", topic_name_));
  waitset_ = check_entity(dds_create_waitset(participant.handle()), "creating a waitset");
  check(dds_waitset_attach(waitset_.handle(), data_condition_.handle(), 0),
        fmt::format("attaching the reader of {} to a waitset", topic_name_));
}

std::size_t ReaderBase::take_raw(void** buffers, dds_sample_info_t* infos, std::size_t max) const {
  if (max == 0) return 0;
  const dds_return_t n =
      check(dds_take(reader_.handle(), buffers, infos, max, static_cast<uint32_t>(max)),
            fmt::format("taking samples of {}", topic_name_));
  return static_cast<std::size_t>(n);
}

void ReaderBase::return_loan(void** buffers, std::size_t count) const {
  check(dds_return_loan(reader_.handle(), buffers, static_cast<int32_t>(count)),
        fmt::format("returning loaned samples of {}", topic_name_));
}

void ReaderBase::ArrivalRejections::note(std::string_view error) {
  const std::uint64_t n = rejected.fetch_add(1, std::memory_order_relaxed) + 1;
  const Nanoseconds now = monotonic_ns();
  Nanoseconds last = last_log.load(std::memory_order_relaxed);
  if (now - last < 1'000'000'000 || !last_log.compare_exchange_strong(last, now)) return;
  spdlog::warn("{}: dropped a received sample on arrival ({} so far): {}", topic_name, n, error);
}

void ReaderBase::note_rejected(std::string_view error) {
  ++rejected_;
  spdlog::warn("{}: dropped a received sample: {}", topic_name_, error);
}

std::vector<dds_instance_handle_t> ReaderBase::matched_publications() const {
  std::vector<dds_instance_handle_t> handles(16);
  for (;;) {
    const dds_return_t n =
        check(dds_get_matched_publications(reader_.handle(), handles.data(), handles.size()),
              fmt::format("listing the writers matched by the reader of {}", topic_name_));
    if (static_cast<std::size_t>(n) <= handles.size()) {
      handles.resize(static_cast<std::size_t>(n));
      return handles;
    }
    handles.resize(static_cast<std::size_t>(n));  // more writers than room: again with enough
  }
}

MatchedStatus ReaderBase::matched() const {
  dds_subscription_matched_status_t status{};
  check(dds_get_subscription_matched_status(reader_.handle(), &status),
        fmt::format("reading the match status of the reader of {}", topic_name_));
  return {status.total_count, status.current_count, status.current_count_change};
}

bool ReaderBase::wait_for_writers(std::uint32_t count, Nanoseconds timeout) const {
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (matched().current_count < count) {
    if (monotonic_ns() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

bool ReaderBase::wait_for_data(Nanoseconds timeout) const {
  dds_attach_t triggered = 0;
  const dds_return_t n = check(dds_waitset_wait(waitset_.handle(), &triggered, 1, timeout),
                               fmt::format("waiting for samples of {}", topic_name_));
  return n > 0;
}

SampleMeta meta_of(const dds_sample_info_t& info) {
  return {info.source_timestamp, info.instance_handle, info.publication_handle,
          info.instance_state == DDS_IST_ALIVE};
}

}  // namespace mato::dds
