// libFuzzer: one agent's whole receive path. The input is a run of framed samples, each
//   [topic byte][writer byte][length, 2 bytes little endian][payload]
// and every one goes where a sample off the wire goes in swarm_agent: the hardened CDR type
// support, the election's addressed filter, the validator, the claim screen (per writer), the
// new-id quota, and the brain of agent 1 of a three-searcher mission, which is ticked between
// samples. Nothing may crash, hang or leak, whatever arrives in whatever order.
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include <fastdds/dds/core/StackAllocatedSequence.hpp>

#include "swarm/brain/brain.hpp"
#include "swarm/comms/addressed_filter.hpp"
#include "swarm/comms/convert.hpp"
#include "swarm/comms/id_quota.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/comms/topics.hpp"
#include "swarm/coordination/claim_screen.hpp"
#include "swarm/mission/scenario.hpp"

namespace {

using namespace swarm;
namespace topics = comms::topics;

constexpr const char* kScenario = R"(name: fuzz
seed: 7
time_scale: 1
area: {x_min_m: 0, y_min_m: 0, x_max_m: 300, y_max_m: 300}
base_enu_m: [150, 0]
search_height_m: 50
coverage_cell_m: 5
survivors:
  - {id: 1, position_enu_m: [60, 240]}
agents:
  - {id: 1, role: search, start_enu_m: [140, 5, 0]}
  - {id: 2, role: search, start_enu_m: [150, 5, 0]}
  - {id: 3, role: rescue, start_enu_m: [160, 5, 0]}
)";

const mission::Scenario& Scenario() {
  static const mission::Scenario s = mission::ParseScenario(kScenario, "fuzz.yaml");
  return s;
}

// The election reader's filter of agent 1, made through the factory as Fast DDS makes it.
eprosima::fastdds::dds::IContentFilter* Filter() {
  static eprosima::fastdds::dds::IContentFilter* filter = [] {
    eprosima::fastdds::dds::IContentFilter* f = nullptr;
    eprosima::fastdds::dds::StackAllocatedSequence<const char*, 1> params;
    params.length(1);
    params[0] = "1";
    msg::ElectionMessagePubSubType type;
    comms::AddressedFilterFactory::Instance()->create_content_filter(
        comms::kAddressedFilterClass, type.getName(), nullptr, comms::kAddressedFilterExpression,
        params, f);
    return f;
  }();
  return filter;
}

// One agent's receiving side, fresh for every input.
struct Agent {
  brain::Brain brain{Scenario(), 1, 42, brain::BrainParams{}, 1};
  coordination::ClaimScreen screen;
  comms::NewIdQuota quota;
  double t = 0.0;

  void Tick() {
    t += 0.05;
    brain::Outbox out;
    brain::VehicleView v;
    v.p_W = {140, 5, 0};
    brain.Tick(v, t, &out);
  }
};

template <typename Topic>
bool Decode(const std::uint8_t* data, std::size_t size, typename Topic::Core* out) {
  comms::Guarded<typename Topic::PubSub> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  if constexpr (std::is_same_v<Topic, topics::Election>) {
    if (!Filter()->evaluate(payload, {}, eprosima::fastrtps::rtps::GUID_t())) return false;
  }
  typename Topic::Idl idl;
  if (!type.deserialize(&payload, &idl)) return false;
  std::string why;
  return comms::FromIdl(idl, out, &why);
}

void Receive(Agent* a, int topic, std::uint8_t writer_byte, const std::uint8_t* p, std::size_t n) {
  coordination::WriterId writer{};
  writer[15] = writer_byte;
  brain::Outbox out;
  switch (topic % 7) {
    case 0: {
      types::AgentState s;
      if (Decode<topics::State>(p, n, &s) && s.agent_id != 1 && !a->screen.Check(s, writer)) {
        a->brain.OnState(s, a->t, &out);
      }
      break;
    }
    case 1: {
      types::ElectionMessage m;
      if (Decode<topics::Election>(p, n, &m) && m.sender_id != 1 && !a->screen.Check(m, writer)) {
        a->brain.OnElection(m, a->t, &out);
      }
      break;
    }
    case 2: {
      types::Allocation al;
      if (Decode<topics::AllocationTopic>(p, n, &al) && !a->screen.Check(al)) {
        a->brain.OnAllocation(al, a->t, &out);
      }
      break;
    }
    case 3: {
      types::CoverageState c;
      if (Decode<topics::Coverage>(p, n, &c) && c.agent_id != 1) a->brain.OnCoverage(c, a->t);
      break;
    }
    case 4: {
      types::Detection d;
      if (Decode<topics::DetectionTopic>(p, n, &d) &&
          a->quota.Admit(writer, d.detection_id, a->t)) {
        a->brain.OnDetection(d, a->t);
      }
      break;
    }
    case 5: {
      types::DetectionAck k;
      if (Decode<topics::DetectionAckTopic>(p, n, &k)) a->brain.OnDetectionAck(k, a->t);
      break;
    }
    default: {
      types::RescueTask r;
      if (Decode<topics::Rescue>(p, n, &r)) a->brain.OnRescue(r, a->t, &out);
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Agent agent;
  std::size_t at = 0;
  for (int samples = 0; at + 4 <= size && samples < 64; ++samples) {
    const int topic = data[at];
    const std::uint8_t writer = data[at + 1];
    const std::size_t n = std::min<std::size_t>(data[at + 2] | (data[at + 3] << 8), size - at - 4);
    Receive(&agent, topic, writer, data + at + 4, n);
    agent.Tick();
    at += 4 + n;
  }
  return 0;
}
