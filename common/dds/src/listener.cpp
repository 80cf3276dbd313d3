#include "listener.hpp"

#include <exception>

#include <spdlog/spdlog.h>

namespace mato::dds {

std::string_view qos_policy_name(std::uint32_t policy_id) {
  switch (policy_id) {
    case DDS_USERDATA_QOS_POLICY_ID: return "user_data";
    case DDS_DURABILITY_QOS_POLICY_ID: return "durability";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "presentation";
    case DDS_DEADLINE_QOS_POLICY_ID: return "deadline";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "latency_budget";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case DDS_OWNERSHIPSTRENGTH_QOS_POLICY_ID: return "ownership_strength";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case DDS_TIMEBASEDFILTER_QOS_POLICY_ID: return "time_based_filter";
    case DDS_PARTITION_QOS_POLICY_ID: return "partition";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "reliability";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "destination_order";
    case DDS_HISTORY_QOS_POLICY_ID: return "history";
    case DDS_RESOURCELIMITS_QOS_POLICY_ID: return "resource_limits";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "type_consistency";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "data_representation";
    default: return "other";
  }
}

namespace detail {
namespace {

// A handler that throws must not unwind into Cyclone's C code.
template <typename Handler, typename Status>
void deliver(const Handler& handler, const Status& status, const char* what) {
  try {
    handler(status);
  } catch (const std::exception& e) {
    spdlog::error("DDS {} handler failed: {}", what, e.what());
  } catch (...) {
    spdlog::error("DDS {} handler failed", what);
  }
}

template <typename S> MatchedStatus matched(const S& s) {
  return {s.total_count, s.current_count, s.current_count_change};
}
template <typename S> CountStatus counted(const S& s) {
  return {s.total_count, s.total_count_change};
}
template <typename S> IncompatibleQosStatus incompatible(const S& s) {
  return {s.total_count, s.total_count_change, qos_policy_name(s.last_policy_id)};
}

WriterEvents& writer_events(void* arg) { return *static_cast<WriterEvents*>(arg); }
ReaderEvents& reader_events(void* arg) { return *static_cast<ReaderEvents*>(arg); }

}  // namespace

ListenerPtr make_listener(WriterEvents* events) {
  if (!events->on_matched && !events->on_deadline_missed && !events->on_incompatible_qos &&
      !events->on_liveliness_lost)
    return nullptr;
  ListenerPtr listener(dds_create_listener(events));
  if (events->on_matched)
    dds_lset_publication_matched(
        listener.get(), [](dds_entity_t, const dds_publication_matched_status_t s, void* arg) {
          deliver(writer_events(arg).on_matched, matched(s), "publication matched");
        });
  if (events->on_deadline_missed)
    dds_lset_offered_deadline_missed(
        listener.get(), [](dds_entity_t, const dds_offered_deadline_missed_status_t s, void* arg) {
          deliver(writer_events(arg).on_deadline_missed, counted(s), "offered deadline missed");
        });
  if (events->on_incompatible_qos)
    dds_lset_offered_incompatible_qos(
        listener.get(), [](dds_entity_t, const dds_offered_incompatible_qos_status_t s, void* arg) {
          deliver(writer_events(arg).on_incompatible_qos, incompatible(s),
                  "offered incompatible QoS");
        });
  if (events->on_liveliness_lost)
    dds_lset_liveliness_lost(
        listener.get(), [](dds_entity_t, const dds_liveliness_lost_status_t s, void* arg) {
          deliver(writer_events(arg).on_liveliness_lost, counted(s), "liveliness lost");
        });
  return listener;
}

ListenerPtr make_listener(ReaderEvents* events) {
  if (!events->on_matched && !events->on_deadline_missed && !events->on_incompatible_qos &&
      !events->on_liveliness_changed && !events->on_sample_lost && !events->on_sample_rejected)
    return nullptr;
  ListenerPtr listener(dds_create_listener(events));
  if (events->on_matched)
    dds_lset_subscription_matched(
        listener.get(), [](dds_entity_t, const dds_subscription_matched_status_t s, void* arg) {
          deliver(reader_events(arg).on_matched, matched(s), "subscription matched");
        });
  if (events->on_deadline_missed)
    dds_lset_requested_deadline_missed(
        listener.get(),
        [](dds_entity_t, const dds_requested_deadline_missed_status_t s, void* arg) {
          deliver(reader_events(arg).on_deadline_missed, counted(s), "requested deadline missed");
        });
  if (events->on_incompatible_qos)
    dds_lset_requested_incompatible_qos(
        listener.get(),
        [](dds_entity_t, const dds_requested_incompatible_qos_status_t s, void* arg) {
          deliver(reader_events(arg).on_incompatible_qos, incompatible(s),
                  "requested incompatible QoS");
        });
  if (events->on_liveliness_changed)
    dds_lset_liveliness_changed(
        listener.get(), [](dds_entity_t, const dds_liveliness_changed_status_t s, void* arg) {
          deliver(reader_events(arg).on_liveliness_changed,
                  LivelinessChangedStatus{s.alive_count, s.not_alive_count, s.alive_count_change,
                                          s.not_alive_count_change},
                  "liveliness changed");
        });
  if (events->on_sample_lost)
    dds_lset_sample_lost(listener.get(),
                         [](dds_entity_t, const dds_sample_lost_status_t s, void* arg) {
                           deliver(reader_events(arg).on_sample_lost, counted(s), "sample lost");
                         });
  if (events->on_sample_rejected)
    dds_lset_sample_rejected(
        listener.get(), [](dds_entity_t, const dds_sample_rejected_status_t s, void* arg) {
          deliver(reader_events(arg).on_sample_rejected, counted(s), "sample rejected");
        });
  return listener;
}

}  // namespace detail
}  // namespace mato::dds
