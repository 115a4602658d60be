// swarm_agent: one process per drone. It simulates its airframe in the scenario's world on
// mission time, publishes the agent's state, listens to the swarm and logs who joins and who is
// lost.
//
// There is no flight controller yet: an agent that starts on the ground stays there, powered and
// idle (mode idle), its physics, battery and avionics drain simulated. One that starts in the
// air cannot be simulated without a controller: it holds its start pose kinematically and says
// so (mode static_hold, battery unknown).
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <random>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "swarm/app/inbox.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/coordination/membership.hpp"
#include "swarm/mission/vehicle.hpp"

namespace {

using swarm::types::AgentId;
namespace app = swarm::app;
namespace comms = swarm::comms;
namespace coordination = swarm::coordination;

struct Heard {
  bool lost = false;  // a liveliness loss rather than a sample
  swarm::types::AgentState state;
  comms::WriterKey writer{};
};

// How long after start-up hearing our own id from another process means we are the duplicate.
constexpr double kDuplicateGraceS = 2.0;

struct Options {
  int id = 0;
  std::string scenario;
  std::int64_t epoch_unix_ns = 0;
  app::DdsOptions dds;
  std::string log_level = "info";
};

int Run(const Options& o) {
  swarm::mission::Scenario scenario;
  if (!app::LoadScenarioOrReport(o.scenario, &scenario)) return app::kExitUsage;
  const auto* spec = scenario.FindAgent(static_cast<AgentId>(o.id));
  if (spec == nullptr) {
    spdlog::error("{}: agents: no agent with id {} (--id)", o.scenario, o.id);
    return app::kExitUsage;
  }
  comms::NodeConfig config;
  std::string error;
  if (!app::MakeNodeConfig(o.dds, scenario, "agent_" + std::to_string(o.id), o.id, &config,
                           &error)) {
    spdlog::error("{}", error);
    return app::kExitUsage;
  }
  auto node = comms::Node::Create(config, &error);
  if (!node) {
    spdlog::error("{}", error);
    return app::kExitFailure;
  }
  app::Inbox<Heard> inbox;
  auto writer = comms::Writer<comms::topics::State>::Create(node.get(), &error);
  comms::Reader<comms::topics::State>::Callbacks callbacks;
  callbacks.on_sample = [&](const swarm::types::AgentState& s, const comms::SampleMeta& m) {
    inbox.Push({false, s, m.writer});
  };
  callbacks.on_writer_lost = [&](const comms::WriterKey& w) { inbox.Push({true, {}, w}); };
  callbacks.on_rejected = [&](const std::string& why, const comms::SampleMeta& m) {
    spdlog::warn("rejected a state sample from writer {}: {}", comms::ToString(m.writer), why);
  };
  auto reader =
      writer ? comms::Reader<comms::topics::State>::Create(node.get(), callbacks, &error) : nullptr;
  if (!writer || !reader) {
    spdlog::error("{}", error);
    return app::kExitFailure;
  }

  const app::MissionClock clock{o.epoch_unix_ns != 0 ? o.epoch_unix_ns : app::WallNowNs(),
                                scenario.time_scale};
  const double period_s = config.timing.state_period_s;
  coordination::MembershipParams mp;
  mp.suspect_after_s = config.timing.state_lease_s();
  mp.lost_after_s = 2.0 * config.timing.state_lease_s() + config.participant_lease_s;
  coordination::Membership membership(mp);
  std::map<comms::WriterKey, AgentId> writer_agent;

  swarm::types::AgentState state;
  state.agent_id = spec->id;
  state.incarnation = std::random_device{}();
  state.role = spec->role;
  state.mode = swarm::types::Mode::kStaticHold;
  state.p_W = spec->start_W;
  state.battery_soc = std::numeric_limits<double>::quiet_NaN();
  state.battery_voltage_v = std::numeric_limits<double>::quiet_NaN();
  std::optional<swarm::mission::SimulatedVehicle> vehicle;
  const double ground = swarm::physics::Terrain(scenario.terrain).Height(spec->start_W.head<2>());
  if (spec->start_W.z() <= ground + 0.01) {
    vehicle.emplace(scenario, *spec);
    vehicle->FillState(&state);
  }
  spdlog::info(
      "agent {} ({}, airframe {}) up: start ({:.1f}, {:.1f}, {:.1f}) m, domain {}, "
      "transport {}, state every {:.0f} ms, time scale {}; {}",
      spec->id, swarm::types::ToString(spec->role), spec->airframe, spec->start_W.x(),
      spec->start_W.y(), spec->start_W.z(), config.domain_id, comms::ToString(config.transport),
      period_s * 1e3, scenario.time_scale,
      vehicle ? "on the ground, idle, physics simulated"
              : "starts airborne with no flight controller yet: holding the start pose "
                "kinematically");
  // Physics may catch up at most this much mission time per loop iteration; beyond, it lags.
  const int max_steps = static_cast<int>(4.0 * period_s * scenario.time_scale / 1e-3) + 1;
  double lag_reported_s = -1e9;

  const double started_s = app::MonotonicNowS();
  double next_s = started_s;
  double duplicate_reported_s = -1e9;
  std::vector<coordination::MemberEvent> events;
  while (!app::StopRequested()) {
    state.seq += 1;
    state.mission_time_s = clock.Now();
    if (vehicle) {
      vehicle->AdvanceTo(state.mission_time_s, max_steps);
      vehicle->FillState(&state);
      const double lag_s = state.mission_time_s - vehicle->time_s();
      if (lag_s > 1.0 && app::MonotonicNowS() - lag_reported_s > 10.0) {
        spdlog::warn("physics is {:.1f} mission s behind: the machine cannot keep time scale {}",
                     lag_s, scenario.time_scale);
        lag_reported_s = app::MonotonicNowS();
      }
    }
    if (!writer->Write(state)) spdlog::warn("state sample {} not written", state.seq);
    const double now_s = app::MonotonicNowS();
    events.clear();
    for (const Heard& h : inbox.Drain()) {
      if (h.lost) {
        const auto it = writer_agent.find(h.writer);
        if (it != writer_agent.end()) membership.OnTransportLost(it->second, now_s, &events);
        continue;
      }
      if (h.state.agent_id == spec->id) {
        if (h.state.incarnation == state.incarnation) continue;  // our own sample
        // Another process claims our id. Fast DDS then moves one of us to another id's ports,
        // so nothing else would notice. At start-up we are the newcomer and leave; later we
        // keep flying and keep saying so.
        if (now_s - started_s < kDuplicateGraceS) {
          spdlog::error(
              "agent id {} is already in use by another process (incarnation {}); "
              "not joining",
              spec->id, h.state.incarnation);
          return app::kExitUsage;
        }
        if (now_s - duplicate_reported_s > 5.0) {
          spdlog::error("another process also claims agent id {} (incarnation {})", spec->id,
                        h.state.incarnation);
          duplicate_reported_s = now_s;
        }
        continue;
      }
      writer_agent[h.writer] = h.state.agent_id;
      membership.OnHeard(h.state.agent_id, h.state.incarnation, h.state.seq,
                         h.state.mode == swarm::types::Mode::kFailed, now_s, &events);
    }
    membership.Tick(now_s, &events);
    for (const auto& e : events) {
      spdlog::info("agent {} {} ({} active)", e.id, coordination::ToString(e.kind),
                   membership.CountActive());
    }
    next_s += period_s;
    if (next_s < now_s) next_s = now_s;  // we fell behind: skip, do not burst
    app::SleepUntil(next_s);
  }
  spdlog::info("agent {} stopping on signal {} after {} state samples", spec->id, app::StopSignal(),
               state.seq);
  reader.reset();
  writer.reset();
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  app::InstallStopSignals();
  CLI::App cli{"swarmsar agent: one process per drone"};
  Options o;
  cli.add_option("--id", o.id, "agent id, as listed in the scenario")
      ->required()
      ->check(CLI::Range(1, 99));
  cli.add_option("--scenario", o.scenario, "scenario file (YAML)")->required();
  cli.add_option("--epoch-unix-ns", o.epoch_unix_ns,
                 "wall-clock instant of mission time 0 (default: now)");
  cli.add_option("--log-level", o.log_level, "trace, debug, info, warn, error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app::AddDdsOptions(&cli, &o.dds);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : app::kExitUsage;
  }
  spdlog::set_pattern("%H:%M:%S.%e [agent " + std::to_string(o.id) + "] %^%l%$ %v");
  spdlog::set_level(spdlog::level::from_str(o.log_level));
  return Run(o);
}
