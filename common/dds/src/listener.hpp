#pragma once
// Cyclone listeners that forward status events to the std::function handlers of
// WriterEvents / ReaderEvents. The events object must outlive the entity.
#include <memory>

#include <dds/dds.h>

#include "mato/dds/status.hpp"

namespace mato::dds::detail {

struct ListenerDeleter {
  void operator()(dds_listener_t* listener) const { dds_delete_listener(listener); }
};
using ListenerPtr = std::unique_ptr<dds_listener_t, ListenerDeleter>;

// nullptr when no handler is set (no listener installed at all).
ListenerPtr make_listener(WriterEvents* events);
ListenerPtr make_listener(ReaderEvents* events);

}  // namespace mato::dds::detail
