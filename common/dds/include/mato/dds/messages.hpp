#pragma once
// The generated C types of idl/ and the facts the typed wrappers need about each:
// its topic descriptor (layout, keys, how to free) and a short name for messages.
#include <concepts>
#include <string_view>

#include "mato/msg/consensus.h"
#include "mato/msg/estop.h"
#include "mato/msg/execution.h"
#include "mato/msg/fleet.h"
#include "mato/msg/plan.h"
#include "mato/msg/robot.h"
#include "mato/msg/sim.h"
#include "mato/msg/status.h"
#include "mato/msg/trajectory.h"

namespace mato::dds {

template <typename T> struct MessageTraits;  // specialised for every topic type below

#define MATO_DDS_MESSAGE(Type)                                                            \
  template <> struct MessageTraits<mato_msg_##Type> {                                     \
    static const dds_topic_descriptor_t* descriptor() { return &mato_msg_##Type##_desc; } \
    static constexpr std::string_view name = #Type;                                       \
  };
MATO_DDS_MESSAGE(RobotState)
MATO_DDS_MESSAGE(JointCommand)
MATO_DDS_MESSAGE(EStop)
MATO_DDS_MESSAGE(ArmRequest)
MATO_DDS_MESSAGE(PlanRequest)
MATO_DDS_MESSAGE(PlanStatus)
MATO_DDS_MESSAGE(Trajectory)
MATO_DDS_MESSAGE(CentroidalReference)
MATO_DDS_MESSAGE(WholeBodyReference)
MATO_DDS_MESSAGE(ControllerStatus)
MATO_DDS_MESSAGE(GatewayStatus)
MATO_DDS_MESSAGE(ExecutionRequest)
MATO_DDS_MESSAGE(PlanCancel)
MATO_DDS_MESSAGE(WorkerStatus)
MATO_DDS_MESSAGE(PlannerStatus)
MATO_DDS_MESSAGE(PlanClaim)
MATO_DDS_MESSAGE(SimControl)
MATO_DDS_MESSAGE(SimStatus)
#undef MATO_DDS_MESSAGE

// A generated C struct that is the type of a topic.
template <typename T>
concept Message = requires {
  { MessageTraits<T>::descriptor() } -> std::same_as<const dds_topic_descriptor_t*>;
};

template <Message T> const dds_topic_descriptor_t* descriptor_of() {
  return MessageTraits<T>::descriptor();
}
template <Message T> constexpr std::string_view name_of() { return MessageTraits<T>::name; }

}  // namespace mato::dds
