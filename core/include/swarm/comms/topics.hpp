// The swarm's topics: name, IDL type, core type and QoS class of each.
#pragma once

#include <tuple>
#include <type_traits>

#include <swarm/msg/swarm.h>
#include <swarm/msg/swarmPubSubTypes.h>

#include "swarm/comms/qos.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::comms::topics {

#define SWARM_TOPIC(Traits, TopicName, IdlType, CoreType, Class) \
  struct Traits {                                                \
    using Idl = msg::IdlType;                                    \
    using PubSub = msg::IdlType##PubSubType;                     \
    using Core = types::CoreType;                                \
    static constexpr const char* kName = TopicName;              \
    static constexpr QosClass kQos = QosClass::Class;            \
  }

SWARM_TOPIC(State, "swarm/state", AgentState, AgentState, kState);
SWARM_TOPIC(Election, "swarm/election", ElectionMessage, ElectionMessage, kElection);
SWARM_TOPIC(AllocationTopic, "swarm/allocation", Allocation, Allocation, kAllocation);
SWARM_TOPIC(Coverage, "swarm/coverage", CoverageState, CoverageState, kCoverage);
SWARM_TOPIC(DetectionTopic, "swarm/detection", Detection, Detection, kDetection);
SWARM_TOPIC(DetectionAckTopic, "swarm/detection_ack", DetectionAck, DetectionAck, kAck);
SWARM_TOPIC(Rescue, "swarm/rescue", RescueTask, RescueTask, kRescue);
SWARM_TOPIC(Command, "swarm/command", MissionCommand, MissionCommand, kCommand);
SWARM_TOPIC(CommandAckTopic, "swarm/command_ack", CommandAck, CommandAck, kCommandAck);
SWARM_TOPIC(Fault, "swarm/fault", FaultCommand, FaultCommand, kFault);
SWARM_TOPIC(EventTopic, "swarm/event", Event, Event, kEvent);

#undef SWARM_TOPIC

/// Every topic, in a fixed order: a topic's position here is its index (static discovery
/// numbers endpoints by it, see static_discovery.hpp).
using All = std::tuple<State,
                       Election,
                       AllocationTopic,
                       Coverage,
                       DetectionTopic,
                       DetectionAckTopic,
                       Rescue,
                       Command,
                       CommandAckTopic,
                       Fault,
                       EventTopic>;
constexpr int kCount = static_cast<int>(std::tuple_size_v<All>);

namespace detail {
template <typename T, typename... Ts>
constexpr int IndexIn(const std::tuple<Ts...>*) {
  int i = 0, found = -1;
  ((found = (found < 0 && std::is_same_v<T, Ts>) ? i : found, ++i), ...);
  return found;
}
}  // namespace detail

/// The position of a topic in All; -1 for a topic not in it (a benchmark's own).
template <typename Topic>
constexpr int kIndex = detail::IndexIn<Topic>(static_cast<const All*>(nullptr));
static_assert(kIndex<State> == 0 && kIndex<EventTopic> == kCount - 1);

}  // namespace swarm::comms::topics
