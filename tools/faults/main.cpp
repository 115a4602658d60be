// swarm_faults: the fault-injection harness.
// - `sim` runs a campaign file over many seeds in deterministic simulation, checks the swarm's
//   invariants and measures its recovery; every failing seed comes with the command that
//   replays it exactly.
// - `fuzz` flies random valid scenarios (areas, bases, survivors, terrain, wind, strategies) in
//   deterministic simulation and judges each mission; every failing one is written out with
//   the command that replays it.
// - `inject` publishes one fault on swarm/fault until its target answers (every agent, target
//   0); only agents started with --accept-faults (or flying a scenario with
//   fault_injection: true) honour it, the others refuse it.
//   swarm_faults inject --scenario FILE --target ID --kind motor --index 2 --magnitude 0 --at 60
//   `--kind kill` instead signals the agent's process on this host (SIGKILL, or --signal):
//   the silent failure, which no agent announces and none can refuse.
#include <csignal>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <set>

#include <CLI/CLI.hpp>

#include "fuzz.hpp"
#include "kill.hpp"
#include "live.hpp"
#include "sim.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/pubsub.hpp"

namespace {

namespace app = swarm::app;
namespace comms = swarm::comms;
namespace types = swarm::types;

const std::map<std::string, types::FaultKind> kKinds = {
    {"motor", types::FaultKind::kMotor},
    {"battery_drain", types::FaultKind::kBatteryDrain},
    {"sensor_noise", types::FaultKind::kSensorNoise},
    {"comms_mute", types::FaultKind::kCommsMute},
    {"crash", types::FaultKind::kCrash}};

struct InjectOptions {
  std::string scenario;
  int target = 0;
  std::string kind;
  int index = 0;
  double magnitude = 0.0, at_s = 0.0, duration_s = 0.0, timeout_s = 30.0;
  int signal = SIGKILL;  ///< --kind kill
  app::DdsOptions dds;
};

// Answers to one fault on swarm/command_ack (agents answer a fault under its id), by agent.
struct FaultAnswers {
  std::mutex mutex;
  std::map<types::AgentId, types::CommandAck> by_agent;
};

// The fault the options describe, under a random id.
types::FaultCommand FaultOf(const InjectOptions& io) {
  types::FaultCommand f;
  f.target_id = static_cast<types::AgentId>(io.target);
  f.fault_id = std::random_device{}() | (static_cast<std::uint64_t>(std::random_device{}()) << 32);
  f.kind = kKinds.at(io.kind);
  f.index = static_cast<std::uint16_t>(io.index);
  f.magnitude = io.magnitude;
  f.start_mission_s = io.at_s;
  f.duration_s = io.duration_s;
  return f;
}

// Each answer printed, each agent that never answered said. @returns 0 when all answered.
int ReportAnswers(FaultAnswers* answers,
                  const std::set<types::AgentId>& expected,
                  double timeout_s) {
  std::lock_guard<std::mutex> lock(answers->mutex);
  for (const auto& [id, a] : answers->by_agent) {
    std::cout << "agent " << id << ": " << (a.accepted ? "accepted" : "refused: " + a.reason)
              << std::endl;
  }
  int silent = 0;
  for (const auto id : expected) {
    if (answers->by_agent.count(id)) continue;
    std::cerr << "agent " << id << ": no answer within " << timeout_s << " s\n";
    ++silent;
  }
  return silent == 0 ? app::kExitOk : app::kExitFailure;
}

// Publishes one fault and waits for the answer of its target (of every agent, target 0),
// sending it again each second: swarm/fault is volatile, so a fault written before an agent's
// reader matched would never reach it. Agents take a fault id once and answer repeats again.
// Exit 0: every target answered (a refusal is printed); 1: some never answered.
int Inject(const InjectOptions& io) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(io.scenario, &scenario)) return app::kExitUsage;
  if (io.target != 0 && scenario.FindAgent(static_cast<types::AgentId>(io.target)) == nullptr) {
    std::cerr << io.scenario << ": agents: no agent with id " << io.target << " (--target)\n";
    return app::kExitUsage;
  }
  comms::NodeConfig config;
  std::string error;
  if (!app::MakeNodeConfig(io.dds, scenario, "faults", comms::kFirstToolParticipant + 1, &config,
                           &error)) {
    std::cerr << error << "\n";
    return app::kExitUsage;
  }
  const types::FaultCommand f = FaultOf(io);
  FaultAnswers answers;
  auto node = comms::Node::Create(config, &error);
  comms::Reader<comms::topics::CommandAckTopic>::Callbacks cb;
  cb.on_sample = [&](const types::CommandAck& a, const comms::SampleMeta&) {
    if (a.command_id != f.fault_id) return;
    std::lock_guard<std::mutex> lock(answers.mutex);
    answers.by_agent[a.agent_id] = a;
  };
  auto acks = node ? comms::Reader<comms::topics::CommandAckTopic>::Create(node.get(), cb, &error)
                   : nullptr;
  auto writer = acks ? comms::Writer<comms::topics::Fault>::Create(node.get(), &error) : nullptr;
  if (!writer) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  std::set<types::AgentId> expected;
  for (const auto& a : scenario.agents) {
    if (io.target == 0 || a.id == io.target) expected.insert(a.id);
  }
  std::cout << "fault " << f.fault_id << ": " << io.kind << " to agent " << io.target << " from "
            << io.at_s << " s" << std::endl;
  const double deadline = app::MonotonicNowS() + io.timeout_s;
  double next_send = 0.0;
  while (!app::StopRequested() && app::MonotonicNowS() < deadline) {
    {
      std::lock_guard<std::mutex> lock(answers.mutex);
      if (answers.by_agent.size() >= expected.size()) break;
    }
    if (app::MonotonicNowS() >= next_send) {
      if (!writer->Write(f)) std::cerr << "swarm/fault: write failed\n";
      next_send = app::MonotonicNowS() + 1.0;
    }
    app::SleepUntil(app::MonotonicNowS() + 0.02);
  }
  return ReportAnswers(&answers, expected, io.timeout_s);
}

void AddInject(CLI::App* inject, InjectOptions* io) {
  inject->add_option("--scenario", io->scenario, "scenario file (YAML)")->required();
  inject->add_option("--target", io->target, "agent id (0: every agent)")
      ->required()
      ->check(CLI::Range(0, 99));
  io->kind = "crash";
  inject
      ->add_option("--kind", io->kind,
                   "motor, battery_drain, sensor_noise, comms_mute, crash (faults on swarm/fault), "
                   "or kill (a signal to the agent's process on this host)")
      ->check(
          CLI::IsMember({"motor", "battery_drain", "sensor_noise", "comms_mute", "crash", "kill"}));
  inject
      ->add_option("--signal", io->signal,
                   "signal for --kind kill (default 9, SIGKILL; 19 SIGSTOP freezes, 18 SIGCONT "
                   "thaws)")
      ->check(CLI::Range(1, 64));
  inject->add_option("--index", io->index, "motor index, 0-3 (motor faults)")
      ->check(CLI::Range(0, 7));
  inject
      ->add_option("--magnitude", io->magnitude,
                   "thrust scale (motor: 0 cuts it), or drain/noise multiplier")
      ->check(CLI::Range(0.0, 1000.0));
  inject->add_option("--at", io->at_s, "mission time the fault starts, s (default 0: at once)")
      ->check(CLI::Range(0.0, 1e6));
  inject->add_option("--duration", io->duration_s, "seconds of mission time (0: until the end)")
      ->check(CLI::Range(0.0, 1e6));
  inject
      ->add_option("--timeout", io->timeout_s,
                   "wall seconds to wait for the answer (every agent's, for --target 0), sending "
                   "again each second until then")
      ->check(CLI::Range(0.1, 600.0));
  app::AddDdsOptions(inject, &io->dds);
}

// The one seed of --seed, a replay (its option, to tell it was given).
struct OneSeed {
  std::uint64_t value = 0;
  CLI::Option* option = nullptr;
};

void AddSim(CLI::App* sim, swarm::faults::SimOptions* so, OneSeed* seed) {
  sim->add_option("--campaign", so->campaign, "campaign file (YAML)")->required();
  sim->add_option("--scenario", so->scenario, "scenario file (default: the campaign's)");
  sim->add_option("--seeds", so->seeds, "how many seeds (default: the campaign's)")
      ->check(CLI::Range(1, 10000000));
  sim->add_option("--first-seed", so->first_seed, "the first seed (default 1)");
  seed->option = sim->add_option("--seed", seed->value, "run this one seed (a replay)");
  sim->add_option("--jobs", so->jobs, "parallel runs (default 2)")->check(CLI::Range(1, 256));
  sim->add_option("--out", so->out, "where verdict.json goes (default runs/faults/<name>-<time>)");
  sim->add_flag("--verbose", so->verbose, "print every run: its faults and violations");
  sim->add_flag("--quiet", so->quiet, "no progress lines");
}

void AddFuzz(CLI::App* fuzz, swarm::faults::FuzzOptions* fo, OneSeed* seed) {
  fuzz->add_option("--count", fo->count, "how many scenarios (default 100)")
      ->check(CLI::Range(1, 100000000));
  fuzz->add_option("--first-seed", fo->first_seed, "the first scenario's seed (default 1)");
  seed->option = fuzz->add_option("--seed", seed->value, "fly this one scenario (a replay)");
  fuzz->add_option("--jobs", fo->jobs, "parallel runs (default 2)")->check(CLI::Range(1, 256));
  fuzz->add_option("--out", fo->out,
                   "where fuzz.json and failing scenarios go (default runs/faults/fuzz-<time>)");
  fuzz->add_option("--max-agents", fo->generator.max_agents, "agents per scenario, at most")
      ->check(CLI::Range(1, 100));
  fuzz->add_option("--max-area-km2", fo->generator.max_area_km2, "area, at most (km2)")
      ->check(CLI::Range(0.1, 100.0));
  fuzz->add_option("--max-wind", fo->generator.max_wind_m_s, "wind at 20 ft, at most (m/s)")
      ->check(CLI::Range(0.0, 30.0));
  fuzz->add_flag("--quiet", fo->quiet, "no progress lines");
  fuzz->add_option("--require", fo->require,
                   "invariants whose violation fails the run, comma-separated (default: all)")
      ->delimiter(',');
}

void AddRun(CLI::App* run, swarm::faults::LiveOptions* lo) {
  run->add_option("--campaign", lo->campaign, "campaign file (YAML)")->required();
  run->add_option("--scenario", lo->scenario, "scenario file (default: the campaign's)");
  run->add_option("--runs", lo->runs, "how many runs (default: the campaign's)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--first-run", lo->first_run, "the first run's number, which seeds its faults");
  run->add_option("--time-scale", lo->time_scale, "mission s per wall s (default: the scenario's)")
      ->check(CLI::Range(swarm::types::kMinTimeScale, swarm::types::kMaxTimeScale));
  run->add_option("--out", lo->out, "where the runs and verdict.json go");
  run->add_option("--bin-dir", lo->bin_dir, "where swarm_agent and swarm_gs are (default: here)");
  run->add_flag("--verbose", lo->verbose, "print every fault and violation");
  run->add_flag("--netns", lo->netns,
                "a host per process in network namespaces (root): partitions and loss act on "
                "real packets; exit 77 where namespaces cannot be made");
  app::AddDdsOptions(run, &lo->dds);
}

// `inject --kind kill`: a signal to the agent's process on this host.
int Kill(const InjectOptions& io) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(io.scenario, &scenario)) return app::kExitUsage;
  if (io.target == 0 || scenario.FindAgent(static_cast<types::AgentId>(io.target)) == nullptr) {
    std::cerr << io.scenario << ": agents: no agent with id " << io.target
              << " (--target: kill takes one agent)\n";
    return app::kExitUsage;
  }
  return swarm::faults::KillAgent(io.target, io.scenario, io.dds.domain_id, io.signal);
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"swarmsar fault injection"};
  cli.require_subcommand(1);
  InjectOptions io;
  CLI::App* inject = cli.add_subcommand("inject", "publish one fault on swarm/fault");
  AddInject(inject, &io);
  swarm::faults::SimOptions so;
  OneSeed sim_seed, fuzz_seed;
  CLI::App* sim =
      cli.add_subcommand("sim", "run a campaign in deterministic simulation, over seeds");
  AddSim(sim, &so, &sim_seed);
  swarm::faults::FuzzOptions fo;
  CLI::App* fuzz = cli.add_subcommand(
      "fuzz", "fly random valid scenarios in deterministic simulation and judge each mission");
  AddFuzz(fuzz, &fo, &fuzz_seed);
  swarm::faults::LiveOptions lo;
  CLI::App* run = cli.add_subcommand(
      "run",
      "run a campaign over real agent processes and a ground station (loopback DDS, or a "
      "network of namespaces with --netns)");
  AddRun(run, &lo);
  if (const auto rc = app::ParseCommandLine(&cli, argc, argv)) return *rc;
  if (run->parsed()) return swarm::faults::RunLive(lo);
  if (fuzz->parsed()) {
    if (fuzz_seed.option->count() > 0) fo.seed = fuzz_seed.value;
    return swarm::faults::RunFuzz(fo);
  }
  if (sim->parsed()) {
    if (sim_seed.option->count() > 0) so.seed = sim_seed.value;
    return swarm::faults::RunSim(so);
  }
  return io.kind == "kill" ? Kill(io) : Inject(io);
}
