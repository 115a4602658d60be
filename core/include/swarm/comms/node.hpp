// One DDS participant per process, with the swarm's transport and discovery settings.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "swarm/comms/qos.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::comms {

/// Where packets may go.
enum class Transport {
  kUdpLoopback,  ///< UDPv4 on 127.0.0.1 only, unicast discovery (the default)
  kShm,          ///< shared memory only: never leaves the host
  kLan,          ///< UDPv4 on the listed interfaces, unicast peers or multicast discovery
};
/// Parses "IPv4:port" (a discovery server's address); false otherwise.
bool ParseServerAddress(const std::string& text, std::string* ip, std::uint16_t* port);

/// Parses "udp", "shm" or "lan"; false otherwise.
bool ParseTransport(const std::string& text, Transport* out);
const char* ToString(Transport transport);

/// Participant ids (and so ports) are fixed: the ground station is 0, agent N is N (1..100),
/// tools take 110..119. Metatraffic unicast port = 7400 + 250*domain + 10 + 2*participant_id
/// (at most 7648 + 250*domain: every port stays inside its domain's 250).
constexpr int kGroundStationParticipant = 0;
constexpr int kMaxAgentId = 100;
constexpr int kFirstToolParticipant = 110;
constexpr int kLastToolParticipant = 119;
constexpr int kMaxDomain = 200;

struct NodeConfig {
  std::string name = "swarm";
  int domain_id = 42;
  int participant_id = -1;  ///< see the scheme above; -1 lets Fast DDS choose (kLan only)
  Transport transport = Transport::kUdpLoopback;
  int max_agent_id = 16;  ///< highest agent id to announce to (loopback discovery)
  std::vector<std::string> lan_interfaces;  ///< kLan: interface addresses to use (empty: all)
  std::vector<std::string> lan_peers;       ///< kLan: peer host addresses (empty: multicast)
  /// Fast DDS Discovery Server: "IPv4:port" of each server, the position in the list being
  /// the server's id (0 the primary, 1 a backup, ...), as `fast-discovery-server -i ID` uses.
  /// Non-empty: this participant is a discovery client and sends no announcements to peers
  /// (udp and lan transports).
  std::vector<std::string> discovery_servers;
  /// >= 0: this participant *is* discovery server number `serve_discovery_id`, listening on
  /// `serve_discovery_at` ("IPv4:port"). It registers the swarm's types before it hears
  /// anyone, which fastdds-tools' fast-discovery-server does not (it crashes building the
  /// dynamic type of the first allocation endpoint it is told of: eProsima/Fast-DDS#2184).
  int serve_discovery_id = -1;
  /// Endpoints are not discovered but known (static_discovery.hpp): participants find one
  /// another as usual, and match endpoints from the topic list. Needs a fixed participant id,
  /// no discovery server and no security. The participant is then named by its id
  /// (StaticParticipantName), `name` staying for people.
  bool static_discovery = false;
  std::string serve_discovery_at;
  /// DDS-Security (PKI-DH, Access-Permissions, AES-GCM-GMAC) with the files swarm_pki made in
  /// this directory; empty: no security.
  std::string security_dir;
  std::string security_identity;  ///< empty: security::IdentityFor(participant_id)
  double participant_lease_s = 1.0;
  double announcement_period_s = 0.25;
  QosTiming timing;

  bool IsValid(std::string* error) const;
};

/// Owns the participant, one publisher and one subscriber, and the topics. Writers and readers
/// made from it must be destroyed before it.
class Node {
 public:
  /// @returns nullptr with *error set when the participant cannot be created.
  static std::unique_ptr<Node> Create(const NodeConfig& config, std::string* error);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const NodeConfig& config() const { return config_; }
  eprosima::fastdds::dds::DomainParticipant* participant() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }

  /// The topic of that name and type, created and registered on first use.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type,
                                          std::string* error);

  /// A content-filtered view of `related` (the election topic) for agent `self`: every message
  /// but answers to other candidates (see addressed_filter.hpp). Created on first use.
  eprosima::fastdds::dds::TopicDescription* AddressedTopic(eprosima::fastdds::dds::Topic* related,
                                                           types::AgentId self,
                                                           std::string* error);

  /// Locators that discovered remote participants announced, by participant name, as
  /// "UDPv4:127.0.0.1:7411" or "SHM:...". Lets tests prove that nothing goes beyond loopback.
  std::map<std::string, std::vector<std::string>> DiscoveredLocators() const;

  /// Under DDS-Security, the identity (its certificate's CN, as "agent3") a writer's
  /// participant authenticated with, by the writer's GUID; "" when unknown or security is off.
  std::string AuthenticatedIdentity(const std::array<std::uint8_t, 16>& writer_guid) const;
  bool secured() const { return !config_.security_dir.empty(); }
  /// Under DDS-Security, remote participants that failed to authenticate (a foreign CA, a
  /// revoked or expired identity), each as its GUID prefix in hex, since the last call.
  std::vector<std::string> TakeAuthenticationFailures();

 private:
  class DiscoveryListener;
  explicit Node(const NodeConfig& config);

  NodeConfig config_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::unique_ptr<DiscoveryListener> listener_;
  mutable std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, std::vector<std::string>> discovered_;
  std::map<std::array<std::uint8_t, 12>, std::string> identities_;  ///< by GUID prefix
  std::vector<std::string> authentication_failures_;                ///< not yet taken
  std::string own_identity_;
};

}  // namespace swarm::comms
