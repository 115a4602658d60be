// QoS of every swarm topic, in one place (the table is PolicyOf in qos.cpp). docs/topics.md is
// the readable copy of it.
#pragma once

#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace swarm::comms {

/// The QoS classes of the swarm topics.
enum class QosClass {
  kState,       ///< best effort, volatile, keep last 1 per agent (readers watch the silence)
  kElection,    ///< best effort, volatile, keep last 32 per sender (the protocol repairs losses)
  kAllocation,  ///< reliable, transient local, keep last 1 per issuer
  kCoverage,    ///< best effort, volatile, keep last 8 per agent (snapshots repair losses)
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
  /// Silence after which a reader reports an agent's state writer lost (SilenceWatch): 3 periods.
  double state_lease_s() const { return 3.0 * state_period_s; }
  /// Silence a reader counts as a missed deadline: 2 periods.
  double state_deadline_s() const { return 2.0 * state_period_s; }
};

/// Seconds as a DDS duration.
eprosima::fastrtps::Duration_t ToDuration(double seconds);

eprosima::fastdds::dds::DataWriterQos WriterQos(QosClass cls, const QosTiming& timing);
eprosima::fastdds::dds::DataReaderQos ReaderQos(QosClass cls, const QosTiming& timing);

}  // namespace swarm::comms
