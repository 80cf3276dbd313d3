#pragma once
// Typed reader. take() copies samples out into owned Sample<T>s; take_loaned() gives
// zero-copy views into the reader's cache that are returned when the LoanedSamples goes.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mato/core/clock.hpp"
#include "mato/dds/entity.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/sample.hpp"
#include "mato/dds/status.hpp"
#include "mato/dds/topic.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

// What DDS says about a received sample.
struct SampleMeta {
  Nanoseconds source_timestamp = 0;  // when the writer wrote it (wall clock)
  dds_instance_handle_t instance = 0;
  dds_instance_handle_t publication = 0;  // the writer
  bool instance_alive = true;  // false once the writer disposed or unregistered the instance
};

template <Message T> struct Received {
  Sample<T> data;
  SampleMeta meta;
};

class ReaderBase {
 public:
  dds_entity_t handle() const { return reader_.handle(); }
  const std::string& topic_name() const { return topic_name_; }

  MatchedStatus matched() const;
  // The instance handles of the writers matched now (SampleMeta::publication of their samples).
  std::vector<dds_instance_handle_t> matched_publications() const;
  // Waits until at least `count` writers are matched; false on timeout.
  bool wait_for_writers(std::uint32_t count, Nanoseconds timeout) const;
  // Waits until a sample is available to take; false on timeout.
  bool wait_for_data(Nanoseconds timeout) const;

  // Samples dropped because validate() found them wrong: by take_valid, and on arrival.
  std::uint64_t rejected_count() const {
    return rejected_ + arrival_->rejected.load(std::memory_order_relaxed);
  }

 protected:
  // Shared with the content filter of Validation::OnArrival (on the heap: its address is the
  // filter's argument and must not move with the reader).
  struct ArrivalRejections {
    std::string topic_name;
    std::atomic<std::uint64_t> rejected{0};
    std::atomic<Nanoseconds> last_log{0};
    void note(std::string_view error);
  };
  using ArrivalFilter = bool (*)(const void* sample, void* arrival);

  // `filter` null: no content filter (Validation::OnTake).
  ReaderBase(const Participant& participant, const dds_topic_descriptor_t* descriptor,
             std::string_view topic_name, const QosProfile& qos, ReaderEvents events,
             ArrivalFilter filter = nullptr);
  // dds_take into `buffers` (null entries: loans); returns the count.
  std::size_t take_raw(void** buffers, dds_sample_info_t* infos, std::size_t max) const;
  void return_loan(void** buffers, std::size_t count) const;
  void note_rejected(std::string_view error);

 private:
  std::string topic_name_;
  std::unique_ptr<ReaderEvents> events_;        // outlives reader_: listeners point at it
  std::unique_ptr<ArrivalRejections> arrival_;  // outlives reader_: its filter points at it
  Entity topic_;
  Entity reader_;
  Entity data_condition_;  // read condition: any sample present
  Entity waitset_;         // private, for wait_for_data
  std::uint64_t rejected_ = 0;
};

SampleMeta meta_of(const dds_sample_info_t& info);

template <Message T> class LoanedSamples;

template <Message T> class Reader : public ReaderBase {
 public:
  // Validation as the topic says (TopicSpec::validation).
  Reader(const Participant& participant, const TopicSpec<T>& topic, ReaderEvents events = {})
      : Reader(participant, topic, topic.qos, std::move(events)) {}
  Reader(const Participant& participant, const TopicSpec<T>& topic, const QosProfile& qos,
         ReaderEvents events = {})
      : Reader(participant, topic, qos, topic.validation, std::move(events)) {}
  Reader(const Participant& participant, const TopicSpec<T>& topic, Validation validation,
         ReaderEvents events = {})
      : Reader(participant, topic, topic.qos, validation, std::move(events)) {}
  Reader(const Participant& participant, const TopicSpec<T>& topic, const QosProfile& qos,
         Validation validation, ReaderEvents events = {})
      : ReaderBase(participant, descriptor_of<T>(), topic.name, qos, std::move(events),
                   validation == Validation::OnArrival ? &accept_on_arrival : nullptr) {}

  // Takes up to `max` samples with data (instance state changes without data are consumed and
  // not returned), oldest first.
  std::vector<Received<T>> take(std::size_t max = 16) {
    std::vector<Sample<T>> samples(max);
    std::vector<void*> buffers(max);
    for (std::size_t i = 0; i < max; ++i) buffers[i] = &samples[i].get();
    std::vector<dds_sample_info_t> infos(max);
    const std::size_t n = take_raw(buffers.data(), infos.data(), max);
    std::vector<Received<T>> result;
    result.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (infos[i].valid_data) result.push_back({std::move(samples[i]), meta_of(infos[i])});
    return result;
  }

  // As take(), and drops every sample that validate() rejects, logging the reason once per
  // sample (so a service never acts on, or crashes on, a NaN from the wire).
  std::vector<Received<T>> take_valid(std::size_t max = 16) {
    std::vector<Received<T>> samples = take(max);
    std::erase_if(samples, [this](const Received<T>& r) {
      const std::optional<std::string> error = validate(r.data.get());
      if (error) note_rejected(*error);
      return error.has_value();
    });
    return samples;
  }

  LoanedSamples<T> take_loaned(std::size_t max = 16) { return LoanedSamples<T>(*this, max); }

 private:
  friend class LoanedSamples<T>;

  // The content filter of Validation::OnArrival: never throws into Cyclone.
  static bool accept_on_arrival(const void* sample, void* arrival) {
    try {
      const std::optional<std::string> error = validate(*static_cast<const T*>(sample));
      if (!error) return true;
      static_cast<ArrivalRejections*>(arrival)->note(*error);
    } catch (...) {
      static_cast<ArrivalRejections*>(arrival)->note("validation failed with an exception");
    }
    return false;
  }
};

// Samples lent by the reader's cache: no copy. Every entry is returned to Cyclone when this
// object is destroyed; references to the data must not outlive it.
template <Message T> class LoanedSamples {
 public:
  LoanedSamples(Reader<T>& reader, std::size_t max)
      : reader_(&reader), buffers_(max, nullptr), infos_(max) {
    count_ = reader.take_raw(buffers_.data(), infos_.data(), max);
  }
  ~LoanedSamples() {
    if (reader_ != nullptr && count_ > 0) reader_->return_loan(buffers_.data(), count_);
  }
  LoanedSamples(LoanedSamples&& other) noexcept
      : reader_(std::exchange(other.reader_, nullptr)), buffers_(std::move(other.buffers_)),
        infos_(std::move(other.infos_)), count_(std::exchange(other.count_, 0)) {}
  LoanedSamples(const LoanedSamples&) = delete;
  LoanedSamples& operator=(const LoanedSamples&) = delete;
  LoanedSamples& operator=(LoanedSamples&&) = delete;

  // Entries, including ones without data (see has_data).
  std::size_t size() const { return count_; }
  bool has_data(std::size_t i) const { return infos_.at(i).valid_data; }
  const T& operator[](std::size_t i) const {
    ensure(i < count_ && infos_[i].valid_data, "LoanedSamples[{}]: no data there", i);
    return *static_cast<const T*>(buffers_[i]);
  }
  SampleMeta meta(std::size_t i) const { return meta_of(infos_.at(i)); }

 private:
  Reader<T>* reader_;
  std::vector<void*> buffers_;
  std::vector<dds_sample_info_t> infos_;
  std::size_t count_ = 0;
};

}  // namespace mato::dds
