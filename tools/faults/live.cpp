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
#include "live_judge.hpp"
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

double UnixNowS() { return static_cast<double>(app::WallNowNs()) * 1e-9; }

// What every run of a campaign shares: its options, files and binaries, the laboratory
// network (if any), and the harness' own DDS endpoints.
struct LiveContext {
  const LiveOptions* o = nullptr;
  CampaignFile file;
  mission::Scenario scenario;
  std::string scenario_path;
  double scale = 1.0;
  std::string bin;
  std::unique_ptr<netlab::NetLab> lab;
  comms::Writer<comms::topics::Fault>* fault_w = nullptr;
  app::Inbox<types::AgentState>* states = nullptr;

  // A process on `host` speaks DDS on its lab address (loopback without the lab).
  app::DdsOptions DdsOf(const std::string& host) const {
    app::DdsOptions d = o->dds;
    if (lab) {
      d.transport = "lan";
      d.lan_interfaces = {lab->host(host)->address};
    }
    return d;
  }
  std::vector<std::string> ExecOn(const std::string& host, std::vector<std::string> argv) const {
    if (!lab) return argv;
    std::vector<std::string> full = lab->Exec(host);
    full.insert(full.end(), argv.begin(), argv.end());
    return full;
  }
};

// One run of the campaign: the network impaired, the agents and the ground station started on
// one epoch, the seed's faults injected as mission time reaches them (targets chosen from what
// the harness hears), until the ground station ends; then everything stopped and healed.
class LiveRun {
 public:
  LiveRun(const LiveContext& c, std::uint64_t seed, std::string dir)
      : c_(c),
        dir_(std::move(dir)),
        drawn_(campaign::DrawRun(c.file.campaign, seed)),
        rng_(seed * 0xD1B54A32D192ED03ULL + 5),
        clock_{app::WallNowNs() + 3'000'000'000LL, c.scale},
        timeout_s_(3.0 + MaxMissionS() / c.scale + 30.0),
        fault_id_((static_cast<std::uint64_t>(app::WallNowNs()) / 1000) << 8) {}

  bool Launch(std::string* error);
  bool Fly(std::string* error);
  const std::string& network() const { return network_; }
  const LiveRecord& record() const { return record_; }

 private:
  double MaxMissionS() const {
    return c_.file.campaign.max_mission_s > 0.0 ? c_.file.campaign.max_mission_s
                                                : c_.scenario.max_duration_s + 300.0;
  }
  bool Impair(std::string* error);
  bool SpawnAgents(std::string* error);
  bool SpawnGroundStation(std::string* error);
  AgentId LeaderNow() const;
  bool Inject(const campaign::PlannedFault& f, double now, double t, std::string* error);
  bool InjectPartition(const campaign::PlannedFault& f,
                       double now,
                       Injected* in,
                       std::string* error);
  void KillGroundStation(const campaign::PlannedFault& f, double now, Injected* in);
  void InjectIntoAgent(const campaign::PlannedFault& f, double now, double t, Injected* in);
  void EndsDue(double now);

  const LiveContext& c_;
  std::string dir_;
  campaign::DrawnRun drawn_;
  std::mt19937_64 rng_;  // targets, partitions
  app::MissionClock clock_;
  double timeout_s_;
  std::uint64_t fault_id_;
  std::string network_ = "loopback: no network faults";
  launch::Supervisor sup_;
  std::map<AgentId, std::size_t> child_of_;
  launch::ChildSpec gs_;
  std::size_t gs_index_ = 0;
  bool gs_down_ = false;
  std::map<AgentId, types::AgentState> last_;                  // each agent's latest state heard
  std::map<double, std::vector<std::function<void()>>> ends_;  // wall (monotonic) s
  std::set<AgentId> gone_;
  std::vector<std::size_t> cut_off_;  // the absences of the partition in force
  std::size_t next_ = 0;              // the next fault of the plan
  LiveRecord record_;
};

// The run's network: loss (and, with netem, duplication and delay) on every lab host.
bool LiveRun::Impair(std::string* error) {
  if (!c_.lab) return true;
  const auto& nf = c_.file.campaign.network;
  return c_.lab->Impair(drawn_.loss, drawn_.duplicate,
                        500.0 * (nf.latency_min_s + std::max(nf.latency_min_s, nf.latency_max_s)),
                        &network_, error);
}

bool LiveRun::SpawnAgents(std::string* error) {
  for (const auto& a : c_.scenario.agents) {
    app::AgentCommand agent;
    agent.bin_dir = c_.bin;
    agent.id = a.id;
    agent.scenario = c_.scenario_path;
    agent.epoch_unix_ns = clock_.epoch_unix_ns;
    agent.dds = app::DdsArgs(c_.DdsOf(AgentHost(a.id)));
    agent.time_scale = c_.scale;
    agent.accept_faults = true;
    launch::ChildSpec s;
    s.name = "agent " + std::to_string(a.id);
    s.argv = c_.ExecOn(AgentHost(a.id), agent.Argv());
    s.log_path = dir_ + "/agent_" + std::to_string(a.id) + ".log";
    if (!sup_.Spawn(s, error)) return false;
    child_of_[a.id] = sup_.children().size() - 1;
  }
  return true;
}

bool LiveRun::SpawnGroundStation(std::string* error) {
  app::GroundStationCommand station;
  station.bin_dir = c_.bin;
  station.scenario = c_.scenario_path;
  station.run_dir = dir_;
  station.face = app::GroundStationCommand::Face::kHeadless;
  station.until = "mission-complete";
  station.quiet = true;
  station.timeout_s = timeout_s_;
  station.epoch_unix_ns = clock_.epoch_unix_ns;
  station.dds = app::DdsArgs(c_.DdsOf("gs"));
  station.time_scale = c_.scale;
  gs_.name = "ground station";
  gs_.argv = c_.ExecOn("gs", station.Argv());
  gs_.log_path = dir_ + "/gs.out";
  if (!sup_.Spawn(gs_, error)) return false;
  gs_index_ = sup_.children().size() - 1;
  return true;
}

bool LiveRun::Launch(std::string* error) {
  return Impair(error) && SpawnAgents(error) && SpawnGroundStation(error);
}

// The leader most of the agents still standing name.
AgentId LiveRun::LeaderNow() const {
  std::map<AgentId, int> votes;
  for (const auto& [id, s] : last_) {
    if (!gone_.count(id) && s.leader_id != types::kNoAgent) ++votes[s.leader_id];
  }
  AgentId best = types::kNoAgent;
  for (const auto& [id, n] : votes) {
    if (!gone_.count(id) && (best == types::kNoAgent || n > votes[best])) best = id;
  }
  return best;
}

// As in the simulation: a random minority of the live agents (at least one) cut off from the
// others and the ground station; the harness hears everyone.
bool LiveRun::InjectPartition(const campaign::PlannedFault& f,
                              double now,
                              Injected* in,
                              std::string* error) {
  std::vector<AgentId> live;
  for (const auto& a : c_.scenario.agents) {
    if (!gone_.count(a.id)) live.push_back(a.id);
  }
  if (!c_.lab) {
    in->what = "partition: needs the network lab (--netns); skipped";
    return true;
  }
  if (live.size() < 2) {
    in->what = "partition: fewer than 2 agents alive";
    return true;
  }
  std::shuffle(live.begin(), live.end(), rng_);
  const auto n = std::uniform_int_distribution<std::size_t>(1, live.size() / 2)(rng_);
  // A new partition replaces the one in force (and any heal heals all), as in the
  // simulation: the earlier one's absences end now.
  auto& absent = record_.absent;
  for (std::size_t w : cut_off_) absent[w].to = std::min(absent[w].to, in->unix_s);
  cut_off_.clear();
  std::vector<std::string> cut, rest = {"gs"};
  in->what = "partition: {";
  for (std::size_t k = 0; k < live.size(); ++k) {
    (k < n ? cut : rest).push_back(AgentHost(live[k]));
    if (k < n) {
      in->what += (k ? "," : "") + std::to_string(live[k]);
      cut_off_.push_back(absent.size());
      absent.push_back({live[k], in->unix_s, in->unix_s + f.duration_s / c_.scale});
    }
  }
  in->what += "} cut off for " + std::to_string(std::lround(f.duration_s)) + " mission s";
  if (!c_.lab->Partition({cut, rest}, error)) return false;
  in->applied = true;
  ends_[now + f.duration_s / c_.scale].push_back([this] {
    std::string why;
    if (!c_.lab->Heal(&why)) std::cerr << why << "\n";
    const double healed = UnixNowS();
    for (std::size_t w : cut_off_) record_.absent[w].to = std::min(record_.absent[w].to, healed);
    cut_off_.clear();
  });
  return true;
}

void LiveRun::KillGroundStation(const campaign::PlannedFault& f, double now, Injected* in) {
  kill(sup_.children()[gs_index_].pid, SIGKILL);
  gs_down_ = true;
  in->applied = true;
  in->what = "ground station killed, restarted after " + std::to_string(std::lround(f.duration_s)) +
             " mission s";
  record_.gs_outages.emplace_back(in->unix_s, in->unix_s + f.duration_s / c_.scale);
  ends_[now + f.duration_s / c_.scale].push_back([this, gs = gs_]() mutable {
    sup_.Reap();
    gs.argv.push_back("--resume");  // the same run, carried on
    std::string why;
    if (sup_.Spawn(gs, &why)) {
      gs_index_ = sup_.children().size() - 1;
    } else {
      std::cerr << why << "\n";
    }
    gs_down_ = false;
  });
}

// A fault on an agent chosen from what the harness hears: by signal (kill, freeze) or through
// its fault hook (swarm/fault).
void LiveRun::InjectIntoAgent(const campaign::PlannedFault& f, double now, double t, Injected* in) {
  std::vector<AgentId> c;
  const AgentId leader = LeaderNow();
  for (const auto& a : c_.scenario.agents) {
    const auto it = last_.find(a.id);
    if (gone_.count(a.id) || it == last_.end() || it->second.mode == types::Mode::kFailed) continue;
    if (campaign::FitsTarget(f.target, a.id, a.role, f.id, leader)) c.push_back(a.id);
  }
  if (c.empty()) {
    in->what = std::string(campaign::ToString(f.action)) + ": nobody fits";
    return;
  }
  const AgentId target = c[std::uniform_int_distribution<std::size_t>(0, c.size() - 1)(rng_)];
  in->target = target;
  in->applied = true;
  in->was_leader = target == leader;
  in->term = last_.at(target).term;
  const pid_t pid = sup_.children()[child_of_.at(target)].pid;
  const std::string who = "agent " + std::to_string(target);
  const double until_unix_s = in->unix_s + f.duration_s / c_.scale;
  switch (f.action) {
    case campaign::FaultAction::kKill:
      kill(pid, SIGKILL);
      gone_.insert(target);
      record_.hurt.insert(target);
      record_.absent.push_back({target, in->unix_s, 1e300});
      in->what = who + " SIGKILLed";
      break;
    case campaign::FaultAction::kFreeze:
      kill(pid, SIGSTOP);
      record_.absent.push_back({target, in->unix_s, until_unix_s});
      ends_[now + f.duration_s / c_.scale].push_back([pid] { kill(pid, SIGCONT); });
      in->what =
          who + " SIGSTOPped for " + std::to_string(std::lround(f.duration_s)) + " mission s";
      break;
    default:
      c_.fault_w->Write(campaign::HookFault(f, target, ++fault_id_, t));
      if (f.action == campaign::FaultAction::kCommsMute) {
        record_.absent.push_back({target, in->unix_s, until_unix_s});
      }
      if (f.action == campaign::FaultAction::kCrash ||
          f.action == campaign::FaultAction::kBatteryDrain ||
          (f.action == campaign::FaultAction::kMotor && f.magnitude < 0.5)) {
        record_.hurt.insert(target);
      }
      in->what = who + " " + campaign::ToString(f.action) + " fault (swarm/fault)";
      break;
  }
}

bool LiveRun::Inject(const campaign::PlannedFault& f, double now, double t, std::string* error) {
  Injected in;
  in.fault = f;
  in.unix_s = UnixNowS();
  bool ok = true;
  if (f.action == campaign::FaultAction::kPartition) {
    ok = InjectPartition(f, now, &in, error);
  } else if (f.action == campaign::FaultAction::kGroundStation) {
    KillGroundStation(f, now, &in);
  } else {
    InjectIntoAgent(f, now, t, &in);
  }
  record_.injected.push_back(in);
  return ok;
}

void LiveRun::EndsDue(double now) {
  while (!ends_.empty() && ends_.begin()->first <= now) {
    for (auto& f : ends_.begin()->second) f();
    ends_.erase(ends_.begin());
  }
}

bool LiveRun::Fly(std::string* error) {
  const double run_t0 = app::MonotonicNowS();
  while (!app::StopRequested()) {
    const double now = app::MonotonicNowS();
    const double t = clock_.Now();
    for (const auto& s : c_.states->Drain()) last_[s.agent_id] = s;
    while (next_ < drawn_.faults.size() && drawn_.faults[next_].at_s <= t) {
      if (!Inject(drawn_.faults[next_++], now, t, error)) return false;
    }
    EndsDue(now);
    sup_.Reap();
    if (!gs_down_ && !sup_.children()[gs_index_].running && ends_.empty()) break;
    if (now - run_t0 > timeout_s_ + 30.0) break;  // the ground station's own timeout failed
    app::SleepUntil(now + 0.02);
  }
  for (auto& [at, fs] : ends_) {
    for (auto& f : fs) f();  // SIGCONT whatever is still stopped, before stopping it
  }
  ends_.clear();
  sup_.StopAll(5.0);
  return !c_.lab || (c_.lab->Heal(error) && c_.lab->ClearImpairment(error));
}

json Stats(std::vector<double> v) {
  json j = {{"n", v.size()}};
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  const auto q = [&](double p) {
    return v[std::min(v.size() - 1,
                      static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1)];
  };
  j["p50"] = q(0.5);
  j["p99"] = q(0.99);
  j["max"] = v.back();
  return j;
}

std::string StatsLine(const json& st) {
  if (st["n"].get<std::size_t>() == 0) return "none measured";
  char buf[128];
  std::snprintf(buf, sizeof(buf), "p50 %.3f  p99 %.3f  max %.3f s  (n = %zu)",
                st["p50"].get<double>(), st["p99"].get<double>(), st["max"].get<double>(),
                st["n"].get<std::size_t>());
  return buf;
}

// The campaign: its runs one after the other, each judged, then the verdict over all of them.
class LiveCampaign {
 public:
  explicit LiveCampaign(const LiveOptions& o) : o_(o) { c_.o = &o_; }
  int Run();

 private:
  int Prepare();
  int RefuseEarlierRuns() const;
  int EnterLab();
  int OpenEndpoints();
  int FlyRun(std::uint64_t seed);
  void Record(std::uint64_t seed,
              const std::string& dir,
              const LiveRun& run,
              const LiveJudgement& j);
  int Verdict() const;

  const LiveOptions& o_;
  LiveContext c_;
  int runs_ = 0;
  std::string out_dir_;
  comms::NodeConfig config_;
  std::unique_ptr<comms::Node> node_;
  std::unique_ptr<comms::Writer<comms::topics::Fault>> fault_w_;
  app::Inbox<types::AgentState> states_;
  std::unique_ptr<comms::Reader<comms::topics::State>> state_r_;
  json verdict_runs_ = json::array();
  std::map<std::string, int> by_invariant_;
  LiveFigures figures_;
  int failing_ = 0;
  double t_start_ = 0.0;
};

constexpr int kGoOn = -1;  // a step's result: nothing wrong, carry on

int LiveCampaign::Prepare() {
  if (!LoadCampaignAndScenario(o_.campaign, o_.scenario, &c_.file, &c_.scenario,
                               &c_.scenario_path)) {
    return app::kExitUsage;
  }
  if (o_.time_scale > 0.0) c_.scenario.time_scale = o_.time_scale;
  c_.scale = c_.scenario.time_scale;
  runs_ = o_.runs > 0 ? o_.runs : c_.file.runs;
  out_dir_ =
      o_.out.empty() ? app::DefaultRunDir(c_.file.campaign.name + "-live", "runs/faults") : o_.out;
  c_.bin =
      o_.bin_dir.empty() ? fs::read_symlink("/proc/self/exe").parent_path().string() : o_.bin_dir;
  std::string error;
  if (!app::MakeDirs(out_dir_, &error) ||
      !app::MakeNodeConfig(o_.dds, c_.scenario, "faults", comms::kFirstToolParticipant + 2,
                           &config_, &error)) {
    std::cerr << error << "\n";
    return error.find("--") != std::string::npos ? app::kExitUsage : app::kExitFailure;
  }
  return RefuseEarlierRuns();
}

// Nothing already recorded is touched: a run directory that holds an earlier run stops the
// campaign before it starts (the ground station would append to its log).
int LiveCampaign::RefuseEarlierRuns() const {
  for (int run = 1; run <= runs_; ++run) {
    const fs::path dir =
        fs::path(out_dir_) /
        ("run_" + std::to_string(o_.first_run + static_cast<std::uint64_t>(run - 1)));
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
      std::cerr << dir.string() << ": holds an earlier run; choose another --out (nothing was "
                << "changed)\n";
      return app::kExitUsage;
    }
  }
  return kGoOn;
}

// The laboratory network: a host for the harness, one for the ground station and one per
// agent. The harness moves onto its host before it starts a thread.
int LiveCampaign::EnterLab() {
  if (!o_.netns) return kGoOn;
  std::string why;
  if (!netlab::NetLab::Available(&why)) {
    std::cerr << "--netns: " << why << "; nothing run (skipped)\n";
    return kExitSkipped;
  }
  std::vector<std::string> hosts = {"harness", "gs"};
  for (const auto& a : c_.scenario.agents) hosts.push_back(AgentHost(a.id));
  std::string error;
  c_.lab = netlab::NetLab::Create(hosts, &error);
  if (!c_.lab || !c_.lab->Enter("harness", &error) ||
      !app::MakeNodeConfig(c_.DdsOf("harness"), c_.scenario, "faults",
                           comms::kFirstToolParticipant + 2, &config_, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  return kGoOn;
}

// The fault writer and the state reader the harness picks its targets by.
int LiveCampaign::OpenEndpoints() {
  std::string error;
  node_ = comms::Node::Create(config_, &error);
  fault_w_ = node_ ? comms::Writer<comms::topics::Fault>::Create(node_.get(), &error) : nullptr;
  comms::Reader<comms::topics::State>::Callbacks cb;
  cb.on_sample = [this](const types::AgentState& s, const comms::SampleMeta&) { states_.Push(s); };
  state_r_ =
      fault_w_ ? comms::Reader<comms::topics::State>::Create(node_.get(), cb, &error) : nullptr;
  if (!state_r_) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  c_.fault_w = fault_w_.get();
  c_.states = &states_;
  return kGoOn;
}

int LiveCampaign::FlyRun(std::uint64_t seed) {
  const std::string dir = out_dir_ + "/run_" + std::to_string(seed);
  std::string error;
  if (!app::MakeDirs(dir, &error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  LiveRun run(c_, seed, dir);
  if (!run.Launch(&error) || !run.Fly(&error)) {
    std::cerr << error << "\n";
    return app::kExitFailure;
  }
  Record(seed, dir, run, JudgeLiveRun(dir, c_.scenario, c_.file.campaign, run.record(), &figures_));
  return kGoOn;
}

void LiveCampaign::Record(std::uint64_t seed,
                          const std::string& dir,
                          const LiveRun& run,
                          const LiveJudgement& j) {
  json vj = json::array();
  for (const auto& v : j.violations) {
    ++by_invariant_[campaign::ToString(v.invariant)];
    vj.push_back({{"invariant", campaign::ToString(v.invariant)}, {"detail", v.detail}});
  }
  failing_ += !j.violations.empty();
  const std::string replay = "swarm_faults run --campaign " + o_.campaign + " --first-run " +
                             std::to_string(seed) + " --runs 1" + (c_.lab ? " --netns" : "");
  verdict_runs_.push_back({{"run", seed},
                           {"dir", dir},
                           {"complete", j.complete},
                           {"network", run.network()},
                           {"faults", j.faults},
                           {"violations", vj},
                           {"replay", replay}});
  const auto& injected = run.record().injected;
  std::printf(
      "  run %llu: %s, %zu fault(s)%s\n", static_cast<unsigned long long>(seed),
      j.complete ? "mission complete" : "NOT complete", injected.size(),
      j.violations.empty()
          ? ""
          : (std::string(", VIOLATED ") + campaign::ToString(j.violations[0].invariant)).c_str());
  if (o_.verbose) {
    for (const auto& in : injected) {
      std::printf("      t=%6.1f s %-14s %s\n", in.fault.at_s, campaign::ToString(in.fault.action),
                  in.what.c_str());
    }
    for (const auto& v : j.violations) {
      std::printf("      VIOLATION %s: %s\n", campaign::ToString(v.invariant), v.detail.c_str());
    }
  }
  std::fflush(stdout);
}

int LiveCampaign::Verdict() const {
  const json verdict = {{"campaign", c_.file.campaign.name},
                        {"layer", "real processes"},
                        {"scenario", c_.scenario.name},
                        {"time_scale", c_.scale},
                        {"runs", verdict_runs_.size()},
                        {"passed", failing_ == 0},
                        {"failing_runs", failing_},
                        {"violations_by_invariant", by_invariant_},
                        {"metrics_wall_s",
                         {{"detect_at_ground_station_s", Stats(figures_.detect)},
                          {"new_leader_s", Stats(figures_.elect)},
                          {"reallocate_s", Stats(figures_.realloc)},
                          {"longest_leaderless_with_quorum_s", Stats(figures_.leaderless)}}},
                        {"elapsed_s", app::MonotonicNowS() - t_start_},
                        {"results", verdict_runs_}};
  std::ofstream(out_dir_ + "/verdict.json") << verdict.dump(2) << "\n";
  std::printf(
      "\nlive campaign %s: %zu run(s) in %.0f s: %s\n", c_.file.campaign.name.c_str(),
      verdict_runs_.size(), app::MonotonicNowS() - t_start_,
      failing_ == 0 ? "every invariant held" : (std::to_string(failing_) + " failing").c_str());
  const json& m = verdict["metrics_wall_s"];
  std::printf("  wall seconds, at time scale %g:\n", c_.scale);
  std::printf("    failure noticed by the ground station: %s\n",
              StatsLine(m["detect_at_ground_station_s"]).c_str());
  std::printf("    new leader:                            %s\n",
              StatsLine(m["new_leader_s"]).c_str());
  std::printf("    area re-allocated:                     %s\n",
              StatsLine(m["reallocate_s"]).c_str());
  std::printf("    longest leaderless spell with quorum:  %s\n",
              StatsLine(m["longest_leaderless_with_quorum_s"]).c_str());
  std::printf("verdict: %s/verdict.json\n", out_dir_.c_str());
  return failing_ == 0 ? app::kExitOk : kExitViolation;
}

int LiveCampaign::Run() {
  for (auto step : {&LiveCampaign::Prepare, &LiveCampaign::EnterLab}) {
    if (const int rc = (this->*step)(); rc != kGoOn) return rc;
  }
  std::cout << "live campaign " << c_.file.campaign.name << " on " << c_.scenario.name << ": "
            << runs_ << " run(s), time scale " << c_.scale << ", domain " << o_.dds.domain_id
            << (c_.lab ? ", a host per process (network namespaces, 10.213.0.0/24)" : ", loopback")
            << "; results in " << out_dir_ << std::endl;
  if (const int rc = OpenEndpoints(); rc != kGoOn) return rc;
  t_start_ = app::MonotonicNowS();
  for (int run = 1; run <= runs_ && !app::StopRequested(); ++run) {
    const int rc = FlyRun(o_.first_run + static_cast<std::uint64_t>(run - 1));
    if (rc != kGoOn) return rc;
  }
  return Verdict();
}

}  // namespace

int RunLive(const LiveOptions& o) { return LiveCampaign(o).Run(); }

}  // namespace swarm::faults
