// The participant factory: transports, discovery peers and leases for every swarm process.
#include "swarm/comms/node.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <sstream>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/config.h>
#include <fastrtps/utils/IPLocator.h>
#include <swarm/msg/swarmTypeObject.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>

#include "swarm/comms/addressed_filter.hpp"
#include "swarm/comms/security.hpp"
#include "swarm/comms/static_discovery.hpp"

namespace swarm::comms {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::rtps::IPLocator;

namespace {

// RTPS well-known ports (PortParameters defaults): PB + DG*domain + d + PG*participant.
uint32_t MetatrafficUnicastPort(int domain, int participant) {
  return static_cast<uint32_t>(7400 + 250 * domain + 10 + 2 * participant);
}
uint32_t UserUnicastPort(int domain, int participant) {
  return static_cast<uint32_t>(7400 + 250 * domain + 11 + 2 * participant);
}

// The group every swarm reader on a multicast LAN listens on for user data, at the RTPS
// well-known user multicast port of the domain (PB + DG*domain + d2).
constexpr const char* kUserMulticastGroup = "239.255.0.1";
uint32_t UserMulticastPort(int domain) { return static_cast<uint32_t>(7400 + 250 * domain + 1); }

rtps::Locator_t Udp(const std::string& address, uint32_t port) {
  rtps::Locator_t loc;
  loc.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(loc, address);
  loc.port = port;
  return loc;
}

std::string ToText(const rtps::Locator_t& loc) {
  std::ostringstream os;
  switch (loc.kind) {
    case LOCATOR_KIND_UDPv4:
      os << "UDPv4:" << IPLocator::toIPv4string(loc);
      break;
    case LOCATOR_KIND_SHM:
      os << "SHM:";
      break;
    default:
      os << "kind" << loc.kind << ":" << IPLocator::ip_to_string(loc);
      break;
  }
  os << ":" << loc.port;
  return os.str();
}

// Every participant id that may exist in this swarm but this one: the ground station, agents
// 1..max, the tools.
std::vector<int> PeerIds(const NodeConfig& c) {
  std::vector<int> peers;
  for (int id = 0; id <= c.max_agent_id; ++id) peers.push_back(id);
  for (int id = kFirstToolParticipant; id <= kLastToolParticipant; ++id) peers.push_back(id);
  peers.erase(std::remove(peers.begin(), peers.end(), c.participant_id), peers.end());
  return peers;
}

// Static endpoint discovery: participant discovery as configured, endpoints from the list of
// every peer's possible endpoints. Each participant announces which of its listed endpoints
// exist in a property per endpoint, in the reduced format.
void ConfigureStaticDiscovery(const NodeConfig& c, dds::DomainParticipantQos* q) {
  auto& discovery = q->wire_protocol().builtin.discovery_config;
  discovery.use_SIMPLE_EndpointDiscoveryProtocol = false;
  discovery.use_STATIC_EndpointDiscoveryProtocol = true;
  discovery.static_edp_xml_config(("data://" + StaticEndpointXml(PeerIds(c), c.timing)).c_str());
  q->properties().properties().emplace_back("dds.discovery.static_edp.exchange_format",
                                            "v1_Reduced");
  q->name(StaticParticipantName(c.participant_id));
}

// Loopback discovery: announce to the fixed ports of every participant that may exist (ground
// station, agents 1..max, tools), never to multicast.
void ConfigureUdpLoopback(const NodeConfig& c, dds::DomainParticipantQos* q) {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  q->transport().user_transports.push_back(udp);
  auto& builtin = q->wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.push_back(
      Udp("127.0.0.1", MetatrafficUnicastPort(c.domain_id, c.participant_id)));
  q->wire_protocol().default_unicast_locator_list.push_back(
      Udp("127.0.0.1", UserUnicastPort(c.domain_id, c.participant_id)));
  for (int id : PeerIds(c)) {
    builtin.initialPeersList.push_back(Udp("127.0.0.1", MetatrafficUnicastPort(c.domain_id, id)));
  }
}

// A discovery client of every server listed: announcements go to the servers only, which
// pass each client the others' (Fast DDS Discovery Server, fast-discovery-server).
void ConfigureDiscoveryClient(const NodeConfig& c, dds::DomainParticipantQos* q) {
  auto& builtin = q->wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  builtin.discovery_config.discoveryServer_client_syncperiod = ToDuration(0.25);
  builtin.initialPeersList.clear();
  for (std::size_t id = 0; id < c.discovery_servers.size(); ++id) {
    std::string ip;
    std::uint16_t port = 0;
    ParseServerAddress(c.discovery_servers[id], &ip, &port);  // checked in IsValid
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(static_cast<int>(id),
                                                                  server.guidPrefix);
    server.metatrafficUnicastLocatorList.push_back(Udp(ip, port));
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }
}

// A discovery server: clients announce to it at its well-known address, and it passes each
// client the others' announcements. Its GUID prefix is the one clients derive from its id.
void ConfigureDiscoveryServer(const NodeConfig& c, dds::DomainParticipantQos* q) {
  auto& builtin = q->wire_protocol().builtin;
  builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
  eprosima::fastdds::rtps::get_server_client_default_guidPrefix(c.serve_discovery_id,
                                                                q->wire_protocol().prefix);
  std::string ip;
  std::uint16_t port = 0;
  ParseServerAddress(c.serve_discovery_at, &ip, &port);  // checked in IsValid
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(Udp(ip, port));
  builtin.initialPeersList.clear();
}

void ConfigureLan(const NodeConfig& c, dds::DomainParticipantQos* q) {
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = c.lan_interfaces;
  q->transport().user_transports.push_back(udp);
  // With peers listed, discovery is unicast to them (no port: Fast DDS tries the well-known
  // ports of participant ids 0..maxInitialPeersRange-1). Without, the standard multicast.
  udp->maxInitialPeersRange = static_cast<uint32_t>(kLastToolParticipant + 1);
  // This host is a peer too: the other processes on it are found only through its own address
  // (the peers listed are the other hosts). Without it, the three agents of one host never
  // heard one another, and their leader, counting too few members for a quorum, re-allocated
  // nothing when another host was cut off.
  std::vector<std::string> peers = c.lan_peers;
  if (!peers.empty()) {
    const std::vector<std::string> own =
        c.lan_interfaces.empty() ? std::vector<std::string>{"127.0.0.1"} : c.lan_interfaces;
    for (const auto& address : own) {
      if (std::find(peers.begin(), peers.end(), address) == peers.end()) peers.push_back(address);
    }
  }
  for (const auto& host : peers) {
    rtps::Locator_t loc;
    loc.kind = LOCATOR_KIND_UDPv4;
    IPLocator::setIPv4(loc, host);
    q->wire_protocol().builtin.initialPeersList.push_back(loc);
  }
  // Where the network carries multicast, user data does too: every reader also listens on the
  // swarm's group, and a writer sends each sample once to the group rather than once to each
  // reader (a state at 10 Hz was 10(N - 1) datagrams a second per agent).
  if (c.lan_peers.empty() && c.discovery_servers.empty()) {
    q->wire_protocol().default_multicast_locator_list.push_back(
        Udp(kUserMulticastGroup, UserMulticastPort(c.domain_id)));
  }
}

}  // namespace

bool ParseServerAddress(const std::string& text, std::string* ip, std::uint16_t* port) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  const std::string host = text.substr(0, colon), digits = text.substr(colon + 1);
  if (!IPLocator::isIPv4(host) || digits.empty() || digits.size() > 5 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  const unsigned long p = std::stoul(digits);
  if (p == 0 || p > 65535) return false;
  *ip = host;
  *port = static_cast<std::uint16_t>(p);
  return true;
}

bool ParseTransport(const std::string& text, Transport* out) {
  if (text == "udp") {
    *out = Transport::kUdpLoopback;
  } else if (text == "shm") {
    *out = Transport::kShm;
  } else if (text == "lan") {
    *out = Transport::kLan;
  } else {
    return false;
  }
  return true;
}

const char* ToString(Transport transport) {
  switch (transport) {
    case Transport::kUdpLoopback:
      return "udp";
    case Transport::kShm:
      return "shm";
    case Transport::kLan:
      return "lan";
  }
  return "?";
}

bool NodeConfig::IsValid(std::string* error) const {
  auto fail = [error](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (domain_id < 0 || domain_id > kMaxDomain) {
    return fail("domain id must be in [0, " + std::to_string(kMaxDomain) + "], got " +
                std::to_string(domain_id));
  }
  if (transport != Transport::kLan &&
      (participant_id < 0 || participant_id > kLastToolParticipant)) {
    return fail("participant id must be in [0, " + std::to_string(kLastToolParticipant) +
                "], got " + std::to_string(participant_id));
  }
  if (max_agent_id < 1 || max_agent_id > kMaxAgentId) {
    return fail("max agent id must be in [1, " + std::to_string(kMaxAgentId) + "], got " +
                std::to_string(max_agent_id));
  }
  for (const auto& server : discovery_servers) {
    std::string ip;
    std::uint16_t port = 0;
    if (!ParseServerAddress(server, &ip, &port)) {
      return fail("discovery server must be IPv4:port, got '" + server + "'");
    }
  }
  if (serve_discovery_id >= 0) {
    std::string ip;
    std::uint16_t port = 0;
    if (serve_discovery_id > 255 || !ParseServerAddress(serve_discovery_at, &ip, &port)) {
      return fail(
          "a discovery server needs an id in [0, 255] and an IPv4:port to listen on, "
          "got " +
          std::to_string(serve_discovery_id) + " and '" + serve_discovery_at + "'");
    }
    if (transport == Transport::kShm) return fail("a discovery server listens on UDP, not shm");
  }
  if (!discovery_servers.empty() && transport == Transport::kShm) {
    return fail("discovery servers are reached over UDP: use transport udp or lan, not shm");
  }
  if (!discovery_servers.empty() && !security_dir.empty()) {
    return fail(
        "discovery servers with DDS-Security are not supported yet (the server has no "
        "identity): use multicast or unicast discovery on a secured swarm");
  }
  if (static_discovery) {
    if (participant_id < 0) return fail("static discovery needs a fixed participant id");
    if (!discovery_servers.empty() || serve_discovery_id >= 0) {
      return fail(
          "static discovery and discovery servers do not mix: a server discovers endpoints "
          "itself");
    }
    if (!security_dir.empty()) {
      return fail("static discovery with DDS-Security is not supported: use simple discovery");
    }
    // Fast DDS 2.9 matches a new participant's listed endpoints after releasing the lock on its
    // data, so a second announcement of it processed meanwhile on another receive thread can
    // crash the process (eProsima/Fast-DDS#4029, fixed upstream by #4220). Participant
    // announcements reach one receive thread only with unicast discovery over UDP; multicast
    // discovery (lan without peers) and shared memory listen on two. Measured: 1 agent of 9
    // crashed so in 1 of 5 runs of the multi-host test with multicast.
    if (transport == Transport::kShm || (transport == Transport::kLan && lan_peers.empty())) {
      return fail(
          "static discovery needs unicast discovery over UDP (transport udp, or lan with "
          "peers): with multicast discovery or shared memory, Fast DDS 2.9 can crash in it "
          "(eProsima/Fast-DDS#4029)");
    }
  }
  if (!(participant_lease_s > announcement_period_s && announcement_period_s > 0.0)) {
    return fail("participant lease must exceed the announcement period");
  }
  return timing.IsValid(error);
}

namespace {
// The CN of a subject name, in RFC 2253 ("CN=agent3,O=swarmsar,C=ES") or OpenSSL's one-line
// ("/C=ES/O=swarmsar/CN=agent3") form.
std::string CommonName(const std::string& subject) {
  const auto at = subject.find("CN=");
  if (at == std::string::npos) return "";
  const auto end = subject.find_first_of(",/", at + 3);
  return subject.substr(at + 3, end == std::string::npos ? std::string::npos : end - at - 3);
}
}  // namespace

class Node::DiscoveryListener : public dds::DomainParticipantListener {
 public:
  explicit DiscoveryListener(Node* node) : node_(node) {}
  void on_participant_discovery(dds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    const std::string name = info.info.m_participantName.to_string();
    std::lock_guard<std::mutex> lock(node_->mutex_);
    if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      std::vector<std::string> locs;
      for (const auto& l : info.info.metatraffic_locators.unicast) locs.push_back(ToText(l));
      for (const auto& l : info.info.metatraffic_locators.multicast) locs.push_back(ToText(l));
      for (const auto& l : info.info.default_locators.unicast) locs.push_back(ToText(l));
      for (const auto& l : info.info.default_locators.multicast) locs.push_back(ToText(l));
      node_->discovered_[name] = locs;
    }
#if HAVE_SECURITY
    std::array<std::uint8_t, 12> prefix{};
    std::copy(info.info.m_guid.guidPrefix.value, info.info.m_guid.guidPrefix.value + 12,
              prefix.begin());
    if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
        info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
      node_->identities_.erase(prefix);
    } else {
      for (const auto& p : info.info.identity_token_.properties()) {
        if (p.name() == "dds.cert.sn") node_->identities_[prefix] = CommonName(p.value());
      }
    }
#endif
  }

#if HAVE_SECURITY
  void onParticipantAuthentication(dds::DomainParticipant*,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status != rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
    std::ostringstream hex;
    for (const auto b : info.guid.guidPrefix.value) {
      hex << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(b);
    }
    std::lock_guard<std::mutex> lock(node_->mutex_);
    if (node_->authentication_failures_.size() < 1024) {  // a storm of them is one backlog
      node_->authentication_failures_.push_back(hex.str());
    }
  }
#endif

 private:
  Node* node_;
};

std::vector<std::string> Node::TakeAuthenticationFailures() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  out.swap(authentication_failures_);
  return out;
}

Node::Node(const NodeConfig& config)
    : config_(config), listener_(std::make_unique<DiscoveryListener>(this)) {}

std::unique_ptr<Node> Node::Create(const NodeConfig& config, std::string* error) {
  if (!config.IsValid(error)) return nullptr;
  std::unique_ptr<Node> node(new Node(config));
  dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
  q.name(config.name);
  q.transport().use_builtin_transports = false;
  if (config.participant_id >= 0) q.wire_protocol().participant_id = config.participant_id;
  auto& discovery = q.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = ToDuration(config.participant_lease_s);
  discovery.leaseDuration_announcementperiod = ToDuration(config.announcement_period_s);
  if (!config.security_dir.empty()) {
    const std::string identity = config.security_identity.empty()
                                     ? security::IdentityFor(config.participant_id)
                                     : config.security_identity;
    if (!security::CheckFiles(config.security_dir, identity, error)) return nullptr;
    node->own_identity_ = identity;
    const std::string dir =
        "file://" + std::filesystem::absolute(config.security_dir).string() + "/";
    auto& p = q.properties().properties();
    p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", dir + security::kCaCert);
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate",
                   dir + security::CertFile(identity));
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", dir + security::KeyFile(identity));
    p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                   dir + security::kCaCert);
    p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                   dir + security::kGovernance);
    p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                   dir + security::PermissionsFile(identity));
    p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
  switch (config.transport) {
    case Transport::kUdpLoopback:
      ConfigureUdpLoopback(config, &q);
      break;
    case Transport::kShm:
      q.transport().user_transports.push_back(
          std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
      break;
    case Transport::kLan:
      ConfigureLan(config, &q);
      break;
  }
  if (config.static_discovery) {
    ConfigureStaticDiscovery(config, &q);
  } else if (config.serve_discovery_id >= 0) {
    ConfigureDiscoveryServer(config, &q);
  } else if (!config.discovery_servers.empty()) {
    ConfigureDiscoveryClient(config, &q);
  }
  // Every type object of the IDL goes into the process-wide factory before discovery starts.
  // Fast DDS 2.9 builds a dynamic type for each remote endpoint it discovers, and crashes on a
  // container whose element type it has not seen yet (eProsima/Fast-DDS#2184): a process that
  // discovers a peer's allocation reader before creating its own would die there.
  static std::once_flag types_registered;
  std::call_once(types_registered, [] { ::registerswarmTypes(); });
  // StatusMask::none(): discovery callbacks still arrive, data callbacks stay with the readers
  // (a participant listener on all statuses swallows on_data_available).
  node->participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      config.domain_id, q, node->listener_.get(), dds::StatusMask::none());
  if (node->participant_ == nullptr) {
    if (error) {
      *error = "cannot create the DDS participant (domain " + std::to_string(config.domain_id) +
               ", participant id " + std::to_string(config.participant_id) + "): " +
               (config.security_dir.empty()
                    ? "is another process using that id?"
                    : "is another process using that id, or do the security files of " +
                          config.security_dir + " not match (subject, CA, signatures, dates)?");
    }
    return nullptr;
  }
  // Every participant can evaluate the election's addressed filter, so its writers filter for
  // the readers that ask for it.
  if (node->participant_->register_content_filter_factory(kAddressedFilterClass,
                                                          AddressedFilterFactory::Instance()) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (error) *error = "cannot register the election's content filter";
    return nullptr;
  }
  node->publisher_ = node->participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  node->subscriber_ = node->participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (node->publisher_ == nullptr || node->subscriber_ == nullptr) {
    if (error) *error = "cannot create the DDS publisher or subscriber";
    return nullptr;
  }
  return node;
}

std::string Node::AuthenticatedIdentity(const std::array<std::uint8_t, 16>& writer_guid) const {
  if (!secured() || participant_ == nullptr) return "";
  std::array<std::uint8_t, 12> prefix{};
  std::copy(writer_guid.begin(), writer_guid.begin() + 12, prefix.begin());
  const auto& own = participant_->guid().guidPrefix.value;
  if (std::equal(prefix.begin(), prefix.end(), own)) return own_identity_;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = identities_.find(prefix);
  return it == identities_.end() ? "" : it->second;
}

Node::~Node() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Node::GetTopic(const std::string& name, dds::TypeSupport type, std::string* error) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  // Endpoints announce their type by name only. With the type object and type information in
  // every endpoint announcement, each process built a dynamic type for every remote endpoint
  // it discovered: at 40 agents that was a quarter of an agent's CPU while the swarm
  // discovered itself, and the swarm never finished. Every process of the swarm is built from
  // one IDL, so the name is enough to match.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  if (type.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    if (error) *error = "cannot register type " + type.get_type_name();
    return nullptr;
  }
  dds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    if (error) *error = "cannot create topic " + name;
    return nullptr;
  }
  topics_[name] = topic;
  return topic;
}

dds::TopicDescription* Node::AddressedTopic(dds::Topic* related,
                                            types::AgentId self,
                                            std::string* error) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string name = related->get_name() + "/to_" + std::to_string(self);
  if (auto* existing = participant_->lookup_topicdescription(name)) return existing;
  dds::ContentFilteredTopic* topic = participant_->create_contentfilteredtopic(
      name, related, kAddressedFilterExpression, {std::to_string(self)}, kAddressedFilterClass);
  if (topic == nullptr && error) *error = "cannot create the filtered topic " + name;
  return topic;
}

std::map<std::string, std::vector<std::string>> Node::DiscoveredLocators() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return discovered_;
}

}  // namespace swarm::comms
