// DDS-Security for the swarm: the files of a PKI directory (made by swarm_pki), which identity
// each participant takes, and what each identity may publish and read (least privilege).
#pragma once

#include <string>
#include <vector>

namespace swarm::comms::security {

constexpr const char* kCaCert = "ca_cert.pem";
constexpr const char* kGovernance = "governance.smime";
constexpr const char* kGroundStationIdentity = "gs";  ///< then gs2, gs3...
constexpr const char* kToolsIdentity = "tools";       ///< the harness, benchmarks, inject

std::string KeyFile(const std::string& identity);          ///< "<identity>_key.pem"
std::string CertFile(const std::string& identity);         ///< "<identity>_cert.pem"
std::string PermissionsFile(const std::string& identity);  ///< "permissions_<identity>.smime"

/// The identity of a participant id: 0 "gs", 1-100 "agentN", tools (110-119) "tools".
std::string IdentityFor(int participant_id);

/// Topics an identity may publish and read. Agents publish their state, election, allocation
/// (any agent may lead), coverage, detections, rescue tasks, events and command answers, and read
/// the swarm's topics and commands. Ground stations publish commands and detection
/// acknowledgements. Tools publish nothing. Only with `faults`: agents read swarm/fault, and
/// ground stations and tools publish it.
struct Grant {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};
Grant GrantFor(const std::string& identity, bool faults);

/// The files a participant of that identity needs, under dir; false with *error naming the
/// first one missing or unreadable.
bool CheckFiles(const std::string& dir, const std::string& identity, std::string* error);

}  // namespace swarm::comms::security
