// swarm_discovery: a Fast DDS discovery server for the swarm (the SERVER side of the Discovery
// Server protocol). Agents, ground stations and tools started with --discovery-server
// IP:PORT announce themselves to it, and it passes each the others' announcements: no
// multicast, and no announcement from everyone to everyone.
//
// It is a swarm participant, so it knows the swarm's types before anyone tells it of an
// endpoint; fastdds-tools' fast-discovery-server does not, and crashes on the swarm's first
// allocation endpoint (eProsima/Fast-DDS#2184). Clients of either speak the same protocol.
//
//   swarm_discovery --id 0 --listen 10.0.0.1:11811     (the primary; --id 1 a backup)
#include <unistd.h>

#include <iostream>

#include <CLI/CLI.hpp>

#include "swarm/app/process.hpp"
#include "swarm/comms/node.hpp"

namespace {

namespace app = swarm::app;
namespace comms = swarm::comms;

struct Options {
  int id = 0;
  std::string listen;
  int domain = 42;
};

int Run(const Options& o) {
  comms::NodeConfig c;
  c.name = "discovery_server_" + std::to_string(o.id);
  c.domain_id = o.domain;
  c.serve_discovery_id = o.id;
  c.serve_discovery_at = o.listen;
  std::string ip;
  std::uint16_t port = 0;
  if (!comms::ParseServerAddress(o.listen, &ip, &port)) {
    std::cerr << "--listen: must be IPv4:PORT (got '" << o.listen << "')\n";
    return app::kExitUsage;
  }
  if (ip.rfind("127.", 0) == 0) {
    c.transport = comms::Transport::kUdpLoopback;
    c.participant_id = comms::kLastToolParticipant;  // its user ports; it has no endpoints
  } else {
    c.transport = comms::Transport::kLan;
    c.lan_interfaces = {ip};
  }
  std::string error;
  if (!c.IsValid(&error)) {
    std::cerr << error << "\n";
    return app::kExitUsage;
  }
  auto node = comms::Node::Create(c, &error);
  if (!node) {
    std::cerr << "discovery server " << o.id << ": " << error << "\n";
    return app::kExitFailure;
  }
  std::cout << "discovery server " << o.id << " listening on " << o.listen << " (domain "
            << o.domain << ")" << std::endl;
  std::size_t known = 0;
  while (!app::StopRequested()) {
    const std::size_t now = node->DiscoveredLocators().size();
    if (now != known) {
      std::cout << "discovery server " << o.id << ": " << now << " participant(s)" << std::endl;
      known = now;
    }
    app::SleepUntil(app::MonotonicNowS() + 0.5);
  }
  std::cout << "discovery server " << o.id << " stopping" << std::endl;
  app::ExitIfTeardownHangs(5.0, app::kExitOk);
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"swarmsar discovery server: the Fast DDS Discovery Server protocol, for the swarm"};
  Options o;
  cli.add_option("--id", o.id,
                 "server id: 0 the primary, 1.. backups (clients list them in "
                 "this order)")
      ->check(CLI::Range(0, 255));
  cli.add_option("--listen", o.listen, "IPv4:PORT to listen on, e.g. 10.0.0.1:11811")->required();
  cli.add_option("--domain", o.domain, "DDS domain id (user traffic; discovery ignores it)")
      ->check(CLI::Range(0, comms::kMaxDomain));
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  return Run(o);
}
