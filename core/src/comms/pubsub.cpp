// Helpers of the typed readers and writers.
#include "swarm/comms/pubsub.hpp"

#include <cstdio>

namespace swarm::comms {

std::string ToString(const WriterKey& key) {
  std::string out;
  out.reserve(2 * key.size());
  char buf[3];
  for (std::uint8_t b : key) {
    std::snprintf(buf, sizeof(buf), "%02x", b);
    out += buf;
  }
  return out;
}

}  // namespace swarm::comms
