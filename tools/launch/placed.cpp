// A mission placed across hosts: see placed.hpp.
#include "placed.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "placement.hpp"
#include "supervise.hpp"
#include "swarm/app/command_line.hpp"
#include "swarm/netlab.hpp"

namespace swarm::launch {

namespace {

namespace fs = std::filesystem;

// A process of a placed mission: which host runs it, and its exact command.
struct Placed {
  std::string host;
  std::string name;
  std::vector<std::string> argv;
  std::string log;
};

struct LinkCut {
  std::string host;
  double at_s = 0.0, for_s = 0.0;  // mission seconds
};

std::string ShellQuote(const std::string& a) {
  if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789-_./:=,@+") == std::string::npos) {
    return a;
  }
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string CommandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + ShellQuote(a);
  return line;
}

// The epoch of the first start command the ground station sent, from its run log; 0 if none.
std::int64_t StartEpoch(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("\"command\"") == std::string::npos) continue;
    const auto rec = nlohmann::json::parse(line, nullptr, false);
    if (rec.is_discarded() || rec.value("kind", "") != "command") continue;
    const auto& c = rec["command"];
    if (c.is_object() && c.value("kind", "") == "start") return c.value("epoch_unix_ns", 0LL);
  }
  return 0;
}

constexpr int kGoOn = -1;  // a step's result: nothing wrong, carry on

class PlacedRun {
 public:
  PlacedRun(const Options& o, const mission::Scenario& scenario) : o_(o), scenario_(scenario) {}
  int Run();

 private:
  int LoadPlacement();
  int ParseLinkCuts();
  int FindAddresses();
  void Paths();
  std::vector<std::string> DdsFor(const std::string& host);
  std::vector<Placed> Processes();
  int WriteScripts(const std::vector<Placed>& procs);
  int RunOnLab(const std::vector<Placed>& procs);
  void CutLinks(const std::string& run_dir);

  const Options& o_;
  const mission::Scenario& scenario_;
  Placement placement_;
  std::vector<LinkCut> cuts_;
  std::unique_ptr<netlab::NetLab> lab_;
  std::map<std::string, std::string> address_;  // host -> its address on the (lab) network
  std::string run_dir_, scenario_path_, bin_;
  double timeout_s_ = 0.0;
  std::int64_t epoch_ = 0;  // the start command's, once the ground station logged it
  std::vector<std::pair<double, std::pair<std::string, bool>>> link_events_;  // unix s
};

int PlacedRun::LoadPlacement() {
  try {
    placement_ = launch::LoadPlacement(o_.hosts, scenario_);
  } catch (const mission::ScenarioError& e) {
    for (const auto& p : e.problems()) std::cerr << p << "\n";
    std::cerr << o_.hosts << ": " << e.problems().size() << " problem(s); placement rejected\n";
    return app::kExitUsage;
  }
  if (o_.discovery == "server" && o_.dds.static_discovery) {
    std::cerr << "--discovery server and --static-discovery do not mix: a discovery server "
              << "discovers endpoints itself (use --discovery multicast or unicast)\n";
    return app::kExitUsage;
  }
  if (o_.discovery == "server" && placement_.DiscoveryServers().empty()) {
    std::cerr << o_.hosts << ": --discovery server: no host runs a discovery server (give one "
              << "discovery_server: 0)\n";
    return app::kExitUsage;
  }
  return kGoOn;
}

int PlacedRun::ParseLinkCuts() {
  for (const auto& spec : o_.link_down) {
    LinkCut c;
    const auto a = spec.find(':'), b = spec.rfind(':');
    bool ok = a != std::string::npos && b != a;
    if (ok) {
      c.host = spec.substr(0, a);
      try {
        c.at_s = std::stod(spec.substr(a + 1, b - a - 1));
        c.for_s = std::stod(spec.substr(b + 1));
      } catch (const std::exception&) {
        ok = false;
      }
    }
    const bool known = std::any_of(placement_.hosts.begin(), placement_.hosts.end(),
                                   [&](const auto& h) { return h.name == c.host; });
    if (!ok || !known || !(c.at_s >= 0.0) || !(c.for_s > 0.0)) {
      std::cerr << "--link-down: must be HOST:AT_S:FOR_S with a host of " << o_.hosts
                << " and mission seconds (got '" << spec << "')\n";
      return app::kExitUsage;
    }
    cuts_.push_back(c);
  }
  if (!cuts_.empty() && !o_.netns) {
    std::cerr << "--link-down needs --netns (a laboratory network)\n";
    return app::kExitUsage;
  }
  return kGoOn;
}

// Each host's address: on the laboratory network (built here), or the placement's.
int PlacedRun::FindAddresses() {
  if (!o_.netns) {
    for (std::size_t k = 0; k < placement_.hosts.size(); ++k) {
      const auto& h = placement_.hosts[k];
      if (h.address.empty()) {
        std::cerr << o_.hosts << ": hosts[" << k << "].address: required to place processes on "
                  << "host " << h.name << " (or run on a laboratory network with --netns)\n";
        return app::kExitUsage;
      }
      address_[h.name] = h.address;
    }
    return kGoOn;
  }
  std::string why;
  if (!netlab::NetLab::Available(&why)) {
    std::cerr << "launcher: --netns: cannot build a laboratory network here: " << why << "\n";
    return 77;  // skipped, for ctest
  }
  std::vector<std::string> names;
  for (const auto& h : placement_.hosts) names.push_back(h.name);
  std::string error;
  lab_ = netlab::NetLab::Create(names, &error);
  if (!lab_) {
    std::cerr << "launcher: " << error << "\n";
    return app::kExitFailure;
  }
  for (const auto& h : lab_->hosts()) address_[h.name] = h.address;
  return kGoOn;
}

// Absolute paths: each host runs its commands from wherever it is (the build and the
// scenario must be at the same paths on every host).
void PlacedRun::Paths() {
  run_dir_ =
      fs::absolute(o_.run_dir.empty() ? app::DefaultRunDir(scenario_.name) : o_.run_dir).string();
  scenario_path_ = fs::absolute(o_.scenario).string();
  bin_ =
      o_.bin_dir.empty() ? fs::read_symlink("/proc/self/exe").parent_path().string() : o_.bin_dir;
  timeout_s_ = o_.timeout_s > 0.0 ? o_.timeout_s
                                  : 60.0 + 1.2 * scenario_.max_duration_s / scenario_.time_scale;
}

// Every process of a host speaks on that host's address, and finds the others as the
// discovery profile says.
std::vector<std::string> PlacedRun::DdsFor(const std::string& host) {
  app::DdsOptions d = o_.dds;
  d.transport = "lan";
  d.lan_interfaces = {address_[host]};
  d.lan_peers.clear();
  d.discovery_servers.clear();
  if (o_.discovery == "unicast") {
    for (const auto& h : placement_.hosts) {
      if (h.name != host) d.lan_peers.push_back(address_[h.name]);
    }
  } else if (o_.discovery == "server") {
    for (const auto* h : placement_.DiscoveryServers()) {
      d.discovery_servers.push_back(address_[h->name] + ":" +
                                    std::to_string(DiscoveryServerPort(*h->discovery_server)));
    }
  }
  return app::DdsArgs(d);
}

// The discovery servers (with --discovery server), every host's agents, the ground station.
std::vector<Placed> PlacedRun::Processes() {
  std::vector<Placed> procs;
  if (o_.discovery == "server") {
    for (const auto* h : placement_.DiscoveryServers()) {
      const int id = *h->discovery_server;
      procs.push_back({h->name,
                       "discovery server " + std::to_string(id),
                       {bin_ + "/swarm_discovery", "--id", std::to_string(id), "--listen",
                        address_[h->name] + ":" + std::to_string(DiscoveryServerPort(id)),
                        "--domain", std::to_string(o_.dds.domain_id)},
                       run_dir_ + "/discovery_server_" + std::to_string(id) + ".log"});
    }
  }
  for (const auto& h : placement_.hosts) {
    for (int id : h.agents) {
      app::AgentCommand agent;
      agent.bin_dir = bin_;
      agent.id = static_cast<types::AgentId>(id);
      agent.scenario = scenario_path_;
      agent.dds = DdsFor(h.name);
      agent.time_scale = o_.time_scale;
      agent.accept_faults = o_.accept_faults;
      agent.clock_offset_ms = h.clock_offset_ms;
      procs.push_back({h.name, "agent " + std::to_string(id), agent.Argv(),
                       run_dir_ + "/agent_" + std::to_string(id) + ".log"});
    }
  }
  const HostPlacement* ground = placement_.GroundStation();
  app::GroundStationCommand gs;
  gs.bin_dir = bin_;
  gs.scenario = scenario_path_;
  gs.run_dir = run_dir_;
  gs.face = app::GroundStationCommand::Face::kHeadless;
  gs.start_when_discovered = true;
  gs.until = o_.until;
  gs.timeout_s = timeout_s_;
  gs.dds = DdsFor(ground->name);
  gs.time_scale = o_.time_scale;
  procs.push_back({ground->name, "ground station", gs.Argv(), run_dir_ + "/gs.out"});
  return procs;
}

// A shell script per host: its processes in the background, the ground station's last.
int PlacedRun::WriteScripts(const std::vector<Placed>& procs) {
  std::string error;
  if (!o_.write_scripts.empty() && !app::MakeDirs(o_.write_scripts, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  const std::string& ground = placement_.GroundStation()->name;
  for (const auto& h : placement_.hosts) {
    std::ostringstream script;
    script << "#!/bin/sh\n# " << scenario_.name << " on host " << h.name << " (" << address_[h.name]
           << "), discovery " << o_.discovery << "; made by swarm_launch\n"
           << "trap 'kill 0' INT TERM\n"
           << "mkdir -p " << ShellQuote(run_dir_) << "\n";
    bool any = false;
    for (const auto& p : procs) {
      if (p.host != h.name) continue;
      const bool last_here = &p == &procs.back();
      script << CommandLine(p.argv) << " >" << ShellQuote(p.log) << " 2>&1"
             << (last_here ? "\n" : " &\n");
      any = true;
    }
    if (!any) continue;
    if (h.name != ground) script << "wait\n";
    if (o_.print_commands) std::cout << script.str() << "\n";
    if (!o_.write_scripts.empty()) {
      const std::string path = o_.write_scripts + "/" + h.name + ".sh";
      std::ofstream(path) << script.str();
      fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                fs::perms::others_read | fs::perms::others_exec);
      std::cerr << "launcher: wrote " << path << "\n";
    }
  }
  return app::kExitOk;
}

// Links cut at mission times: the mission's epoch is the start command's.
void PlacedRun::CutLinks(const std::string& run_dir) {
  if (epoch_ == 0 && !cuts_.empty()) {
    epoch_ = StartEpoch(run_dir + "/gs_log.jsonl");
    if (epoch_ != 0) {
      const double e = static_cast<double>(epoch_) * 1e-9;
      for (const auto& c : cuts_) {
        link_events_.push_back({e + c.at_s / scenario_.time_scale, {c.host, false}});
        link_events_.push_back({e + (c.at_s + c.for_s) / scenario_.time_scale, {c.host, true}});
      }
      std::sort(link_events_.begin(), link_events_.end());
    }
  }
  const double now_unix = static_cast<double>(app::WallNowNs()) * 1e-9;
  while (!link_events_.empty() && link_events_.front().first <= now_unix) {
    const auto [host, up] = link_events_.front().second;
    link_events_.erase(link_events_.begin());
    std::string error;
    if (!lab_->SetLink(host, up, &error)) std::cerr << "launcher: " << error << "\n";
    const double t = (now_unix - static_cast<double>(epoch_) * 1e-9) * scenario_.time_scale;
    std::cout << "launcher: t=" << static_cast<int>(t) << " s host " << host << "'s link "
              << (up ? "up" : "down") << std::endl;
  }
}

int PlacedRun::RunOnLab(const std::vector<Placed>& procs) {
  std::string error;
  if (HoldsARun(run_dir_)) return app::kExitUsage;
  if (!app::MakeDirs(run_dir_, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  std::cout << "launcher: scenario " << scenario_.name << " on " << placement_.hosts.size()
            << " hosts of a laboratory network, discovery " << o_.discovery << ", run directory "
            << run_dir_ << std::endl;
  for (const auto& h : lab_->hosts()) {
    std::cout << "  host " << h.name << ": " << h.address << " (namespace " << h.ns << ")\n";
  }
  Supervisor sup;
  std::size_t gs_index = 0;
  for (const auto& p : procs) {
    ChildSpec spec;
    spec.name = p.name + " on " + p.host;
    spec.argv = lab_->Exec(p.host);
    spec.argv.insert(spec.argv.end(), p.argv.begin(), p.argv.end());
    spec.log_path = p.log;
    if (!sup.Spawn(spec, &error)) {
      std::cerr << "launcher: " << error << "\n";
      sup.StopAll(3.0);
      return app::kExitFailure;
    }
    gs_index = sup.children().size() - 1;
    std::cout << "launcher: started " << spec.name << " (pid " << sup.children().back().pid << ")"
              << std::endl;
  }
  SuperviseUntilGroundStationEnds(&sup, gs_index, [this] { CutLinks(run_dir_); });
  return LaunchExitCode(sup, gs_index, ReportExits(sup, run_dir_));
}

int PlacedRun::Run() {
  for (auto step :
       {&PlacedRun::LoadPlacement, &PlacedRun::ParseLinkCuts, &PlacedRun::FindAddresses}) {
    if (const int rc = (this->*step)(); rc != kGoOn) return rc;
  }
  Paths();
  const std::vector<Placed> procs = Processes();
  if (o_.print_commands || !o_.write_scripts.empty()) return WriteScripts(procs);
  if (!o_.netns) {
    std::cerr << "--hosts: give --print-commands or --write-scripts DIR (to run on those "
              << "hosts), or --netns (to run here on a laboratory network)\n";
    return app::kExitUsage;
  }
  return RunOnLab(procs);
}

}  // namespace

int RunPlaced(const Options& o, const mission::Scenario& scenario) {
  return PlacedRun(o, scenario).Run();
}

}  // namespace swarm::launch
