// QoS per topic class. Readers mirror writers so every pair is compatible.
#include "swarm/comms/qos.hpp"

#include <cmath>

namespace swarm::comms {
namespace dds = eprosima::fastdds::dds;
namespace {

// Every keyed topic is keyed by an agent id (16 bits): a reader has room for every key there
// can be, so no writer, however hostile, can fill its instances (Fast DDS 2.9 reclaims an
// instance only once its writers are gone). Topics whose ids anyone could make up (detections,
// their acknowledgements, rescue tasks) are not keyed at all.
constexpr int kMaxInstances = 65536;
// Depth of the unkeyed topics' histories: what a late joiner receives of each writer.
constexpr int kStreamDepth = 256;

// What a class asks for, independent of reader or writer.
struct Policy {
  bool reliable = true;
  bool transient_local = false;
  int depth = 1;
  bool keep_all = false;
  double lifespan_s = 0.0;  // 0: infinite
};

Policy PolicyOf(QosClass cls, const QosTiming& t) {
  switch (cls) {
    case QosClass::kState:
      return {false, false, 1, false, 0.0};
    case QosClass::kElection:
      // Best effort: the protocol repairs its own losses (the leader heartbeats every period, a
      // candidate campaigns again when its election times out). Reliable, every writer
      // heartbeated each of its readers every 100 ms while any had a sample unacknowledged: at
      // 100 agents, 41 000 heartbeats a second once the first election began, and the swarm
      // starved.
      return {false, false, 32, false, 0.0};
    case QosClass::kAllocation:
      return {true, true, 1, false, 0.0};
    case QosClass::kCoverage:
      // Best effort: a lost window is carried by the sender's next snapshot (each republish
      // period), and reliability would add a heartbeat and an acknowledgement per reader to
      // every sample. Keep last 8: windows of one agent are not superseded by the next.
      return {false, false, 8, false, 0.0};
    case QosClass::kDetection:
    case QosClass::kAck:
    case QosClass::kRescue:
      return {true, true, kStreamDepth, false, 0.0};
    case QosClass::kCommandAck:
      return {true, true, 1, false, 0.0};
    case QosClass::kCommand:
      return {true, true, 4, false, t.command_lifespan_s};
    case QosClass::kFault:
      return {true, false, 16, false, 0.0};
    case QosClass::kEvent:
      return {true, true, 64, false, 0.0};
  }
  return {};
}

template <typename Qos>
void ApplyCommon(const Policy& p, Qos* q) {
  // The transport alone decides where samples go. Fast DDS's data sharing (on by default for
  // plain types between endpoints it takes to be on one host) bypasses it through /dev/shm,
  // which network namespaces share: an agent of the multi-host test died of SIGBUS with it.
  q->data_sharing().off();
  q->reliability().kind =
      p.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q->durability().kind =
      p.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q->history().kind = p.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  q->history().depth = p.depth;
  // Samples hold variable-length sequences whose bounds are large: allocate per sample rather
  // than preallocating the worst case for every history slot.
  q->endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  if (p.lifespan_s > 0.0) q->lifespan().duration = ToDuration(p.lifespan_s);
  // Fast DDS defaults to 10 instances per reader: an 11th agent would silently never be
  // delivered. Every keyed topic has at most one instance per agent id.
  q->resource_limits().max_instances = kMaxInstances;
  q->resource_limits().max_samples_per_instance = p.depth;
  q->resource_limits().max_samples = kMaxInstances * p.depth;
}

}  // namespace

eprosima::fastrtps::Duration_t ToDuration(double s) {
  const auto whole = static_cast<int32_t>(std::floor(s));
  const auto ns = static_cast<uint32_t>(std::llround((s - whole) * 1e9));
  return eprosima::fastrtps::Duration_t(whole, ns);
}

bool QosTiming::IsValid(std::string* error) const {
  if (!(state_period_s >= 0.005 && state_period_s <= 2.0)) {
    if (error) *error = "state period must be in [5 ms, 2 s]";
    return false;
  }
  if (!(command_lifespan_s > 0.0)) {
    if (error) *error = "command lifespan must be positive";
    return false;
  }
  return true;
}

dds::DataWriterQos WriterQos(QosClass cls, const QosTiming& t) {
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  ApplyCommon(PolicyOf(cls, t), &q);
  // The state topic has no DDS deadline or liveliness lease: its readers watch each writer's
  // silence themselves (Reader::PollSilence, SilenceWatch), with the same deadline (2 periods)
  // and lease (3 periods). Fast DDS restarted two timers on its event thread for every state
  // written and received, and woke that thread each time: a third of an agent's CPU at 25.
  if (cls == QosClass::kElection) {
    // Writer-side filtering for every agent's addressed reader (Fast DDS filters for at most
    // this many readers per writer; beyond, they filter what they receive).
    q.writer_resource_limits().reader_filters_allocation =
        eprosima::fastrtps::ResourceLimitedContainerConfig(0, kMaxInstances, 1);
  }
  if (PolicyOf(cls, t).reliable) {
    // Election and allocation traffic must not wait for the default 3 s heartbeat to repair
    // a lost sample.
    q.reliable_writer_qos().times.heartbeatPeriod = ToDuration(0.1);
  }
  return q;
}

dds::DataReaderQos ReaderQos(QosClass cls, const QosTiming& t) {
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  ApplyCommon(PolicyOf(cls, t), &q);
  return q;
}

}  // namespace swarm::comms
