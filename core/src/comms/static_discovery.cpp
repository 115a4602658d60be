// The static discovery description, generated from the topic list.
#include "swarm/comms/static_discovery.hpp"

#include <sstream>
#include <tuple>
#include <utility>

#include "swarm/comms/topics.hpp"

namespace swarm::comms {
namespace dds = eprosima::fastdds::dds;
namespace {

struct TopicEntry {
  const char* name;
  std::string type;
  bool keyed;
  QosClass qos;
};

template <typename Topic>
TopicEntry EntryOf() {
  typename Topic::PubSub pubsub;
  return {Topic::kName, pubsub.getName(), pubsub.m_isGetKeyDefined, Topic::kQos};
}

template <std::size_t... I>
std::vector<TopicEntry> EntriesOf(std::index_sequence<I...>) {
  return {EntryOf<std::tuple_element_t<I, topics::All>>()...};
}

const std::vector<TopicEntry>& Entries() {
  static const std::vector<TopicEntry> entries =
      EntriesOf(std::make_index_sequence<std::tuple_size_v<topics::All>>());
  return entries;
}

void Endpoint(std::ostringstream& os,
              const char* tag,
              std::uint16_t user_id,
              const TopicEntry& t,
              bool reliable,
              bool transient_local) {
  os << "<" << tag << "><userId>" << user_id << "</userId><topicName>" << t.name
     << "</topicName><topicDataType>" << t.type << "</topicDataType><topicKind>"
     << (t.keyed ? "WITH_KEY" : "NO_KEY") << "</topicKind><reliabilityQos>"
     << (reliable ? "RELIABLE_RELIABILITY_QOS" : "BEST_EFFORT_RELIABILITY_QOS")
     << "</reliabilityQos><durabilityQos>"
     << (transient_local ? "TRANSIENT_LOCAL_DURABILITY_QOS" : "VOLATILE_DURABILITY_QOS")
     << "</durabilityQos></" << tag << ">";
}

}  // namespace

std::string StaticParticipantName(int participant_id) {
  return "swarm.p" + std::to_string(participant_id);
}

std::uint16_t StaticUserId(int participant_id, int topic_index, bool reader) {
  return static_cast<std::uint16_t>(1 + participant_id * 2 * topics::kCount + 2 * topic_index +
                                    (reader ? 1 : 0));
}

std::string StaticEndpointXml(const std::vector<int>& participant_ids, const QosTiming& timing) {
  std::ostringstream os;
  os << "<staticdiscovery>";
  for (int id : participant_ids) {
    os << "<participant><name>" << StaticParticipantName(id) << "</name>";
    for (std::size_t i = 0; i < Entries().size(); ++i) {
      const TopicEntry& t = Entries()[i];
      const auto w = WriterQos(t.qos, timing);
      const auto r = ReaderQos(t.qos, timing);
      const int index = static_cast<int>(i);
      Endpoint(os, "writer", StaticUserId(id, index, false), t,
               w.reliability().kind == dds::RELIABLE_RELIABILITY_QOS,
               w.durability().kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS);
      Endpoint(os, "reader", StaticUserId(id, index, true), t,
               r.reliability().kind == dds::RELIABLE_RELIABILITY_QOS,
               r.durability().kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS);
    }
    os << "</participant>";
  }
  os << "</staticdiscovery>";
  return os.str();
}

}  // namespace swarm::comms
