#pragma once
// A topic is a name, a type and the QoS profile both ends use. TopicSpec ties the three
// together at compile time (see topics.hpp for mato's topics).
#include <string_view>

#include "mato/dds/messages.hpp"
#include "mato/dds/qos.hpp"

namespace mato::dds {

template <Message T>
struct TopicSpec {
  using Type = T;
  std::string_view name;
  QosProfile qos;
};

}  // namespace mato::dds
