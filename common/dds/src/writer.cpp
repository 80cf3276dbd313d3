#include "mato/dds/writer.hpp"

#include <thread>

#include <dds/ddsc/dds_loan_api.h>

#include "listener.hpp"

namespace mato::dds {

WriterBase::WriterBase(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                       std::string_view topic_name, const QosProfile& qos, WriterEvents events)
    : topic_name_(topic_name), events_(std::make_unique<WriterEvents>(std::move(events))) {
  const QosPtr dds_qos = make_qos(qos);
  // The topic keeps Cyclone's default QoS: a participant's handles on one topic must all agree
  // on it, while readers and writers on the topic may use different profiles.
  topic_ = check_entity(
      dds_create_topic(participant.handle(), descriptor, topic_name_.c_str(), nullptr, nullptr),
      fmt::format("creating topic {}", topic_name_));
  const detail::ListenerPtr listener = detail::make_listener(events_.get());
  writer_ = check_entity(
      dds_create_writer(participant.handle(), topic_.handle(), dds_qos.get(), listener.get()),
      fmt::format("creating a writer on {} with QoS {}", topic_name_, qos.name));
}

void WriterBase::write_raw(const void* sample) const {
  check(dds_write(writer_.handle(), sample), fmt::format("writing to {}", topic_name_));
}

void WriterBase::dispose_raw(const void* sample) const {
  check(dds_dispose(writer_.handle(), sample),
        fmt::format("disposing an instance of {}", topic_name_));
}

void WriterBase::unregister_raw(const void* sample) const {
  check(dds_unregister_instance(writer_.handle(), sample),
        fmt::format("unregistering an instance of {}", topic_name_));
}

void* WriterBase::loan_raw() const {
  ensure(loans_available(),
         "{}: write loans need Cyclone's shared-memory transport, which this "
         "build or configuration does not have",
         topic_name_);
  void* sample = nullptr;
  check(dds_loan_sample(writer_.handle(), &sample),
        fmt::format("loaning a sample of {}", topic_name_));
  return sample;
}

bool WriterBase::loans_available() const { return dds_is_loan_available(writer_.handle()); }

MatchedStatus WriterBase::matched() const {
  dds_publication_matched_status_t status{};
  check(dds_get_publication_matched_status(writer_.handle(), &status),
        fmt::format("reading the match status of the writer of {}", topic_name_));
  return {status.total_count, status.current_count, status.current_count_change};
}

bool WriterBase::wait_for_readers(std::uint32_t count, Nanoseconds timeout) const {
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (matched().current_count < count) {
    if (monotonic_ns() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

bool WriterBase::wait_for_acks(Nanoseconds timeout) const {
  const dds_return_t result = dds_wait_for_acks(writer_.handle(), timeout);
  if (result == DDS_RETCODE_TIMEOUT) return false;
  check(result, fmt::format("waiting for acknowledgements on {}", topic_name_));
  return true;
}

}  // namespace mato::dds
