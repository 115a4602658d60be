// Placement files: see placement.hpp.
#include "placement.hpp"

#include <arpa/inet.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "swarm/mission/yaml_checker.hpp"

namespace swarm::launch {
namespace {

// The shared checker (file:line: field: reason (got value)), every problem at its node.
class Checker : public mission::YamlChecker {
 public:
  explicit Checker(std::string path) : YamlChecker(std::move(path)) {}
  void Problem(const YAML::Node& at, const std::string& field, const std::string& why) {
    ProblemShowing(at, field, why);
  }
};

bool IsIPv4(const std::string& text) {
  in_addr a{};
  return inet_pton(AF_INET, text.c_str(), &a) == 1;
}

// The hosts of one file, read one by one: each checked against what the others took (names,
// addresses, agents, discovery server ids).
class HostReader {
 public:
  HostReader(Checker* c, const mission::Scenario& scenario) : c_(c), scenario_(scenario) {}
  HostPlacement Read(const YAML::Node& h, const std::string& at) {
    HostPlacement p;
    Name(h, at, &p);
    Address(h, at, &p);
    Agents(h, at, &p);
    Roles(h, at, &p);
    return p;
  }
  /// agent -> host
  const std::map<int, std::string>& placed() const { return placed_; }
  const std::set<int>& server_ids() const { return server_ids_; }

 private:
  void Name(const YAML::Node& h, const std::string& at, HostPlacement* p) {
    if (!h["name"].IsDefined() || !h["name"].IsScalar() || h["name"].Scalar().empty()) {
      c_->Problem(h, at + ".name", "required: the host's name");
    } else {
      p->name = h["name"].Scalar();
      if (p->name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_") !=
          std::string::npos) {
        c_->Problem(h["name"], at + ".name", "letters (lower case), digits, - and _ only");
      } else if (!names_.insert(p->name).second) {
        c_->Problem(h["name"], at + ".name", "two hosts with one name");
      }
    }
  }
  void Address(const YAML::Node& h, const std::string& at, HostPlacement* p) {
    if (h["address"].IsDefined()) {
      p->address = h["address"].IsScalar() ? h["address"].Scalar() : "";
      if (!IsIPv4(p->address)) {
        c_->Problem(h["address"], at + ".address", "must be an IPv4 address");
      } else if (!addresses_.insert(p->address).second) {
        c_->Problem(h["address"], at + ".address", "two hosts with one address");
      }
    }
  }
  void Agents(const YAML::Node& h, const std::string& at, HostPlacement* p) {
    if (const YAML::Node a = h["agents"]; a.IsDefined()) {
      if (!a.IsSequence()) {
        c_->Problem(a, at + ".agents", "must be a list of agent ids");
      } else {
        for (std::size_t i = 0; i < a.size(); ++i) {
          const std::string field = at + ".agents[" + std::to_string(i) + "]";
          int id = 0;
          try {
            id = a[i].as<int>();
          } catch (const YAML::Exception&) {
            c_->Problem(a[i], field, "must be an agent id");
            continue;
          }
          if (!scenario_.FindAgent(static_cast<types::AgentId>(id)) || id < 1) {
            c_->Problem(a[i], field, "no such agent in the scenario " + scenario_.name);
          } else if (placed_.count(id)) {
            c_->Problem(a[i], field, "agent already placed on host " + placed_[id]);
          } else {
            placed_[id] = p->name;
            p->agents.push_back(id);
          }
        }
      }
    }
  }
  // Its parts in the run: ground station, discovery server, a simulated clock offset.
  void Roles(const YAML::Node& h, const std::string& at, HostPlacement* p) {
    if (const YAML::Node g = h["ground_station"]; g.IsDefined()) {
      try {
        p->ground_station = g.as<bool>();
      } catch (const YAML::Exception&) {
        c_->Problem(g, at + ".ground_station", "must be true or false");
      }
    }
    if (const YAML::Node d = h["discovery_server"]; d.IsDefined()) {
      try {
        const int id = d.as<int>();
        if (id < 0 || id > 9) {
          c_->Problem(d, at + ".discovery_server", "must be a server id in [0, 9]");
        } else if (!server_ids_.insert(id).second) {
          c_->Problem(d, at + ".discovery_server", "two servers with one id");
        } else {
          p->discovery_server = id;
        }
      } catch (const YAML::Exception&) {
        c_->Problem(d, at + ".discovery_server", "must be a server id in [0, 9]");
      }
    }
    if (const YAML::Node o = h["clock_offset_ms"]; o.IsDefined()) {
      try {
        p->clock_offset_ms = o.as<double>();
        if (!(p->clock_offset_ms >= -60000.0 && p->clock_offset_ms <= 60000.0)) {
          c_->Problem(o, at + ".clock_offset_ms", "must be in [-60000, 60000]");
        }
      } catch (const YAML::Exception&) {
        c_->Problem(o, at + ".clock_offset_ms", "must be a number of milliseconds");
      }
    }
  }

  Checker* c_;
  const mission::Scenario& scenario_;
  std::map<int, std::string> placed_;
  std::set<std::string> names_, addresses_;
  std::set<int> server_ids_;
};

}  // namespace

const HostPlacement* Placement::GroundStation() const {
  for (const auto& h : hosts) {
    if (h.ground_station) return &h;
  }
  return nullptr;
}

std::vector<const HostPlacement*> Placement::DiscoveryServers() const {
  std::map<int, const HostPlacement*> by_id;
  for (const auto& h : hosts) {
    if (h.discovery_server) by_id[*h.discovery_server] = &h;
  }
  std::vector<const HostPlacement*> out;
  for (const auto& [id, h] : by_id) out.push_back(h);
  return out;
}

Placement LoadPlacement(const std::string& path, const mission::Scenario& scenario) {
  std::ifstream in(path);
  if (!in) throw mission::ScenarioError({path + ": cannot open the placement file"});
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParsePlacement(text, path, scenario);
}

Placement ParsePlacement(const std::string& text,
                         const std::string& path,
                         const mission::Scenario& scenario) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw mission::ScenarioError(
        {path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg});
  }
  Checker c(path);
  Placement out;
  out.path = path;
  const YAML::Node hosts = root.IsMap() ? root["hosts"] : YAML::Node();
  if (!hosts.IsDefined() || !hosts.IsSequence() || hosts.size() == 0) {
    throw mission::ScenarioError({path + ":1: hosts: required: a list of hosts"});
  }
  HostReader hosts_read(&c, scenario);
  try {
    for (std::size_t k = 0; k < hosts.size(); ++k) {
      const YAML::Node h = hosts[k];
      const std::string at = "hosts[" + std::to_string(k) + "]";
      if (!h.IsMap()) {
        c.Problem(h, at, "must be a mapping (name, address, agents, ...)");
        continue;
      }
      c.Keys(
          h, at,
          {"name", "address", "agents", "ground_station", "discovery_server", "clock_offset_ms"});
      out.hosts.push_back(hosts_read.Read(h, at));
    }
  } catch (const YAML::Exception& e) {
    c.YamlChecker::Problem(e.mark.line + 1, "hosts", "malformed: " + e.msg);
  }
  std::size_t ground = 0;
  for (const auto& h : out.hosts) ground += h.ground_station ? 1 : 0;
  if (ground != 1) {
    c.Problem(
        hosts, "hosts",
        "exactly one host must have ground_station: true (found " + std::to_string(ground) + ")");
  }
  for (const auto& a : scenario.agents) {
    if (!hosts_read.placed().count(a.id)) {
      c.Problem(hosts, "hosts", "agent " + std::to_string(a.id) + " of the scenario is on no host");
    }
  }
  for (std::size_t id = 0; id < hosts_read.server_ids().size(); ++id) {
    if (!hosts_read.server_ids().count(static_cast<int>(id))) {
      c.Problem(hosts, "hosts",
                "discovery server ids must be 0, 1, ... without gaps (no server " +
                    std::to_string(id) + ")");
      break;
    }
  }
  if (!c.clean()) throw mission::ScenarioError(c.problems());
  return out;
}

}  // namespace swarm::launch
