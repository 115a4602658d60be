// Whole missions with real agent processes over real DDS (private domain, loopback): the
// swarm finds every survivor, reports each once, and completes through the death of a
// searcher, of its leader, and of the ground station.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include "process_util.hpp"
#include "support/test_domain.hpp"

namespace swarm::testing {
namespace {

using nlohmann::json;

std::vector<std::string> Dds() {
  return {"--domain", std::to_string(PrivateDomain()), "--transport", "udp"};
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::string kScenario = "tests/data/mission_3.yaml";

// A mission epoch 1.5 s from now (wall clock, ns), as swarm_launch would give it.
std::string EpochSoon() {
  return std::to_string(
      static_cast<long long>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::system_clock::now().time_since_epoch())
                                 .count()) +
      1'500'000'000LL);
}

// Agents 1-3 of `scenario` on `epoch`, each logging to dir/agent_ID.log.
std::vector<pid_t> SpawnAgents(const std::string& scenario,
                               const std::string& epoch,
                               const std::vector<std::string>& dds,
                               const std::string& dir) {
  std::vector<pid_t> agents;
  for (int id = 1; id <= 3; ++id) {
    agents.push_back(Spawn(Join({Bin("swarm_agent"), "--id", std::to_string(id), "--scenario",
                                 scenario, "--epoch-unix-ns", epoch},
                                dds),
                           dir + "/agent_" + std::to_string(id) + ".log"));
  }
  return agents;
}

// The newest state sample of the run log satisfying pred, or null.
template <typename Pred>
json WaitForState(const std::string& log, double timeout_s, Pred pred) {
  const double deadline = NowS() + timeout_s;
  while (NowS() < deadline) {
    for (const auto& r : ReadJsonLines(log)) {
      if (r.value("kind", "") == "sample" && r["topic"] == "swarm/state" && pred(r["sample"])) {
        return r["sample"];
      }
    }
    SleepS(0.05);
  }
  return nullptr;
}

// Every survivor found once, the whole area covered, nothing false. An agent the test killed
// (the ground station cannot know why it fell silent) is the verdict's one loss.
void ExpectFoundAll(const json& mission, int killed = 0) {
  if (killed == 0) {
    EXPECT_TRUE(mission["complete"].get<bool>()) << mission.dump(1);
    EXPECT_EQ(mission["outcome"], "complete");
  } else {
    EXPECT_EQ(mission["outcome"], "complete_with_losses") << mission.dump(1);
    ASSERT_EQ(mission["reasons"].size(), 1u) << mission.dump(1);
    EXPECT_EQ(mission["reasons"][0]["code"], "agent_lost");
    EXPECT_NE(mission["reasons"][0]["text"].get<std::string>().find("agent " +
                                                                    std::to_string(killed) + " "),
              std::string::npos);
  }
  EXPECT_DOUBLE_EQ(mission["coverage"].get<double>(), 1.0);
  EXPECT_EQ(mission["survivors_found"], 3);
  EXPECT_EQ(mission["survivors_reported"], 3);
  EXPECT_EQ(mission["detections"].size(), 3u) << "one report per survivor";
  EXPECT_EQ(mission["false_reports"], 0);
}

TEST(MissionTest, ThreeAgentsFindEverySurvivorAndTheReportIsWritten) {
  const std::string dir = TempDir("mission");
  const auto r = RunProgram(
      Join({Bin("swarm_launch"), "--scenario", Source(kScenario), "--run-dir", dir}, Dds()), 120.0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json summary = json::parse(ReadFile(dir + "/summary.json"));
  EXPECT_EQ(summary["reason"], "until");
  ExpectFoundAll(summary["mission"]);
  const std::string report = ReadFile(dir + "/report.html");
  EXPECT_NE(report.find("mission complete"), std::string::npos);
  EXPECT_GE(std::count(report.begin(), report.end(), '<'), 100);
  EXPECT_NE(report.find("<svg"), std::string::npos);
  for (const auto& c : json::parse(ReadFile(dir + "/launch.json"))) {
    EXPECT_TRUE(c["clean"].get<bool>()) << c.dump();
  }
  // A replay of the run log gives the same account of the mission, written beside it.
  const auto replay = RunProgram(
      {Bin("swarm_gs"), "--scenario", Source(kScenario), "--replay", dir + "/gs_log.jsonl"}, 60.0);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const json again = json::parse(ReadFile(dir + "/replay/summary.json"));
  for (const char* k : {"complete", "coverage", "search_complete_s", "survivors_found",
                        "survivors_reported", "false_reports", "leader", "term"}) {
    EXPECT_EQ(again["mission"][k], summary["mission"][k]) << k;
  }
  EXPECT_EQ(again["records_unreadable"], 0);
  EXPECT_NE(ReadFile(dir + "/replay/report.html").find("mission complete"), std::string::npos);
  // It never writes over the recorded run.
  EXPECT_EQ(RunProgram({Bin("swarm_gs"), "--scenario", Source(kScenario), "--replay",
                        dir + "/gs_log.jsonl", "--run-dir", dir},
                       60.0)
                .exit_code,
            2);
}

// Launches the mission and kills the agent `choose` picks from a state sample, mid-search.
json MissionWithAKill(const std::string& name,
                      const std::function<int(const json& state)>& choose,
                      int* killed,
                      const std::vector<std::string>& dds = Dds(),
                      std::string* run_dir = nullptr) {
  const std::string dir = TempDir(name);
  if (run_dir) *run_dir = dir + "/run";
  const pid_t launcher = Spawn(
      Join({Bin("swarm_launch"), "--scenario", Source(kScenario), "--run-dir", dir + "/run"}, dds),
      dir + "/launcher.out");
  int victim = 0;
  const json s = WaitForState(dir + "/run/gs_log.jsonl", 30.0, [&](const json& st) {
    victim = choose(st);
    return victim > 0;
  });
  EXPECT_FALSE(s.is_null()) << ReadFile(dir + "/launcher.out");
  const auto pids = ChildPids(ReadFile(dir + "/launcher.out"));
  EXPECT_EQ(pids.size(), 4u);
  if (s.is_null() || pids.size() != 4u) {
    kill(launcher, SIGINT);
    WaitExit(launcher, 20.0);
    return nullptr;
  }
  *killed = victim;
  kill(pids[static_cast<size_t>(victim - 1)], SIGKILL);
  // The mission goes on and completes without it, with its loss: the launcher says so.
  EXPECT_EQ(WaitExit(launcher, 120.0), 4) << ReadFile(dir + "/launcher.out");
  return json::parse(ReadFile(dir + "/run/summary.json"));
}

TEST(MissionTest, AKilledSearcherStillEndsWithFullCoverageAndEverySurvivorOnce) {
  int killed = 0;
  // Agent 2, once it is sweeping.
  const json summary = MissionWithAKill(
      "kill_searcher",
      [](const json& st) {
        return st["agent_id"] == 2 && st["mode"] == "search" &&
                       st["mission_time_s"].get<double>() > 40.0
                   ? 2
                   : 0;
      },
      &killed);
  ASSERT_FALSE(summary.is_null());
  ExpectFoundAll(summary["mission"], killed);
  EXPECT_EQ(summary["lost_agents"], 1);
}

// The leader, once the mission is 40 s in.
int TheLeaderMidSearch(const json& st) {
  return st["mission_time_s"].get<double>() > 40.0 && st["leader_id"].get<int>() > 0
             ? st["leader_id"].get<int>()
             : 0;
}

TEST(MissionTest, AKilledLeaderIsReplacedAndTheMissionCompletes) {
  int killed = 0;
  const json summary = MissionWithAKill("kill_leader", TheLeaderMidSearch, &killed);
  ASSERT_FALSE(summary.is_null());
  ExpectFoundAll(summary["mission"], killed);
  EXPECT_NE(summary["mission"]["leader"].get<int>(), killed);
  EXPECT_GT(summary["mission"]["term"].get<int>(), 1);
}

// The same under static discovery, every process of the swarm started with the flag by the
// launcher: endpoints matched from the topic list, and a leader lost all the same.
TEST(MissionTest, UnderStaticDiscoveryAKilledLeaderIsReplacedAndTheMissionCompletes) {
  int killed = 0;
  std::string run;
  const json summary = MissionWithAKill("static_kill_leader", TheLeaderMidSearch, &killed,
                                        Join(Dds(), {"--static-discovery"}), &run);
  ASSERT_FALSE(summary.is_null());
  for (int id = 1; id <= 3; ++id) {
    EXPECT_NE(ReadFile(run + "/agent_" + std::to_string(id) + ".log").find("static discovery"),
              std::string::npos)
        << "agent " << id << " was not started with static discovery";
  }
  ExpectFoundAll(summary["mission"], killed);
  EXPECT_NE(summary["mission"]["leader"].get<int>(), killed);
  EXPECT_GT(summary["mission"]["term"].get<int>(), 1);
}

TEST(MissionTest, AnInjectedMotorCutBringsAnAgentDownAndTheMissionCompletes) {
  const std::string dir = TempDir("fault");
  const pid_t launcher = Spawn(Join({Bin("swarm_launch"), "--scenario", Source(kScenario),
                                     "--run-dir", dir + "/run", "--accept-faults"},
                                    Dds()),
                               dir + "/launcher.out");
  // Agent 2 loses motor 1 at mission time 40 s (ahead of when the command lands).
  const auto r =
      RunProgram(Join({Bin("swarm_faults"), "inject", "--scenario", Source(kScenario), "--target",
                       "2", "--kind", "motor", "--index", "1", "--magnitude", "0", "--at", "40"},
                      Dds()),
                 30.0);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(WaitExit(launcher, 120.0), 0) << ReadFile(dir + "/launcher.out");
  const json summary = json::parse(ReadFile(dir + "/run/summary.json"));
  ExpectFoundAll(summary["mission"]);
  bool accepted = false;
  for (const auto& rec : ReadJsonLines(dir + "/run/gs_log.jsonl")) {
    if (rec.value("topic", "") == "swarm/event" && rec["sample"]["code"] == "fault_accepted") {
      accepted = rec["sample"]["source_id"] == 2;
    }
  }
  EXPECT_TRUE(accepted);
  for (const auto& a : summary["agents"]) {
    if (a["id"] == 2) {
      EXPECT_EQ(a["last_state"]["mode"], "failed") << a.dump();
    }
  }
}

TEST(MissionTest, TheSwarmOutlivesTheGroundStationAndARestartedOneCatchesUp) {
  const std::string dir = TempDir("gs_restart");
  const std::string scenario = Source(kScenario);
  const std::string epoch = EpochSoon();
  const std::vector<pid_t> agents = SpawnAgents(scenario, epoch, Dds(), dir);
  const pid_t gs1 = Spawn(Join({Bin("swarm_gs"), "--scenario", scenario, "--run-dir", dir + "/gs1",
                                "--quiet", "--epoch-unix-ns", epoch},
                               Dds()),
                          dir + "/gs1.out");
  // The first ground station hears the swarm, then dies before the first survivor is found.
  ASSERT_FALSE(WaitForState(dir + "/gs1/gs_log.jsonl", 20.0, [](const json& st) {
                 return st["mission_time_s"].get<double>() > 5.0;
               }).is_null());
  kill(gs1, SIGKILL);
  EXPECT_EQ(WaitExit(gs1, 5.0), 128 + SIGKILL);
  // The swarm searches on without it; a new one starts well after survivors were reported.
  SleepS(4.0);
  const auto r = RunProgram(
      Join({Bin("swarm_gs"), "--scenario", scenario, "--run-dir", dir + "/gs2", "--quiet",
            "--until", "mission-complete", "--timeout", "90", "--epoch-unix-ns", epoch},
           Dds()),
      120.0);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json summary = json::parse(ReadFile(dir + "/gs2/summary.json"));
  ExpectFoundAll(summary["mission"]);
  // It got reports made before it existed.
  double first = 1e9;
  for (const auto& d : summary["mission"]["detections"]) {
    first = std::min(first, d["mission_time_s"].get<double>());
  }
  EXPECT_LT(first, 5.0 * 25.0) << "the earliest report should predate the restart";
  for (pid_t p : agents) {
    kill(p, SIGTERM);
    EXPECT_EQ(WaitExit(p, 10.0), 0);
  }
}

TEST(MissionTest, ASearcherLandedByTheOperatorHandsItsAreaOnAndTheMissionCompletes) {
  // Given a three-searcher mission whose ground station lands agent 2 where it is at 40 s
  const std::string dir = TempDir("land_one");
  const std::string scenario = Source(kScenario);
  const std::string epoch = EpochSoon();
  const auto dds = Dds();
  const std::vector<pid_t> agents = SpawnAgents(scenario, epoch, dds, dir);
  const auto r = RunProgram(Join({Bin("swarm_gs"), "--scenario", scenario, "--run-dir", dir + "/gs",
                                  "--quiet", "--until", "mission-complete", "--timeout", "120",
                                  "--epoch-unix-ns", epoch, "--command-at", "40:land:2"},
                                 dds),
                            150.0);
  // Then the others search its area, and the mission completes with everything found
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json summary = json::parse(ReadFile(dir + "/gs/summary.json"));
  ExpectFoundAll(summary["mission"]);
  for (const auto& a : summary["agents"]) {
    if (a["id"] == 2) {
      EXPECT_EQ(a["last_state"]["mode"], "landed") << a.dump();
    }
  }
  EXPECT_NE(ReadFile(dir + "/agent_2.log").find("lands where it is (operator command)"),
            std::string::npos);
  for (pid_t p : agents) {
    kill(p, SIGTERM);
    EXPECT_EQ(WaitExit(p, 10.0), 0);
  }
}

TEST(MissionTest, AScriptedCommandThatCannotBeReadIsRefusedAtOnce) {
  const auto r = RunProgram(
      {Bin("swarm_gs"), "--scenario", Source(kScenario), "--command-at", "soon:land:2"}, 10.0);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--command-at: T must be a mission time in seconds, 0 or more (got "
                          "'soon:land:2')"),
            std::string::npos)
      << r.output;
  const auto s = RunProgram(
      {Bin("swarm_gs"), "--scenario", Source(kScenario), "--command-at", "40:land:9"}, 10.0);
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("agents: no agent with id 9 (--command-at 40:land:9)"), std::string::npos)
      << s.output;
}

}  // namespace
}  // namespace swarm::testing
