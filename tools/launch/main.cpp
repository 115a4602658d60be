// swarm_launch: starts a scenario's agents and the ground station on this host, shows
// progress, stops everything cleanly and reports how each process ended.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "supervisor.hpp"
#include "swarm/app/process.hpp"

namespace {

namespace app = swarm::app;
namespace fs = std::filesystem;

struct Options {
  std::string scenario;
  int agents = 0;
  std::string run_dir;
  std::string until = "mission-complete";
  double timeout_s = 0.0;  // 0: the scenario's maximum duration at its time scale, plus a margin
  double start_delay_s = 2.0;
  double time_scale = 0.0;
  bool accept_faults = false;
  bool console = false;
  std::string bin_dir;
  bool print_commands = false;
  app::DdsOptions dds;
};

// Shared memory segments of processes killed with SIGKILL stay in /dev/shm and can stop later
// runs from matching; the Fast DDS tool removes those whose owner is gone.
void CleanStaleSharedMemory() {
  if (std::system("command -v fastdds >/dev/null 2>&1 && fastdds shm clean >/dev/null 2>&1") != 0) {
    std::cerr << "launcher: note: 'fastdds shm clean' unavailable; stale shared memory is not "
                 "cleaned (install fastdds-tools)\n";
  }
}

int Run(const Options& o) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(o.scenario, &scenario)) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario.time_scale = o.time_scale;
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
  // Mission time 0 a moment from now, so every process is up and discovered when it starts.
  const std::string epoch =
      std::to_string(app::WallNowNs() + static_cast<std::int64_t>(o.start_delay_s * 1e9));
  const double timeout_s =
      o.timeout_s > 0.0
          ? o.timeout_s
          : o.start_delay_s + 30.0 + 1.2 * scenario.max_duration_s / scenario.time_scale;
  auto dds = app::DdsArgs(o.dds);
  if (o.time_scale > 0.0) dds.insert(dds.end(), {"--time-scale", std::to_string(o.time_scale)});

  std::vector<swarm::launch::ChildSpec> specs;
  for (std::size_t i = 0; i < count; ++i) {
    const auto& a = scenario.agents[i];
    swarm::launch::ChildSpec s;
    s.name = "agent " + std::to_string(a.id);
    s.argv = {bin + "/swarm_agent", "--id", std::to_string(a.id), "--scenario", o.scenario};
    if (o.console) {
      s.argv.push_back("--wait-start");  // the operator starts the mission from the console
    } else {
      s.argv.insert(s.argv.end(), {"--epoch-unix-ns", epoch});
    }
    s.argv.insert(s.argv.end(), dds.begin(), dds.end());
    if (o.accept_faults) s.argv.push_back("--accept-faults");
    s.log_path = run_dir + "/agent_" + std::to_string(a.id) + ".log";
    specs.push_back(s);
  }
  swarm::launch::ChildSpec gs;
  gs.name = "ground station";
  gs.argv = {bin + "/swarm_gs",
             "--scenario",
             o.scenario,
             "--run-dir",
             run_dir,
             "--until",
             count == scenario.agents.size() ? o.until : "discovered>=" + std::to_string(count),
             "--timeout",
             std::to_string(timeout_s),
             "--epoch-unix-ns",
             epoch};
  if (o.console) {
    gs.argv = {bin + "/swarm_gs", "--scenario", o.scenario, "--run-dir", run_dir, "--console"};
    if (o.accept_faults) gs.argv.push_back("--allow-faults");
  }
  gs.argv.insert(gs.argv.end(), dds.begin(), dds.end());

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
  if (const std::string recorded = app::RecordedRunIn(run_dir); !recorded.empty()) {
    std::cerr << run_dir << ": --run-dir: holds an earlier run (" << recorded
              << "); choose another directory (nothing was changed)\n";
    return app::kExitUsage;
  }
  if (!app::MakeDirs(run_dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  CleanStaleSharedMemory();
  std::cout << "launcher: scenario " << scenario.name << " (" << o.scenario << "), " << count
            << " agents, domain " << o.dds.domain_id << ", transport " << o.dds.transport
            << ", run directory " << run_dir << std::endl;

  swarm::launch::Supervisor sup;
  for (const auto& s : specs) {
    if (!sup.Spawn(s, &error)) {
      std::cerr << "launcher: " << error << "\n";
      sup.StopAll(3.0);
      return app::kExitFailure;
    }
    std::cout << "launcher: started " << s.name << " (pid " << sup.children().back().pid << ", log "
              << s.log_path << ")" << std::endl;
  }
  if (o.console) {
    // The console needs the terminal: it runs in the launcher's (foreground) process group,
    // not the agents' group, and the launcher waits for it.
    std::cout << "launcher: agents wait for the start command: press s in the console" << std::endl;
    const pid_t pid = fork();
    if (pid == 0) {
      std::vector<char*> args;
      for (auto& a : gs.argv) args.push_back(a.data());
      args.push_back(nullptr);
      execv(args[0], args.data());
      std::perror(("launcher: cannot start " + gs.argv[0]).c_str());
      _exit(127);
    }
    int st = 0;
    while (pid > 0 && waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    std::cout << "launcher: console ended; stopping the agents" << std::endl;
    sup.StopAll(5.0);
    for (const auto& c : sup.children()) {
      std::cout << "  " << c.name << " (pid " << c.pid << "): " << c.Describe() << "\n";
    }
    if (fs::exists(run_dir + "/report.html")) {
      std::cout << "launcher: mission report: " << run_dir << "/report.html" << std::endl;
    }
    CleanStaleSharedMemory();
    return pid > 0 && WIFEXITED(st) ? WEXITSTATUS(st) : app::kExitFailure;
  }
  if (!sup.Spawn(gs, &error)) {
    std::cerr << "launcher: " << error << "\n";
    sup.StopAll(3.0);
    return app::kExitFailure;
  }
  const std::size_t gs_index = sup.children().size() - 1;
  std::cout << "launcher: started the ground station (pid " << sup.children().back().pid
            << "); waiting for: " << gs.argv[6] << std::endl;

  bool stopping = false;
  while (sup.children()[gs_index].running) {
    for (std::size_t i : sup.Reap()) {
      if (i != gs_index) {
        std::cout << "launcher: " << sup.children()[i].name
                  << " ended early: " << sup.children()[i].Describe() << std::endl;
      }
    }
    if (app::StopRequested() && !stopping) {
      std::cout << "launcher: stop requested; stopping the ground station" << std::endl;
      sup.Stop(gs_index);
      stopping = true;
    }
    usleep(50 * 1000);
  }
  std::cout << "launcher: ground station ended (" << sup.children()[gs_index].Describe()
            << "); stopping the agents" << std::endl;
  sup.StopAll(5.0);

  nlohmann::json report = nlohmann::json::array();
  std::cout << "launcher: exit status of every process\n";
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
                 "wall seconds from launch to mission time 0 (processes start and discover)")
      ->check(CLI::Range(0.0, 60.0));
  cli.add_flag("--accept-faults", o.accept_faults,
               "start the agents honouring fault injection (swarm_faults inject)");
  cli.add_option("--time-scale", o.time_scale,
                 "mission seconds per wall second for every process (default: the scenario's)")
      ->check(CLI::Range(0.01, 1000.0));
  cli.add_flag("--console", o.console,
               "run the operator console in this terminal; the agents wait on the ground for "
               "its start command (s)");
  cli.add_option("--bin-dir", o.bin_dir, "where swarm_agent and swarm_gs are (default: here)");
  cli.add_flag("--print-commands", o.print_commands,
               "print the command of every process instead of running them (for other hosts)");
  app::AddDdsOptions(&cli, &o.dds);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : app::kExitUsage;
  }
  return Run(o);
}
