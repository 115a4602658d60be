// Identities and grants of the swarm's DDS-Security.
#include "swarm/comms/security.hpp"

#include <unistd.h>

#include "swarm/comms/node.hpp"
#include "swarm/comms/topics.hpp"

namespace swarm::comms::security {

std::string KeyFile(const std::string& identity) { return identity + "_key.pem"; }
std::string CertFile(const std::string& identity) { return identity + "_cert.pem"; }
std::string PermissionsFile(const std::string& identity) {
  return "permissions_" + identity + ".smime";
}

std::string IdentityFor(int participant_id) {
  if (participant_id == 0) return kGroundStationIdentity;
  if (participant_id >= 1 && participant_id <= kMaxAgentId)
    return "agent" + std::to_string(participant_id);
  return kToolsIdentity;
}

Grant GrantFor(const std::string& identity, bool faults) {
  using namespace topics;
  Grant g;
  const std::vector<std::string> swarm_topics = {
      State::kName,          Election::kName,          AllocationTopic::kName, Coverage::kName,
      DetectionTopic::kName, DetectionAckTopic::kName, Rescue::kName};
  if (identity.rfind("agent", 0) == 0) {
    g.publish = {State::kName,      Election::kName,       AllocationTopic::kName,
                 Coverage::kName,   DetectionTopic::kName, Rescue::kName,
                 EventTopic::kName, CommandAckTopic::kName};
    g.subscribe = swarm_topics;
    g.subscribe.push_back(Command::kName);
    if (faults) g.subscribe.push_back(Fault::kName);
  } else if (identity.rfind(kGroundStationIdentity, 0) == 0) {
    g.publish = {Command::kName, DetectionAckTopic::kName};
    if (faults) g.publish.push_back(Fault::kName);
    g.subscribe = swarm_topics;
    g.subscribe.insert(g.subscribe.end(), {CommandAckTopic::kName, EventTopic::kName});
  } else {
    if (faults) g.publish = {Fault::kName};
    g.subscribe = swarm_topics;
    g.subscribe.insert(g.subscribe.end(), {CommandAckTopic::kName, EventTopic::kName});
  }
  return g;
}

bool CheckFiles(const std::string& dir, const std::string& identity, std::string* error) {
  for (const std::string& f : {std::string(kCaCert), std::string(kGovernance), CertFile(identity),
                               KeyFile(identity), PermissionsFile(identity)}) {
    const std::string path = dir + "/" + f;
    if (access(path.c_str(), R_OK) != 0) {
      *error = path + ": missing or unreadable (security identity '" + identity +
               "'; make the files with swarm_pki init --dir " + dir + ")";
      return false;
    }
  }
  return true;
}

}  // namespace swarm::comms::security
