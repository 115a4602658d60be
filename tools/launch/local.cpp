// One host's mission (swarm_launch without --hosts): see local.hpp.
#include "local.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "supervise.hpp"
#include "swarm/app/command_line.hpp"

namespace swarm::launch {

namespace {

namespace fs = std::filesystem;

// The first `count` agents of the scenario, each with its command line and log.
std::vector<ChildSpec> AgentSpecs(const Options& o,
                                  const mission::Scenario& scenario,
                                  std::size_t count,
                                  const std::string& bin,
                                  const std::string& run_dir,
                                  std::int64_t epoch) {
  const auto dds = app::DdsArgs(o.dds);
  std::vector<ChildSpec> specs;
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
    ChildSpec s;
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
                                         const mission::Scenario& scenario,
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
bool StartAgents(const std::vector<ChildSpec>& specs, int stagger_ms, Supervisor* sup) {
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
int RunConsole(ChildSpec gs, Supervisor* sup, const std::string& run_dir) {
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

// Headless: the ground station started after the agents, supervised to its end, then every
// exit reported. @returns the launch's exit code.
int RunHeadless(const ChildSpec& gs,
                const std::string& until,
                Supervisor* sup,
                const std::string& run_dir) {
  std::string error;
  if (!sup->Spawn(gs, &error)) {
    std::cerr << "launcher: " << error << "\n";
    sup->StopAll(3.0);
    return app::kExitFailure;
  }
  const std::size_t gs_index = sup->children().size() - 1;
  std::cout << "launcher: started the ground station (pid " << sup->children().back().pid
            << "); waiting for: " << until << std::endl;
  SuperviseUntilGroundStationEnds(sup, gs_index, nullptr);
  std::cout << "launcher: exit status of every process\n";
  const bool all_clean = ReportExits(*sup, run_dir);
  if (fs::exists(run_dir + "/report.html")) {
    std::cout << "launcher: mission report: " << run_dir << "/report.html" << std::endl;
  }
  CleanStaleSharedMemory();
  return LaunchExitCode(*sup, gs_index, all_clean);
}

// --print-commands: every process' command, one per line, instead of running them.
int PrintCommands(const std::vector<ChildSpec>& specs, const ChildSpec& gs) {
  for (const auto& s : specs) {
    for (const auto& a : s.argv) std::cout << a << " ";
    std::cout << "\n";
  }
  for (const auto& a : gs.argv) std::cout << a << " ";
  std::cout << "\n";
  return app::kExitOk;
}

}  // namespace

// One host: the commands, the run directory, the agents, then the ground station supervised
// to its end and every exit reported.
int RunLocal(const Options& o, const mission::Scenario& scenario) {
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
  const std::vector<ChildSpec> specs = AgentSpecs(o, scenario, count, bin, run_dir, epoch);
  const app::GroundStationCommand station =
      StationCommand(o, scenario, count, bin, run_dir, epoch, timeout_s);
  ChildSpec gs;
  gs.name = "ground station";
  gs.argv = station.Argv();

  if (o.print_commands) return PrintCommands(specs, gs);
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
  Supervisor sup;
  if (!StartAgents(specs, stagger_ms, &sup)) return app::kExitFailure;
  if (o.console) return RunConsole(gs, &sup, run_dir);
  return RunHeadless(gs, station.until, &sup, run_dir);
}

}  // namespace swarm::launch
