// libFuzzer: bytes off the wire, as a DDS sample of each topic (the first byte picks the
// topic), through the CDR deserializer (the hardened type support the readers use) and the
// edge's validator. Nothing may crash or leak, and
// a sample the validator accepts must survive the way back: converted to IDL and checked
// again, it is accepted and equal.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "swarm/comms/convert.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/comms/topics.hpp"

namespace {

using namespace swarm::comms;

template <typename Topic>
void Check(const std::uint8_t* data, std::size_t size) {
  Guarded<typename Topic::PubSub> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  typename Topic::Idl idl;
  if (!type.deserialize(&payload, &idl)) return;
  typename Topic::Core core;
  std::string why;
  if (!FromIdl(idl, &core, &why)) return;
  typename Topic::Core again;
  if (!FromIdl(ToIdl(core), &again, &why)) std::abort();  // accepted once, refused after a trip
  if (!(again == core)) std::abort();                     // changed by the trip
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t* rest = data + 1;
  const std::size_t n = size - 1;
  switch (data[0] % 11) {
    case 0:
      Check<topics::State>(rest, n);
      break;
    case 1:
      Check<topics::Election>(rest, n);
      break;
    case 2:
      Check<topics::AllocationTopic>(rest, n);
      break;
    case 3:
      Check<topics::Coverage>(rest, n);
      break;
    case 4:
      Check<topics::DetectionTopic>(rest, n);
      break;
    case 5:
      Check<topics::DetectionAckTopic>(rest, n);
      break;
    case 6:
      Check<topics::Rescue>(rest, n);
      break;
    case 7:
      Check<topics::Command>(rest, n);
      break;
    case 8:
      Check<topics::CommandAckTopic>(rest, n);
      break;
    case 9:
      Check<topics::Fault>(rest, n);
      break;
    default:
      Check<topics::EventTopic>(rest, n);
      break;
  }
  return 0;
}
