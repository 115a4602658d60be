// swarm_launch: starts a scenario's agents and the ground station on this host, shows
// progress, stops everything cleanly and reports how each process ended.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "placement.hpp"
#include "supervisor.hpp"
#include "swarm/app/command_line.hpp"
#include "swarm/app/process.hpp"
#include "swarm/netlab.hpp"

namespace {

namespace app = swarm::app;
namespace netlab = swarm::netlab;
namespace types = swarm::types;
namespace fs = std::filesystem;

struct Options {
  std::string scenario;
  int agents = 0;
  std::string run_dir;
  std::string until = "mission-complete";
  double timeout_s = 0.0;  // 0: the scenario's maximum duration at its time scale, plus a margin
  double start_delay_s = 2.0;
  int stagger_ms = -1;  // -1: 0 up to comms.full_rate_agents agents, 300 ms above
  double time_scale = 0.0;
  bool accept_faults = false;
  bool console = false;
  std::string bin_dir;
  bool print_commands = false;
  app::DdsOptions dds;
  // Across hosts (--hosts): where each process runs, how they discover one another, and, on
  // a laboratory network, what happens to the links.
  std::string hosts;
  std::string discovery = "multicast";
  std::string write_scripts;
  bool netns = false;
  std::vector<std::string> link_down;  // HOST:AT_S:FOR_S, mission seconds
};

// How each child ended, printed and written to run_dir/launch.json. @returns whether every
// one ended cleanly.
bool ReportExits(const swarm::launch::Supervisor& sup, const std::string& run_dir) {
  nlohmann::json report = nlohmann::json::array();
  bool all_clean = true;
  for (const auto& c : sup.children()) {
    std::cout << "  " << c.name << " (pid " << c.pid << "): " << c.Describe()
              << (c.Clean() ? "" : "  <-- not clean") << "\n";
    all_clean = all_clean && c.Clean();
    report.push_back({{"name", c.name},
                      {"pid", c.pid},
                      {"exit_code", c.exit_code},
                      {"signal", c.term_signal},
                      {"clean", c.Clean()}});
  }
  std::ofstream(run_dir + "/launch.json") << report.dump(2) << "\n";
  return all_clean;
}

// Waits for the ground station to end: tells of children that end early, stops the ground
// station on Ctrl-C (which ends the mission), and runs `each` every 50 ms. Then stops the rest.
void SuperviseUntilGroundStationEnds(swarm::launch::Supervisor* sup,
                                     std::size_t gs_index,
                                     const std::function<void()>& each) {
  bool stopping = false;
  while (sup->children()[gs_index].running) {
    for (std::size_t i : sup->Reap()) {
      if (i != gs_index) {
        std::cout << "launcher: " << sup->children()[i].name
                  << " ended early: " << sup->children()[i].Describe() << std::endl;
      }
    }
    if (each) each();
    if (app::StopRequested() && !stopping) {
      std::cout << "launcher: stop requested; stopping the ground station" << std::endl;
      sup->Stop(gs_index);
      stopping = true;
    }
    usleep(50 * 1000);
  }
  std::cout << "launcher: ground station ended (" << sup->children()[gs_index].Describe()
            << "); stopping the others" << std::endl;
  sup->StopAll(5.0);
}

// A run directory is never reused: true (and the reason on stderr) if it holds a run.
bool HoldsARun(const std::string& run_dir) {
  const std::string recorded = app::RecordedRunIn(run_dir);
  if (recorded.empty()) return false;
  std::cerr << run_dir << ": --run-dir: holds an earlier run (" << recorded
            << "); choose another directory (nothing was changed)\n";
  return true;
}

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

// Shared memory segments of processes killed with SIGKILL stay in /dev/shm and can stop later
// runs from matching; the Fast DDS tool removes those whose owner is gone.
void CleanStaleSharedMemory() {
  if (std::system("command -v fastdds >/dev/null 2>&1 && fastdds shm clean >/dev/null 2>&1") != 0) {
    std::cerr << "launcher: note: 'fastdds shm clean' unavailable; stale shared memory is not "
                 "cleaned (install fastdds-tools)\n";
  }
}

// A mission across hosts: the placement file says which host runs what. The commands are
// printed, written as a script per host, or (--netns) run on a laboratory network with a
// namespace per host.
int RunPlaced(const Options& o, const swarm::mission::Scenario& scenario) {
  namespace launch = swarm::launch;
  launch::Placement placement;
  try {
    placement = launch::LoadPlacement(o.hosts, scenario);
  } catch (const swarm::mission::ScenarioError& e) {
    for (const auto& p : e.problems()) std::cerr << p << "\n";
    std::cerr << o.hosts << ": " << e.problems().size() << " problem(s); placement rejected\n";
    return app::kExitUsage;
  }
  if (o.discovery == "server" && o.dds.static_discovery) {
    std::cerr << "--discovery server and --static-discovery do not mix: a discovery server "
              << "discovers endpoints itself (use --discovery multicast or unicast)\n";
    return app::kExitUsage;
  }
  if (o.discovery == "server" && placement.DiscoveryServers().empty()) {
    std::cerr << o.hosts << ": --discovery server: no host runs a discovery server (give one "
              << "discovery_server: 0)\n";
    return app::kExitUsage;
  }
  std::vector<LinkCut> cuts;
  for (const auto& spec : o.link_down) {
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
    const bool known = std::any_of(placement.hosts.begin(), placement.hosts.end(),
                                   [&](const auto& h) { return h.name == c.host; });
    if (!ok || !known || !(c.at_s >= 0.0) || !(c.for_s > 0.0)) {
      std::cerr << "--link-down: must be HOST:AT_S:FOR_S with a host of " << o.hosts
                << " and mission seconds (got '" << spec << "')\n";
      return app::kExitUsage;
    }
    cuts.push_back(c);
  }
  if (!cuts.empty() && !o.netns) {
    std::cerr << "--link-down needs --netns (a laboratory network)\n";
    return app::kExitUsage;
  }
  std::unique_ptr<netlab::NetLab> lab;
  std::map<std::string, std::string> address;  // host -> its address on the (lab) network
  std::string error;
  if (o.netns) {
    std::string why;
    if (!netlab::NetLab::Available(&why)) {
      std::cerr << "launcher: --netns: cannot build a laboratory network here: " << why << "\n";
      return 77;  // skipped, for ctest
    }
    std::vector<std::string> names;
    for (const auto& h : placement.hosts) names.push_back(h.name);
    lab = netlab::NetLab::Create(names, &error);
    if (!lab) {
      std::cerr << "launcher: " << error << "\n";
      return app::kExitFailure;
    }
    for (const auto& h : lab->hosts()) address[h.name] = h.address;
  } else {
    for (std::size_t k = 0; k < placement.hosts.size(); ++k) {
      const auto& h = placement.hosts[k];
      if (h.address.empty()) {
        std::cerr << o.hosts << ": hosts[" << k << "].address: required to place processes on "
                  << "host " << h.name << " (or run on a laboratory network with --netns)\n";
        return app::kExitUsage;
      }
      address[h.name] = h.address;
    }
  }
  // Absolute paths: each host runs its commands from wherever it is (the build and the
  // scenario must be at the same paths on every host).
  const std::string run_dir =
      fs::absolute(o.run_dir.empty() ? app::DefaultRunDir(scenario.name) : o.run_dir).string();
  const std::string scenario_path = fs::absolute(o.scenario).string();
  const std::string bin =
      o.bin_dir.empty() ? fs::read_symlink("/proc/self/exe").parent_path().string() : o.bin_dir;
  const double timeout_s =
      o.timeout_s > 0.0 ? o.timeout_s : 60.0 + 1.2 * scenario.max_duration_s / scenario.time_scale;
  // Every process of a host speaks on that host's address, and finds the others as the
  // discovery profile says.
  auto dds_for = [&](const std::string& host) {
    app::DdsOptions d = o.dds;
    d.transport = "lan";
    d.lan_interfaces = {address[host]};
    d.lan_peers.clear();
    d.discovery_servers.clear();
    if (o.discovery == "unicast") {
      for (const auto& h : placement.hosts) {
        if (h.name != host) d.lan_peers.push_back(address[h.name]);
      }
    } else if (o.discovery == "server") {
      for (const auto* h : placement.DiscoveryServers()) {
        d.discovery_servers.push_back(
            address[h->name] + ":" +
            std::to_string(launch::DiscoveryServerPort(*h->discovery_server)));
      }
    }
    return app::DdsArgs(d);
  };
  std::vector<Placed> procs;
  if (o.discovery == "server") {
    for (const auto* h : placement.DiscoveryServers()) {
      const int id = *h->discovery_server;
      procs.push_back({h->name,
                       "discovery server " + std::to_string(id),
                       {bin + "/swarm_discovery", "--id", std::to_string(id), "--listen",
                        address[h->name] + ":" + std::to_string(launch::DiscoveryServerPort(id)),
                        "--domain", std::to_string(o.dds.domain_id)},
                       run_dir + "/discovery_server_" + std::to_string(id) + ".log"});
    }
  }
  for (const auto& h : placement.hosts) {
    for (int id : h.agents) {
      app::AgentCommand agent;
      agent.bin_dir = bin;
      agent.id = static_cast<types::AgentId>(id);
      agent.scenario = scenario_path;
      agent.dds = dds_for(h.name);
      agent.time_scale = o.time_scale;
      agent.accept_faults = o.accept_faults;
      agent.clock_offset_ms = h.clock_offset_ms;
      procs.push_back({h.name, "agent " + std::to_string(id), agent.Argv(),
                       run_dir + "/agent_" + std::to_string(id) + ".log"});
    }
  }
  const launch::HostPlacement* ground = placement.GroundStation();
  app::GroundStationCommand gs;
  gs.bin_dir = bin;
  gs.scenario = scenario_path;
  gs.run_dir = run_dir;
  gs.face = app::GroundStationCommand::Face::kHeadless;
  gs.start_when_discovered = true;
  gs.until = o.until;
  gs.timeout_s = timeout_s;
  gs.dds = dds_for(ground->name);
  gs.time_scale = o.time_scale;
  procs.push_back({ground->name, "ground station", gs.Argv(), run_dir + "/gs.out"});

  if (o.print_commands || !o.write_scripts.empty()) {
    if (!o.write_scripts.empty() && !app::MakeDirs(o.write_scripts, &error)) {
      std::cerr << error << "\n";
      return app::kExitFailure;
    }
    for (const auto& h : placement.hosts) {
      std::ostringstream script;
      script << "#!/bin/sh\n# " << scenario.name << " on host " << h.name << " (" << address[h.name]
             << "), discovery " << o.discovery << "; made by swarm_launch\n"
             << "trap 'kill 0' INT TERM\n"
             << "mkdir -p " << ShellQuote(run_dir) << "\n";
      bool any = false;
      for (const auto& p : procs) {
        if (p.host != h.name) continue;
        const bool last_here = &p == &procs.back();
        script << CommandLine(p.argv) << " >" << ShellQuote(p.log) << " 2>&1"
               << (last_here ? "\n" : " &\n");
        any = true;
      }
      if (!any) continue;
      if (h.name != ground->name) script << "wait\n";
      if (o.print_commands) std::cout << script.str() << "\n";
      if (!o.write_scripts.empty()) {
        const std::string path = o.write_scripts + "/" + h.name + ".sh";
        std::ofstream(path) << script.str();
        fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
        std::cerr << "launcher: wrote " << path << "\n";
      }
    }
    return app::kExitOk;
  }
  if (!o.netns) {
    std::cerr << "--hosts: give --print-commands or --write-scripts DIR (to run on those "
              << "hosts), or --netns (to run here on a laboratory network)\n";
    return app::kExitUsage;
  }
  if (HoldsARun(run_dir)) return app::kExitUsage;
  if (!app::MakeDirs(run_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  std::cout << "launcher: scenario " << scenario.name << " on " << placement.hosts.size()
            << " hosts of a laboratory network, discovery " << o.discovery << ", run directory "
            << run_dir << std::endl;
  for (const auto& h : lab->hosts()) {
    std::cout << "  host " << h.name << ": " << h.address << " (namespace " << h.ns << ")\n";
  }
  swarm::launch::Supervisor sup;
  std::size_t gs_index = 0;
  for (const auto& p : procs) {
    swarm::launch::ChildSpec spec;
    spec.name = p.name + " on " + p.host;
    spec.argv = lab->Exec(p.host);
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
  // Links cut at mission times: the mission's epoch is the start command's.
  std::int64_t epoch = 0;
  std::vector<std::pair<double, std::pair<std::string, bool>>> link_events;  // unix s
  SuperviseUntilGroundStationEnds(&sup, gs_index, [&] {
    if (epoch == 0 && !cuts.empty()) {
      epoch = StartEpoch(run_dir + "/gs_log.jsonl");
      if (epoch != 0) {
        const double e = static_cast<double>(epoch) * 1e-9;
        for (const auto& c : cuts) {
          link_events.push_back({e + c.at_s / scenario.time_scale, {c.host, false}});
          link_events.push_back({e + (c.at_s + c.for_s) / scenario.time_scale, {c.host, true}});
        }
        std::sort(link_events.begin(), link_events.end());
      }
    }
    const double now_unix = static_cast<double>(app::WallNowNs()) * 1e-9;
    while (!link_events.empty() && link_events.front().first <= now_unix) {
      const auto [host, up] = link_events.front().second;
      link_events.erase(link_events.begin());
      if (!lab->SetLink(host, up, &error)) std::cerr << "launcher: " << error << "\n";
      const double t = (now_unix - static_cast<double>(epoch) * 1e-9) * scenario.time_scale;
      std::cout << "launcher: t=" << static_cast<int>(t) << " s host " << host << "'s link "
                << (up ? "up" : "down") << std::endl;
    }
  });
  const bool all_clean = ReportExits(sup, run_dir);
  const int gs_code = sup.children()[gs_index].exit_code;
  if (gs_code > 0) return gs_code;
  return all_clean ? app::kExitOk : app::kExitFailure;
}

// The first `count` agents of the scenario, each with its command line and log.
std::vector<swarm::launch::ChildSpec> AgentSpecs(const Options& o,
                                                 const swarm::mission::Scenario& scenario,
                                                 std::size_t count,
                                                 const std::string& bin,
                                                 const std::string& run_dir,
                                                 std::int64_t epoch) {
  const auto dds = app::DdsArgs(o.dds);
  std::vector<swarm::launch::ChildSpec> specs;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& a = scenario.agents[i];
    app::AgentCommand agent;
    agent.bin_dir = bin;
    agent.id = a.id;
    agent.scenario = o.scenario;
    // With a console, the operator starts the mission: the agents wait for the start.
    if (!o.console) agent.epoch_unix_ns = epoch;
    agent.dds = dds;
    agent.time_scale = o.time_scale;
    agent.accept_faults = o.accept_faults;
    swarm::launch::ChildSpec s;
    s.name = "agent " + std::to_string(a.id);
    s.argv = agent.Argv();
    s.log_path = run_dir + "/agent_" + std::to_string(a.id) + ".log";
    specs.push_back(s);
  }
  return specs;
}

// The ground station's command line: the console, or headless until the mission is complete
// (or every agent started is discovered, for a part of the swarm).
app::GroundStationCommand StationCommand(const Options& o,
                                         const swarm::mission::Scenario& scenario,
                                         std::size_t count,
                                         const std::string& bin,
                                         const std::string& run_dir,
                                         std::int64_t epoch,
                                         double timeout_s) {
  app::GroundStationCommand station;
  station.bin_dir = bin;
  station.scenario = o.scenario;
  station.run_dir = run_dir;
  station.dds = app::DdsArgs(o.dds);
  station.time_scale = o.time_scale;
  if (o.console) {
    station.face = app::GroundStationCommand::Face::kConsole;
    station.allow_faults = o.accept_faults;
  } else {
    station.until =
        count == scenario.agents.size() ? o.until : "discovered>=" + std::to_string(count);
    station.timeout_s = timeout_s;
    station.epoch_unix_ns = epoch;
  }
  return station;
}

// Each agent started (stagger_ms apart); on a failure the ones started are stopped.
bool StartAgents(const std::vector<swarm::launch::ChildSpec>& specs,
                 int stagger_ms,
                 swarm::launch::Supervisor* sup) {
  std::string error;
  for (const auto& s : specs) {
    if (stagger_ms > 0 && !sup->children().empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(stagger_ms));
    }
    if (!sup->Spawn(s, &error)) {
      std::cerr << "launcher: " << error << "\n";
      sup->StopAll(3.0);
      return false;
    }
    std::cout << "launcher: started " << s.name << " (pid " << sup->children().back().pid
              << ", log " << s.log_path << ")" << std::endl;
  }
  return true;
}

// The console needs the terminal: it runs in the launcher's (foreground) process group, not
// the agents' group, and the launcher waits for it, then stops the agents. @returns its status.
int RunConsole(swarm::launch::ChildSpec gs,
               swarm::launch::Supervisor* sup,
               const std::string& run_dir) {
  std::cout << "launcher: agents wait for the start command: press s in the console" << std::endl;
  std::vector<char*> args;  // built before the fork, as the child may not allocate
  for (auto& a : gs.argv) args.push_back(a.data());
  args.push_back(nullptr);
  const std::string cannot_start = "launcher: cannot start " + gs.argv[0];
  const pid_t pid = fork();
  if (pid == 0) {
    execv(args[0], args.data());
    std::perror(cannot_start.c_str());
    _exit(127);
  }
  int st = 0;
  while (pid > 0 && waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  std::cout << "launcher: console ended; stopping the agents" << std::endl;
  sup->StopAll(5.0);
  for (const auto& c : sup->children()) {
    std::cout << "  " << c.name << " (pid " << c.pid << "): " << c.Describe() << "\n";
  }
  if (fs::exists(run_dir + "/report.html")) {
    std::cout << "launcher: mission report: " << run_dir << "/report.html" << std::endl;
  }
  CleanStaleSharedMemory();
  return pid > 0 && WIFEXITED(st) ? WEXITSTATUS(st) : app::kExitFailure;
}

// One host: the commands, the run directory, the agents, then the ground station supervised
// to its end and every exit reported. Over 80 lines as one sequence of steps, each a call or a
// line of progress output; the pieces are the functions above.
int Run(const Options& o) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(o.scenario, &scenario)) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario.time_scale = o.time_scale;
  if (!o.hosts.empty()) return RunPlaced(o, scenario);
  if (o.agents > static_cast<int>(scenario.agents.size())) {
    std::cerr << "--agents: the scenario lists " << scenario.agents.size() << " agents (got "
              << o.agents << ")\n";
    return app::kExitUsage;
  }
  const std::size_t count =
      o.agents > 0 ? static_cast<std::size_t>(o.agents) : scenario.agents.size();
  const std::string run_dir = o.run_dir.empty() ? app::DefaultRunDir(scenario.name) : o.run_dir;
  const std::string bin =
      o.bin_dir.empty() ? fs::read_symlink("/proc/self/exe").parent_path().string() : o.bin_dir;
  // A large swarm's processes start apart: 50 agents started at once on a 2-core machine never
  // finished discovering one another (docs/benchmarks.md), 300 ms apart they did.
  const int stagger_ms = o.stagger_ms >= 0 ? o.stagger_ms
                         : count > static_cast<std::size_t>(scenario.comms.full_rate_agents) ? 300
                                                                                             : 0;
  const double starting_s = 1e-3 * stagger_ms * static_cast<double>(count);
  // Mission time 0 a moment after the last start, so every process is up and discovered then.
  const std::int64_t epoch =
      app::WallNowNs() + static_cast<std::int64_t>((o.start_delay_s + starting_s) * 1e9);
  const double timeout_s = o.timeout_s > 0.0
                               ? o.timeout_s
                               : o.start_delay_s + starting_s + 30.0 +
                                     1.2 * scenario.max_duration_s / scenario.time_scale;
  const std::vector<swarm::launch::ChildSpec> specs =
      AgentSpecs(o, scenario, count, bin, run_dir, epoch);
  const app::GroundStationCommand station =
      StationCommand(o, scenario, count, bin, run_dir, epoch, timeout_s);
  swarm::launch::ChildSpec gs;
  gs.name = "ground station";
  gs.argv = station.Argv();

  if (o.print_commands) {
    for (const auto& s : specs) {
      for (const auto& a : s.argv) std::cout << a << " ";
      std::cout << "\n";
    }
    for (const auto& a : gs.argv) std::cout << a << " ";
    std::cout << "\n";
    return app::kExitOk;
  }

  std::string error;
  if (HoldsARun(run_dir)) return app::kExitUsage;
  if (!app::MakeDirs(run_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  CleanStaleSharedMemory();
  std::cout << "launcher: scenario " << scenario.name << " (" << o.scenario << "), " << count
            << " agents, domain " << o.dds.domain_id << ", transport " << o.dds.transport
            << ", run directory " << run_dir << std::endl;

  if (stagger_ms > 0) {
    std::cout << "launcher: agents start " << stagger_ms << " ms apart; mission time 0 in "
              << o.start_delay_s + starting_s << " s" << std::endl;
  }
  swarm::launch::Supervisor sup;
  if (!StartAgents(specs, stagger_ms, &sup)) return app::kExitFailure;
  if (o.console) return RunConsole(gs, &sup, run_dir);
  if (!sup.Spawn(gs, &error)) {
    std::cerr << "launcher: " << error << "\n";
    sup.StopAll(3.0);
    return app::kExitFailure;
  }
  const std::size_t gs_index = sup.children().size() - 1;
  std::cout << "launcher: started the ground station (pid " << sup.children().back().pid
            << "); waiting for: " << station.until << std::endl;

  SuperviseUntilGroundStationEnds(&sup, gs_index, nullptr);

  std::cout << "launcher: exit status of every process\n";
  const bool all_clean = ReportExits(sup, run_dir);
  if (fs::exists(run_dir + "/report.html")) {
    std::cout << "launcher: mission report: " << run_dir << "/report.html" << std::endl;
  }
  CleanStaleSharedMemory();
  const int gs_code = sup.children()[gs_index].exit_code;
  if (gs_code > 0) return gs_code;
  return all_clean ? app::kExitOk : app::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"swarmsar launcher: a scenario's agents and the ground station on this host"};
  Options o;
  cli.add_option("--scenario", o.scenario, "scenario file (YAML)")->required();
  cli.add_option("--agents", o.agents, "launch only the first N agents of the scenario")
      ->check(CLI::PositiveNumber);
  cli.add_option("--run-dir", o.run_dir, "run directory (default runs/<scenario>-<time>)");
  cli.add_option("--until", o.until, "ground-station exit condition (see swarm_gs --help)");
  cli.add_option("--timeout", o.timeout_s,
                 "give up after SECONDS (default: the scenario's max_duration_s at its time "
                 "scale, plus a margin)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--start-delay", o.start_delay_s,
                 "wall seconds from the last agent's start to mission time 0 (processes start "
                 "and discover)")
      ->check(CLI::Range(0.0, 60.0));
  cli.add_option("--stagger-ms", o.stagger_ms,
                 "milliseconds between agent starts (default: 0 up to the scenario's "
                 "comms.full_rate_agents agents, 300 above)")
      ->check(CLI::Range(0, 10000));
  cli.add_flag("--accept-faults", o.accept_faults,
               "start the agents honouring fault injection (swarm_faults inject)");
  cli.add_option("--time-scale", o.time_scale,
                 "mission seconds per wall second for every process (default: the scenario's)")
      ->check(CLI::Range(types::kMinTimeScale, types::kMaxTimeScale));
  cli.add_flag("--console", o.console,
               "run the operator console in this terminal; the agents wait on the ground for "
               "its start command (s)");
  cli.add_option("--bin-dir", o.bin_dir, "where swarm_agent and swarm_gs are (default: here)");
  cli.add_flag("--print-commands", o.print_commands,
               "print the command of every process instead of running them (for other hosts)");
  app::AddDdsOptions(&cli, &o.dds);
  cli.add_option("--hosts", o.hosts,
                 "placement file: which host runs which agents, the ground station and "
                 "discovery servers (docs/deployment.md); with --print-commands or "
                 "--write-scripts, or --netns");
  cli.add_option("--discovery", o.discovery,
                 "with --hosts: multicast (default), unicast (every host is a listed peer) or "
                 "server (through the placement's discovery servers)")
      ->check(CLI::IsMember({"multicast", "unicast", "server"}));
  cli.add_option("--write-scripts", o.write_scripts,
                 "with --hosts: write DIR/<host>.sh, the commands each host runs");
  cli.add_flag("--netns", o.netns,
               "with --hosts: run every host here, in a network namespace of its own on a "
               "private bridge (root; nothing touches this machine's interfaces)");
  cli.add_option("--link-down", o.link_down,
                 "with --netns: HOST:AT_S:FOR_S takes that host's link down at mission time "
                 "AT_S for FOR_S mission seconds (repeatable)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : app::kExitUsage;
  }
  return Run(o);
}
