// swarm_faults run: a campaign over real agent processes and a real ground station, on DDS
// (loopback, or with --netns a laboratory network of namespaces, a host per process). Faults go
// in by signal (kill, freeze), through the agents' fault hook (motor, battery, sensor, radio,
// crash), by killing and restarting the ground station, and in the lab's network (partitions,
// loss); the invariants are then checked from the ground station's run log and summary.
#include "live.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "campaign_file.hpp"
#include "sim.hpp"
#include "supervisor.hpp"
#include "swarm/app/command_line.hpp"
#include "swarm/app/inbox.hpp"
#include "swarm/app/process.hpp"
#include "swarm/comms/pubsub.hpp"
#include "swarm/netlab.hpp"

namespace swarm::faults {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using types::AgentId;

std::string AgentHost(AgentId id) { return "agent" + std::to_string(id); }

struct Injected {
  campaign::PlannedFault fault;
  AgentId target = types::kNoAgent;
  bool applied = false;
  double unix_s = 0.0;     // when it was applied
  std::uint32_t term = 0;  // the term its target's swarm was in (a leader kill)
  bool was_leader = false;
  std::string what;
};

// What the run log says, for the invariants.
struct LogView {
  struct State {
    double unix_s;
    types::AgentState s;
  };
  std::vector<State> states;
  std::vector<std::pair<double, json>> members;      // unix s, record
  std::vector<std::pair<double, json>> allocations;  // unix s, sample
};

LogView ReadLog(const std::string& path) {
  LogView v;
  std::ifstream in(path);
  std::string line;
  double base = 0.0;  // unix seconds at the current ground station's t_s = 0
  while (std::getline(in, line)) {
    const json r = json::parse(line, nullptr, false);
    if (r.is_discarded() || !r.is_object() || !r.contains("t_s")) continue;
    const std::string kind = r.value("kind", "");
    if (kind == "start") {  // a ground station (re)started: its clock starts again
      base = static_cast<double>(r.value("unix_ns", std::int64_t{0})) * 1e-9;
      continue;
    }
    const double t = base + r["t_s"].get<double>();
    if (kind == "member") {
      v.members.emplace_back(t, r);
    } else if (kind == "sample" && r.value("topic", "") == "swarm/state") {
      const json& s = r["sample"];
      types::AgentState st;
      st.agent_id = s.value("agent_id", AgentId{0});
      st.term = s.value("term", 0u);
      st.leader_id = s.value("leader_id", AgentId{0});
      const auto mode = s.value("mode", std::string());
      for (int k = 0; k <= static_cast<int>(types::Mode::kHold); ++k) {
        if (mode == types::ToString(static_cast<types::Mode>(k))) {
          st.mode = static_cast<types::Mode>(k);
        }
      }
      if (s.contains("pos_enu_m") && s["pos_enu_m"].is_array() && s["pos_enu_m"].size() == 3 &&
          s["pos_enu_m"][0].is_number()) {
        st.p_W = {s["pos_enu_m"][0].get<double>(), s["pos_enu_m"][1].get<double>(),
                  s["pos_enu_m"][2].get<double>()};
      }
      v.states.push_back({t, st});
    } else if (kind == "sample" && r.value("topic", "") == "swarm/allocation") {
      v.allocations.emplace_back(t, r["sample"]);
    }
  }
  return v;
}

}  // namespace

// Over 80 lines (its capturing lambdas): #23 (M13) turns it into a run object with the thin
// mains; kept whole until then so that the split moves it once.
int RunLive(const LiveOptions& o) {
  CampaignFile file;
  mission::Scenario scenario;
  std::string scenario_path;
  if (!LoadCampaignAndScenario(o.campaign, o.scenario, &file, &scenario, &scenario_path)) {
    return app::kExitUsage;
  }
  if (o.time_scale > 0.0) scenario.time_scale = o.time_scale;
  const double scale = scenario.time_scale;
  const int runs = o.runs > 0 ? o.runs : file.runs;
  const std::string out_dir =
      o.out.empty() ? app::DefaultRunDir(file.campaign.name + "-live", "runs/faults") : o.out;
  const std::string bin =
      o.bin_dir.empty() ? fs::read_symlink("/proc/self/exe").parent_path().string() : o.bin_dir;
  std::string error;
  comms::NodeConfig config;
  if (!app::MakeDirs(out_dir, &error) ||
      !app::MakeNodeConfig(o.dds, scenario, "faults", comms::kFirstToolParticipant + 2, &config,
                           &error)) {
    std::cerr << error << "\n";
    return error.find("--") != std::string::npos ? app::kExitUsage : app::kExitFailure;
  }
  // Nothing already recorded is touched: a run directory that holds an earlier run stops the
  // campaign before it starts (the ground station would append to its log).
  for (int run = 1; run <= runs; ++run) {
    const fs::path dir =
        fs::path(out_dir) /
        ("run_" + std::to_string(o.first_run + static_cast<std::uint64_t>(run - 1)));
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
      std::cerr << dir.string() << ": holds an earlier run; choose another --out (nothing was "
                << "changed)\n";
      return app::kExitUsage;
    }
  }
  // The laboratory network: a host for the harness, one for the ground station and one per
  // agent. The harness moves onto its host before it starts a thread.
  std::unique_ptr<netlab::NetLab> lab;
  auto dds_of = [&](const std::string& host) {
    app::DdsOptions d = o.dds;
    if (lab) {
      d.transport = "lan";
      d.lan_interfaces = {lab->host(host)->address};
    }
    return d;
  };
  auto exec_on = [&](const std::string& host, std::vector<std::string> argv) {
    if (!lab) return argv;
    std::vector<std::string> full = lab->Exec(host);
    full.insert(full.end(), argv.begin(), argv.end());
    return full;
  };
  if (o.netns) {
    std::string why;
    if (!netlab::NetLab::Available(&why)) {
      std::cerr << "--netns: " << why << "; nothing run (skipped)\n";
      return kExitSkipped;
    }
    std::vector<std::string> hosts = {"harness", "gs"};
    for (const auto& a : scenario.agents) hosts.push_back(AgentHost(a.id));
    lab = netlab::NetLab::Create(hosts, &error);
    if (!lab || !lab->Enter("harness", &error) ||
        !app::MakeNodeConfig(dds_of("harness"), scenario, "faults",
                             comms::kFirstToolParticipant + 2, &config, &error)) {
      std::cerr << error << "\n";
      return app::kExitFailure;
    }
  }
  std::cout << "live campaign " << file.campaign.name << " on " << scenario.name << ": " << runs
            << " run(s), time scale " << scale << ", domain " << o.dds.domain_id
            << (lab ? ", a host per process (network namespaces, 10.213.0.0/24)" : ", loopback")
            << "; results in " << out_dir << std::endl;

  auto node = comms::Node::Create(config, &error);
  auto fault_w = node ? comms::Writer<comms::topics::Fault>::Create(node.get(), &error) : nullptr;
  app::Inbox<types::AgentState> states;
  comms::Reader<comms::topics::State>::Callbacks cb;
  cb.on_sample = [&](const types::AgentState& s, const comms::SampleMeta&) { states.Push(s); };
  auto state_r =
      fault_w ? comms::Reader<comms::topics::State>::Create(node.get(), cb, &error) : nullptr;
  if (!state_r) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }

  json verdict_runs = json::array();
  std::map<std::string, int> by_invariant;
  std::vector<double> detect, elect, realloc, leaderless;
  int failing = 0;
  const double t_start = app::MonotonicNowS();
  for (int run = 1; run <= runs && !app::StopRequested(); ++run) {
    const std::uint64_t seed = o.first_run + static_cast<std::uint64_t>(run - 1);
    const std::string dir = out_dir + "/run_" + std::to_string(seed);
    if (!app::MakeDirs(dir, &error)) {
      std::cerr << error << "\n";
      return app::kExitFailure;
    }
    const campaign::DrawnRun drawn = campaign::DrawRun(file.campaign, seed);
    std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ULL + 5);
    const std::int64_t epoch = app::WallNowNs() + 3'000'000'000LL;
    const app::MissionClock clock{epoch, scale};
    const double max_t = file.campaign.max_mission_s > 0.0 ? file.campaign.max_mission_s
                                                           : scenario.max_duration_s + 300.0;
    const double timeout_s = 3.0 + max_t / scale + 30.0;
    // The run's network: loss (and, with netem, duplication and delay) on every lab host.
    std::string network = "loopback: no network faults";
    if (lab) {
      const auto& nf = file.campaign.network;
      if (!lab->Impair(drawn.loss, drawn.duplicate,
                       500.0 * (nf.latency_min_s + std::max(nf.latency_min_s, nf.latency_max_s)),
                       &network, &error)) {
        std::cerr << error << "\n";
        return app::kExitFailure;
      }
    }
    launch::Supervisor sup;
    std::map<AgentId, std::size_t> child_of;
    for (const auto& a : scenario.agents) {
      app::AgentCommand agent;
      agent.bin_dir = bin;
      agent.id = a.id;
      agent.scenario = scenario_path;
      agent.epoch_unix_ns = epoch;
      agent.dds = app::DdsArgs(dds_of(AgentHost(a.id)));
      agent.time_scale = scale;
      agent.accept_faults = true;
      launch::ChildSpec s;
      s.name = "agent " + std::to_string(a.id);
      s.argv = exec_on(AgentHost(a.id), agent.Argv());
      s.log_path = dir + "/agent_" + std::to_string(a.id) + ".log";
      if (!sup.Spawn(s, &error)) {
        std::cerr << error << "\n";
        return app::kExitFailure;
      }
      child_of[a.id] = sup.children().size() - 1;
    }
    app::GroundStationCommand station;
    station.bin_dir = bin;
    station.scenario = scenario_path;
    station.run_dir = dir;
    station.face = app::GroundStationCommand::Face::kHeadless;
    station.until = "mission-complete";
    station.quiet = true;
    station.timeout_s = timeout_s;
    station.epoch_unix_ns = epoch;
    station.dds = app::DdsArgs(dds_of("gs"));
    station.time_scale = scale;
    launch::ChildSpec gs;
    gs.name = "ground station";
    gs.argv = exec_on("gs", station.Argv());
    gs.log_path = dir + "/gs.out";
    if (!sup.Spawn(gs, &error)) {
      std::cerr << error << "\n";
      return app::kExitFailure;
    }
    std::size_t gs_index = sup.children().size() - 1;

    std::map<AgentId, types::AgentState> last;
    std::vector<Injected> injected;
    std::map<double, std::vector<std::function<void()>>> ends;  // wall (monotonic) s
    std::set<AgentId> hurt, gone;
    std::vector<campaign::Absence> absent;  // out of reach: killed, frozen, muted, cut off
    std::vector<std::size_t> cut_off;       // the absences of the partition in force
    std::vector<std::pair<double, double>> gs_outages;  // unix s
    std::size_t next = 0;
    std::uint64_t fault_id = (static_cast<std::uint64_t>(app::WallNowNs()) / 1000) << 8;
    bool gs_down = false;
    const double run_t0 = app::MonotonicNowS();
    auto leader_now = [&]() -> AgentId {
      std::map<AgentId, int> votes;
      for (const auto& [id, s] : last) {
        if (!gone.count(id) && s.leader_id != types::kNoAgent) ++votes[s.leader_id];
      }
      AgentId best = types::kNoAgent;
      for (const auto& [id, n] : votes) {
        if (!gone.count(id) && (best == types::kNoAgent || n > votes[best])) best = id;
      }
      return best;
    };
    while (!app::StopRequested()) {
      const double now = app::MonotonicNowS();
      const double t = clock.Now();
      for (const auto& s : states.Drain()) last[s.agent_id] = s;
      while (next < drawn.faults.size() && drawn.faults[next].at_s <= t) {
        const campaign::PlannedFault f = drawn.faults[next++];
        Injected in;
        in.fault = f;
        in.unix_s = static_cast<double>(app::WallNowNs()) * 1e-9;
        if (f.action == campaign::FaultAction::kPartition) {
          // As in the simulation: a random minority of the live agents (at least one) cut off
          // from the others and the ground station; the harness hears everyone.
          std::vector<AgentId> live;
          for (const auto& a : scenario.agents) {
            if (!gone.count(a.id)) live.push_back(a.id);
          }
          if (!lab) {
            in.what = "partition: needs the network lab (--netns); skipped";
          } else if (live.size() < 2) {
            in.what = "partition: fewer than 2 agents alive";
          } else {
            std::shuffle(live.begin(), live.end(), rng);
            const auto n = std::uniform_int_distribution<std::size_t>(1, live.size() / 2)(rng);
            // A new partition replaces the one in force (and any heal heals all), as in the
            // simulation: the earlier one's absences end now.
            for (std::size_t w : cut_off) absent[w].to = std::min(absent[w].to, in.unix_s);
            cut_off.clear();
            std::vector<std::string> cut, rest = {"gs"};
            in.what = "partition: {";
            for (std::size_t k = 0; k < live.size(); ++k) {
              (k < n ? cut : rest).push_back(AgentHost(live[k]));
              if (k < n) {
                in.what += (k ? "," : "") + std::to_string(live[k]);
                cut_off.push_back(absent.size());
                absent.push_back({live[k], in.unix_s, in.unix_s + f.duration_s / scale});
              }
            }
            in.what += "} cut off for " + std::to_string(std::lround(f.duration_s)) + " mission s";
            if (!lab->Partition({cut, rest}, &error)) {
              std::cerr << error << "\n";
              return app::kExitFailure;
            }
            in.applied = true;
            ends[now + f.duration_s / scale].push_back([&] {
              if (!lab->Heal(&error)) std::cerr << error << "\n";
              const double healed = static_cast<double>(app::WallNowNs()) * 1e-9;
              for (std::size_t w : cut_off) absent[w].to = std::min(absent[w].to, healed);
              cut_off.clear();
            });
          }
          injected.push_back(in);
          continue;
        }
        if (f.action == campaign::FaultAction::kGroundStation) {
          kill(sup.children()[gs_index].pid, SIGKILL);
          gs_down = true;
          in.applied = true;
          in.what = "ground station killed, restarted after " +
                    std::to_string(std::lround(f.duration_s)) + " mission s";
          gs_outages.emplace_back(in.unix_s, in.unix_s + f.duration_s / scale);
          ends[now + f.duration_s / scale].push_back([&, gs]() mutable {
            sup.Reap();
            gs.argv.push_back("--resume");  // the same run, carried on
            if (sup.Spawn(gs, &error)) gs_index = sup.children().size() - 1;
            gs_down = false;
          });
          injected.push_back(in);
          continue;
        }
        // The target, from what the harness hears.
        std::vector<AgentId> c;
        const AgentId leader = leader_now();
        for (const auto& a : scenario.agents) {
          if (gone.count(a.id) || !last.count(a.id) || last[a.id].mode == types::Mode::kFailed)
            continue;
          if (campaign::FitsTarget(f.target, a.id, a.role, f.id, leader)) c.push_back(a.id);
        }
        if (c.empty()) {
          in.what = std::string(campaign::ToString(f.action)) + ": nobody fits";
          injected.push_back(in);
          continue;
        }
        const AgentId target = c[std::uniform_int_distribution<std::size_t>(0, c.size() - 1)(rng)];
        in.target = target;
        in.applied = true;
        in.was_leader = target == leader;
        in.term = last[target].term;
        const pid_t pid = sup.children()[child_of[target]].pid;
        const std::string who = "agent " + std::to_string(target);
        switch (f.action) {
          case campaign::FaultAction::kKill:
            kill(pid, SIGKILL);
            gone.insert(target);
            hurt.insert(target);
            absent.push_back({target, in.unix_s, 1e300});
            in.what = who + " SIGKILLed";
            break;
          case campaign::FaultAction::kFreeze:
            kill(pid, SIGSTOP);
            absent.push_back({target, in.unix_s, in.unix_s + f.duration_s / scale});
            ends[now + f.duration_s / scale].push_back([pid] { kill(pid, SIGCONT); });
            in.what =
                who + " SIGSTOPped for " + std::to_string(std::lround(f.duration_s)) + " mission s";
            break;
          default: {
            const types::FaultCommand fc = campaign::HookFault(f, target, ++fault_id, t);
            fault_w->Write(fc);
            if (f.action == campaign::FaultAction::kCommsMute) {
              absent.push_back({target, in.unix_s, in.unix_s + f.duration_s / scale});
            }
            if (f.action == campaign::FaultAction::kCrash ||
                f.action == campaign::FaultAction::kBatteryDrain ||
                (f.action == campaign::FaultAction::kMotor && f.magnitude < 0.5)) {
              hurt.insert(target);
            }
            in.what = who + " " + campaign::ToString(f.action) + " fault (swarm/fault)";
            break;
          }
        }
        injected.push_back(in);
      }
      while (!ends.empty() && ends.begin()->first <= now) {
        for (auto& f : ends.begin()->second) f();
        ends.erase(ends.begin());
      }
      sup.Reap();
      if (!gs_down && !sup.children()[gs_index].running && ends.empty()) break;
      if (now - run_t0 > timeout_s + 30.0) break;  // the ground station's own timeout failed
      app::SleepUntil(now + 0.02);
    }
    for (auto& [at, fs] : ends) {
      for (auto& f : fs) f();  // SIGCONT whatever is still stopped, before stopping it
    }
    sup.StopAll(5.0);
    if (lab && (!lab->Heal(&error) || !lab->ClearImpairment(&error))) {
      std::cerr << error << "\n";
      return app::kExitFailure;
    }

    // --- The invariants, from the run log and the summary.
    std::vector<campaign::Violation> violations;
    auto violate = [&](campaign::Invariant inv, const std::string& detail) {
      for (const auto& v : violations) {
        if (v.invariant == inv) return;
      }
      violations.push_back({inv, detail, 0.0});
    };
    const LogView log = ReadLog(dir + "/gs_log.jsonl");
    const json summary = json::parse(std::ifstream(dir + "/summary.json"), nullptr, false);
    // One leader per term: no two agents name different leaders for the same term.
    std::map<std::uint32_t, std::set<AgentId>> leaders;
    for (const auto& st : log.states) {
      if (st.s.leader_id != types::kNoAgent) leaders[st.s.term].insert(st.s.leader_id);
    }
    for (const auto& [term, ls] : leaders) {
      if (ls.size() > 1) {
        std::string who;
        for (AgentId l : ls) who += (who.empty() ? "" : ", ") + std::to_string(l);
        violate(campaign::Invariant::kOneLeaderPerTerm,
                "term " + std::to_string(term) + ": leaders " + who);
      }
    }
    // A leader within the bound: while the agents within reach (alive, and not frozen, muted
    // or cut off) are more than half the electorate (every agent but those that announced
    // their failure), most of them follow one of their own, again within leader_within_s
    // (protocol seconds: wall seconds here). Judged from the states the ground station logged,
    // so not while it was down, nor in the second after it came back.
    {
      std::vector<campaign::ObservedState> seen;
      for (const auto& st : log.states) {
        seen.push_back(
            {st.unix_s, st.s.agent_id, st.s.leader_id, st.s.mode == types::Mode::kFailed});
      }
      std::vector<AgentId> ids;
      for (const auto& a : scenario.agents) ids.push_back(a.id);
      const double worst = campaign::LongestLeaderlessSpell(seen, ids, absent, gs_outages);
      const double bound = file.campaign.bounds.leader_within_s;
      if (worst > bound) {
        char detail[160];
        std::snprintf(detail, sizeof(detail),
                      "agents within reach, a quorum, without a leader for %.2f s (bound %.2f s)",
                      worst, bound);
        violate(campaign::Invariant::kLeaderWithinBound, detail);
      }
      leaderless.push_back(worst);
    }
    // No collision: airborne agents apart (states close in time), and nobody unharmed failed.
    double min_sep = 1e9;
    for (std::size_t i = 0; i < log.states.size(); ++i) {
      const auto& a = log.states[i];
      if (a.s.p_W.z() < 2.0) continue;
      for (std::size_t j = i + 1; j < log.states.size() && log.states[j].unix_s - a.unix_s < 0.05;
           ++j) {
        const auto& b = log.states[j];
        if (b.s.agent_id == a.s.agent_id || b.s.p_W.z() < 2.0) continue;
        min_sep = std::min(min_sep, (a.s.p_W - b.s.p_W).norm());
      }
      if (a.s.mode == types::Mode::kFailed && !hurt.count(a.s.agent_id)) {
        violate(campaign::Invariant::kNoCollision,
                "agent " + std::to_string(a.s.agent_id) + " failed unharmed");
      }
    }
    if (min_sep < file.campaign.bounds.min_separation_m) {
      violate(campaign::Invariant::kNoCollision,
              "two airborne agents within " + std::to_string(min_sep) + " m");
    }
    const bool complete = summary.is_object() && summary.value("reason", "") == "until";
    bool able = false;
    for (const auto& a : scenario.agents) {
      if (a.role == types::Role::kSearch && !hurt.count(a.id)) able = true;
    }
    if (able && !complete) {
      violate(campaign::Invariant::kMissionCompletes,
              "the ground station ended with '" +
                  (summary.is_object() ? summary.value("reason", std::string("?"))
                                       : std::string("no summary")) +
                  "' with an able searcher alive");
    }
    if (complete) {
      const json& m = summary["mission"];
      if (m.value("survivors_found", -1) != static_cast<int>(scenario.survivors.size())) {
        violate(campaign::Invariant::kDetectionDelivered,
                "survivors found " + m["survivors_found"].dump() + " of " +
                    std::to_string(scenario.survivors.size()));
      }
      if (m.value("coverage", 0.0) < 1.0)
        violate(campaign::Invariant::kCellsHeld, "coverage below 1 at the end");
    }
    // Recovery at the ground station, wall seconds: failure noticed, new leader, re-allocation.
    json faults = json::array();
    for (const auto& in : injected) {
      faults.push_back({{"action", campaign::ToString(in.fault.action)},
                        {"at_s", in.fault.at_s},
                        {"target", in.target},
                        {"applied", in.applied},
                        {"what", in.what}});
      if (!in.applied || in.target == types::kNoAgent) continue;
      const bool silent = in.fault.action == campaign::FaultAction::kKill ||
                          in.fault.action == campaign::FaultAction::kFreeze;
      if (silent) {
        for (const auto& [t, r] : log.members) {
          if (t >= in.unix_s && r.value("agent_id", 0) == in.target &&
              r.value("event", "") == "lost") {
            detect.push_back(t - in.unix_s);
            break;
          }
        }
      }
      if (in.was_leader && (silent || in.fault.action == campaign::FaultAction::kCrash)) {
        for (const auto& st : log.states) {
          if (st.unix_s >= in.unix_s && st.s.term > in.term && st.s.leader_id != types::kNoAgent &&
              st.s.leader_id != in.target) {
            elect.push_back(st.unix_s - in.unix_s);
            break;
          }
        }
      }
      if (silent || in.fault.action == campaign::FaultAction::kCrash) {
        for (const auto& [t, a] : log.allocations) {
          if (t < in.unix_s || !a.contains("assignments")) continue;
          bool without = true;
          for (const auto& as : a["assignments"])
            without = without && as.value("agent_id", 0) != in.target;
          if (without) {
            realloc.push_back(t - in.unix_s);
            break;
          }
        }
      }
    }
    json vj = json::array();
    for (const auto& v : violations) {
      ++by_invariant[campaign::ToString(v.invariant)];
      vj.push_back({{"invariant", campaign::ToString(v.invariant)}, {"detail", v.detail}});
    }
    failing += !violations.empty();
    const std::string replay = "swarm_faults run --campaign " + o.campaign + " --first-run " +
                               std::to_string(seed) + " --runs 1" + (lab ? " --netns" : "");
    verdict_runs.push_back({{"run", seed},
                            {"dir", dir},
                            {"complete", complete},
                            {"network", network},
                            {"faults", faults},
                            {"violations", vj},
                            {"replay", replay}});
    std::printf(
        "  run %llu: %s, %zu fault(s)%s\n", static_cast<unsigned long long>(seed),
        complete ? "mission complete" : "NOT complete", injected.size(),
        violations.empty()
            ? ""
            : (std::string(", VIOLATED ") + campaign::ToString(violations[0].invariant)).c_str());
    if (o.verbose) {
      for (const auto& in : injected) {
        std::printf("      t=%6.1f s %-14s %s\n", in.fault.at_s,
                    campaign::ToString(in.fault.action), in.what.c_str());
      }
      for (const auto& v : violations) {
        std::printf("      VIOLATION %s: %s\n", campaign::ToString(v.invariant), v.detail.c_str());
      }
    }
    std::fflush(stdout);
  }
  auto stats = [](std::vector<double> v) {
    json j = {{"n", v.size()}};
    if (v.empty()) return j;
    std::sort(v.begin(), v.end());
    const auto q = [&](double p) {
      return v[std::min(
          v.size() - 1,
          static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1)];
    };
    j["p50"] = q(0.5);
    j["p99"] = q(0.99);
    j["max"] = v.back();
    return j;
  };
  const json verdict = {{"campaign", file.campaign.name},
                        {"layer", "real processes"},
                        {"scenario", scenario.name},
                        {"time_scale", scale},
                        {"runs", verdict_runs.size()},
                        {"passed", failing == 0},
                        {"failing_runs", failing},
                        {"violations_by_invariant", by_invariant},
                        {"metrics_wall_s",
                         {{"detect_at_ground_station_s", stats(detect)},
                          {"new_leader_s", stats(elect)},
                          {"reallocate_s", stats(realloc)},
                          {"longest_leaderless_with_quorum_s", stats(leaderless)}}},
                        {"elapsed_s", app::MonotonicNowS() - t_start},
                        {"results", verdict_runs}};
  std::ofstream(out_dir + "/verdict.json") << verdict.dump(2) << "\n";
  std::printf(
      "\nlive campaign %s: %zu run(s) in %.0f s: %s\n", file.campaign.name.c_str(),
      verdict_runs.size(), app::MonotonicNowS() - t_start,
      failing == 0 ? "every invariant held" : (std::to_string(failing) + " failing").c_str());
  const json& m = verdict["metrics_wall_s"];
  auto line = [](const json& st) {
    if (st["n"].get<std::size_t>() == 0) return std::string("none measured");
    char buf[128];
    std::snprintf(buf, sizeof(buf), "p50 %.3f  p99 %.3f  max %.3f s  (n = %zu)",
                  st["p50"].get<double>(), st["p99"].get<double>(), st["max"].get<double>(),
                  st["n"].get<std::size_t>());
    return std::string(buf);
  };
  std::printf("  wall seconds, at time scale %g:\n", scale);
  std::printf("    failure noticed by the ground station: %s\n",
              line(m["detect_at_ground_station_s"]).c_str());
  std::printf("    new leader:                            %s\n", line(m["new_leader_s"]).c_str());
  std::printf("    area re-allocated:                     %s\n", line(m["reallocate_s"]).c_str());
  std::printf("    longest leaderless spell with quorum:  %s\n",
              line(m["longest_leaderless_with_quorum_s"]).c_str());
  std::printf("verdict: %s/verdict.json\n", out_dir.c_str());
  return failing == 0 ? app::kExitOk : kExitViolation;
}

}  // namespace swarm::faults
