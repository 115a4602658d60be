// swarm_launch: starts a scenario's agents and the ground station on this host (local.hpp), or
// places them across hosts (placed.hpp), shows progress, stops everything cleanly and reports
// how each process ended.
#include <CLI/CLI.hpp>

#include "local.hpp"
#include "options.hpp"
#include "placed.hpp"
#include "swarm/app/process.hpp"

namespace {

namespace app = swarm::app;
namespace types = swarm::types;
using swarm::launch::Options;

int Run(const Options& o) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(o.scenario, &scenario)) return app::kExitUsage;
  if (o.time_scale > 0.0) scenario.time_scale = o.time_scale;
  return o.hosts.empty() ? swarm::launch::RunLocal(o, scenario)
                         : swarm::launch::RunPlaced(o, scenario);
}

void AddOptions(CLI::App* cli, Options* o) {
  cli->add_option("--scenario", o->scenario, "scenario file (YAML)")->required();
  cli->add_option("--agents", o->agents, "launch only the first N agents of the scenario")
      ->check(CLI::PositiveNumber);
  cli->add_option("--run-dir", o->run_dir, "run directory (default runs/<scenario>-<time>)");
  cli->add_option("--until", o->until, "ground-station exit condition (see swarm_gs --help)");
  cli->add_option("--timeout", o->timeout_s,
                  "give up after SECONDS (default: the scenario's max_duration_s at its time "
                  "scale, plus a margin)")
      ->check(CLI::PositiveNumber);
  cli->add_option("--start-delay", o->start_delay_s,
                  "wall seconds from the last agent's start to mission time 0 (processes start "
                  "and discover)")
      ->check(CLI::Range(0.0, 60.0));
  cli->add_option("--stagger-ms", o->stagger_ms,
                  "milliseconds between agent starts (default: 0 up to the scenario's "
                  "comms.full_rate_agents agents, 300 above)")
      ->check(CLI::Range(0, 10000));
  cli->add_flag("--accept-faults", o->accept_faults,
                "start the agents honouring fault injection (swarm_faults inject)");
  cli->add_option("--time-scale", o->time_scale,
                  "mission seconds per wall second for every process (default: the scenario's)")
      ->check(CLI::Range(types::kMinTimeScale, types::kMaxTimeScale));
  cli->add_flag("--console", o->console,
                "run the operator console in this terminal; the agents wait on the ground for "
                "its start command (s)");
  cli->add_option("--bin-dir", o->bin_dir, "where swarm_agent and swarm_gs are (default: here)");
  cli->add_flag("--print-commands", o->print_commands,
                "print the command of every process instead of running them (for other hosts)");
  app::AddDdsOptions(cli, &o->dds);
  cli->add_option("--hosts", o->hosts,
                  "placement file: which host runs which agents, the ground station and "
                  "discovery servers (docs/deployment.md); with --print-commands or "
                  "--write-scripts, or --netns");
  cli->add_option("--discovery", o->discovery,
                  "with --hosts: multicast (default), unicast (every host is a listed peer) or "
                  "server (through the placement's discovery servers)")
      ->check(CLI::IsMember({"multicast", "unicast", "server"}));
  cli->add_option("--write-scripts", o->write_scripts,
                  "with --hosts: write DIR/<host>.sh, the commands each host runs");
  cli->add_flag("--netns", o->netns,
                "with --hosts: run every host here, in a network namespace of its own on a "
                "private bridge (root; nothing touches this machine's interfaces)");
  cli->add_option("--link-down", o->link_down,
                  "with --netns: HOST:AT_S:FOR_S takes that host's link down at mission time "
                  "AT_S for FOR_S mission seconds (repeatable)");
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"swarmsar launcher: a scenario's agents and the ground station on this host"};
  Options o;
  AddOptions(&cli, &o);
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  return Run(o);
}
