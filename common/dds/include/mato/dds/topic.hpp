#pragma once
// A topic is a name, a type and the QoS profile both ends use. TopicSpec ties the three
// together at compile time (see topics.hpp for mato's topics).
#include <string_view>

#include "mato/dds/messages.hpp"
#include "mato/dds/qos.hpp"

namespace mato::dds {

// Where a reader checks samples with validate().
//  * OnTake: every sample enters the reader's history; take_valid() drops the bad ones when
//    they are taken. With a keep-last history a bad sample that arrives after a good one has
//    already displaced it by then.
//  * OnArrival: validate() runs as a content filter before a sample enters the history (in
//    Cyclone's receive thread), so a bad sample never displaces a good one. The filtered ones
//    are counted in rejected_count() and logged at most once a second.
// For a reader that acts on the newest sample of a keep-last stream (commands, states, the
// latched statuses).
enum class Validation { OnTake, OnArrival };

// `validation`: what a Reader of the topic does unless it is told otherwise.
template <Message T> struct TopicSpec {
  using Type = T;
  std::string_view name;
  QosProfile qos;
  Validation validation = Validation::OnTake;
};

}  // namespace mato::dds
