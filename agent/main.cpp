// swarm_agent: one process per drone. It flies its simulated airframe in the scenario's world
// on mission time, driven by its brain (coordination, planning, guidance, control), and talks
// to the swarm and the ground station over DDS: state (its heartbeat), election, allocation,
// coverage, detections and rescue tasks. Everything it decides is in swarm::brain, its edge
// (DDS in and out, the clock, the checks across samples) is swarm::agent::AgentNode; this file
// parses the command line, sets up signals and logs, and drives the node's loop.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "agent_node.hpp"

namespace {

namespace app = swarm::app;
namespace comms = swarm::comms;

// How late the kernel may wake this process' threads: the loop steps physics to the clock, so
// a late wake costs nothing, and timers of many agents on one host expire together. At 50
// agents on the 2-core bench machine, 2.4 % to 2.0 % of a core per agent.
constexpr double kTimerSlackS = 0.002;

struct Options {
  swarm::agent::AgentOptions agent;
  std::string log_level = "info";
  double clock_offset_ms = 0.0;
};

int Run(const Options& o) {
  int code = app::kExitFailure;
  auto node = swarm::agent::AgentNode::Init(o.agent, &code);
  if (!node) return code;
  while (!app::StopRequested()) {
    const double now_s = app::MonotonicNowS();
    if (auto leave = node->Step(now_s)) return *leave;
    app::SleepUntil(node->NextStepS(now_s));
  }
  return node->Shutdown();
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  app::SetTimerSlack(kTimerSlackS);  // before any thread: every DDS thread inherits it
  CLI::App cli{"swarmsar agent: one process per drone"};
  Options o;
  cli.add_option("--id", o.agent.id, "agent id, as listed in the scenario")
      ->required()
      ->check(CLI::Range(1, comms::kMaxAgentId));
  cli.add_option("--scenario", o.agent.scenario, "scenario file (YAML)")->required();
  auto* epoch = cli.add_option("--epoch-unix-ns", o.agent.epoch_unix_ns,
                               "wall-clock instant of mission time 0 (default: now)");
  cli.add_option("--time-scale", o.agent.time_scale,
                 "mission seconds per wall second (default: the scenario's); every process of "
                 "a mission must use the same")
      ->check(CLI::Range(swarm::types::kMinTimeScale, swarm::types::kMaxTimeScale));
  cli.add_flag("--wait-start", o.agent.wait_start,
               "wait on the ground for the operator's start command (swarm/command), which "
               "sets the mission epoch and time scale")
      ->excludes(epoch);
  cli.add_flag("--accept-faults", o.agent.accept_faults,
               "honour fault injection on swarm/fault (for test campaigns; off by default)");
  cli.add_option("--clock-offset-ms", o.clock_offset_ms,
                 "run this process' wall clock that far ahead of the host's (tests of hosts "
                 "whose clocks disagree)")
      ->check(CLI::Range(-60000.0, 60000.0));
  cli.add_option("--log-level", o.log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app::AddDdsOptions(&cli, &o.agent.dds);
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  spdlog::set_pattern("%H:%M:%S.%e [agent " + std::to_string(o.agent.id) + "] %^%l%$ %v");
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  if (o.clock_offset_ms != 0.0) {
    app::SetWallClockOffsetNs(static_cast<std::int64_t>(o.clock_offset_ms * 1e6));
    spdlog::warn("this agent's clock runs {} ms ahead of the host's (--clock-offset-ms)",
                 o.clock_offset_ms);
  }
  return Run(o);
}
