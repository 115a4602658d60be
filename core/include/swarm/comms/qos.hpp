// QoS of every swarm topic, in one place. docs/topics.md is the readable copy of this table.
#pragma once

#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace swarm::comms {

/// The QoS classes of the swarm topics.
enum class QosClass {
  kState,       ///< best effort, keep last 1, deadline, MANUAL_BY_TOPIC liveliness
  kElection,    ///< reliable, volatile, keep last 32, fast heartbeats
  kAllocation,  ///< reliable, transient local, keep last 1 per issuer
  kCoverage,    ///< reliable, transient local, keep last 1 per agent (state-based, mergeable)
  kDetection,   ///< reliable, transient local, keep last 256 (not keyed)
  kAck,         ///< reliable, transient local, keep last 256 (detection acks, not keyed)
  kRescue,      ///< reliable, transient local, keep last 256 (not keyed)
  kCommandAck,  ///< reliable, transient local, keep last 1 per agent
  kCommand,     ///< reliable, transient local, keep last 4 per target, lifespan
  kFault,       ///< reliable, volatile, keep last 16
  kEvent,       ///< reliable, transient local, keep last 64 per source
};

/// Timing inputs of the QoS, wall-clock.
struct QosTiming {
  double state_period_s = 0.1;  ///< AgentState publication period
  double command_lifespan_s = 30.0;

  bool IsValid(std::string* error) const;
  /// Liveliness lease of agent state: 3 periods.
  double state_lease_s() const { return 3.0 * state_period_s; }
  /// Deadline of agent state: 2 periods.
  double state_deadline_s() const { return 2.0 * state_period_s; }
};

/// Seconds as a DDS duration.
eprosima::fastrtps::Duration_t ToDuration(double seconds);

eprosima::fastdds::dds::DataWriterQos WriterQos(QosClass cls, const QosTiming& timing);
eprosima::fastdds::dds::DataReaderQos ReaderQos(QosClass cls, const QosTiming& timing);

}  // namespace swarm::comms
