#pragma once
// Typed writer. Each writer creates its own handle on the topic, so readers and writers can be
// created and destroyed in any order.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "mato/core/clock.hpp"
#include "mato/dds/entity.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/sample.hpp"
#include "mato/dds/status.hpp"
#include "mato/dds/topic.hpp"

namespace mato::dds {

class WriterBase {
 public:
  dds_entity_t handle() const { return writer_.handle(); }
  const std::string& topic_name() const { return topic_name_; }

  MatchedStatus matched() const;
  // Waits until at least `count` readers are matched; false on timeout.
  bool wait_for_readers(std::uint32_t count, Nanoseconds timeout) const;
  // Waits until every matched reliable reader acknowledged everything written; false on timeout.
  bool wait_for_acks(Nanoseconds timeout) const;
  // Whether write loans (zero-copy, shared memory) are available for this writer.
  bool loans_available() const;

 protected:
  WriterBase(const Participant& participant, const dds_topic_descriptor_t* descriptor,
             std::string_view topic_name, const QosProfile& qos, WriterEvents events);
  void write_raw(const void* sample) const;
  void dispose_raw(const void* sample) const;
  void unregister_raw(const void* sample) const;
  void* loan_raw() const;

 private:
  std::string topic_name_;
  std::unique_ptr<WriterEvents> events_;  // outlives writer_: listeners point at it
  Entity topic_;
  Entity writer_;
};

template <Message T> class WriterLoan;

template <Message T> class Writer : public WriterBase {
 public:
  Writer(const Participant& participant, const TopicSpec<T>& topic, WriterEvents events = {})
      : Writer(participant, topic, topic.qos, std::move(events)) {}
  Writer(const Participant& participant, const TopicSpec<T>& topic, const QosProfile& qos,
         WriterEvents events = {})
      : WriterBase(participant, descriptor_of<T>(), topic.name, qos, std::move(events)) {}

  void write(const T& sample) const { write_raw(&sample); }
  void write(const Sample<T>& sample) const { write_raw(&sample.get()); }

  // Stamps the header (wall clock, next sequence number of this writer), then writes.
  void publish(T& sample) {
    sample.header.stamp_ns = wall_ns();
    sample.header.seq = ++seq_;
    write(sample);
  }
  void publish(Sample<T>& sample) { publish(sample.get()); }

  // Disposes the instance whose key fields `key` holds (readers see it as gone).
  void dispose(const T& key) const { dispose_raw(&key); }
  // Unregisters the instance: the writer forgets it (a transient-local writer no longer keeps
  // its disposal for late joiners), and readers may free it. Dispose first to say it is gone.
  void unregister(const T& key) const { unregister_raw(&key); }

  // A sample in Cyclone's transport memory, written without a copy (needs loans_available()).
  WriterLoan<T> loan() const { return WriterLoan<T>(handle(), static_cast<T*>(loan_raw())); }

  std::uint64_t last_seq() const { return seq_; }

 private:
  std::uint64_t seq_ = 0;
};

// A loaned sample: fill it, then write() hands it back to Cyclone.
template <Message T> class WriterLoan {
 public:
  WriterLoan(dds_entity_t writer, T* sample) : writer_(writer), sample_(sample) {}
  ~WriterLoan() {
    if (sample_ != nullptr) {
      void* p = sample_;
      dds_return_loan(writer_, &p, 1);
    }
  }
  WriterLoan(WriterLoan&& other) noexcept
      : writer_(other.writer_), sample_(std::exchange(other.sample_, nullptr)) {}
  WriterLoan(const WriterLoan&) = delete;
  WriterLoan& operator=(const WriterLoan&) = delete;
  WriterLoan& operator=(WriterLoan&&) = delete;

  T& get() { return *sample_; }
  T* operator->() { return sample_; }
  void write() {
    ensure(sample_ != nullptr, "WriterLoan::write: the loan was already written");
    check(dds_write(writer_, std::exchange(sample_, nullptr)), "writing a loaned sample");
  }

 private:
  dds_entity_t writer_;
  T* sample_;
};

}  // namespace mato::dds
