// Real agent processes and the ground station over real DDS, on a private domain on loopback.
#include <signal.h>

#include <map>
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

template <typename... Parts>
std::vector<std::string> Cmd(std::vector<std::string> base, Parts... more) {
  for (const auto& extra : {std::vector<std::string>(more)...}) {
    base.insert(base.end(), extra.begin(), extra.end());
  }
  return base;
}

// Member events of the ground station's run log, as (event, agent) -> first t_s.
std::map<std::pair<std::string, int>, double> MemberEvents(const std::string& log) {
  std::map<std::pair<std::string, int>, double> out;
  for (const auto& r : ReadJsonLines(log)) {
    if (r.value("kind", "") != "member") continue;
    out.emplace(std::make_pair(r["event"].get<std::string>(), r["agent_id"].get<int>()),
                r["t_s"].get<double>());
  }
  return out;
}

// Polls until pred(log) holds; returns false after timeout_s.
template <typename Pred>
bool WaitForLog(const std::string& log, double timeout_s, Pred pred) {
  const double deadline = NowS() + timeout_s;
  while (NowS() < deadline) {
    if (pred(MemberEvents(log))) return true;
    SleepS(0.02);
  }
  return false;
}

bool AllJoined(const std::map<std::pair<std::string, int>, double>& ev, int n) {
  for (int id = 1; id <= n; ++id) {
    if (!ev.count({"joined", id})) return false;
  }
  return true;
}

TEST(SwarmTest, KilledAgentIsMarkedLostWithinTwoSecondsWhileOthersKeepPublishing) {
  const std::string dir = TempDir("kill");
  const std::string scenario = Source("tests/data/five_agents.yaml");
  const std::string log = dir + "/gs_log.jsonl";
  std::map<int, pid_t> agents;
  for (int id = 1; id <= 5; ++id) {
    agents[id] =
        Spawn(Cmd({Bin("swarm_agent"), "--id", std::to_string(id), "--scenario", scenario}, Dds()),
              dir + "/agent_" + std::to_string(id) + ".log");
  }
  const pid_t gs = Spawn(
      Cmd({Bin("swarm_gs"), "--scenario", scenario, "--run-dir", dir, "--quiet", "--timeout", "90"},
          Dds()),
      dir + "/gs.out");

  // Given all five agents discovered by the ground station
  ASSERT_TRUE(WaitForLog(log, 15.0, [](const auto& ev) { return AllJoined(ev, 5); }))
      << ReadFile(dir + "/gs.out");

  // When agent 3 is killed without a chance to say goodbye
  const double killed_at = NowS();
  ASSERT_EQ(kill(agents[3], SIGKILL), 0);

  // Then the ground station marks it lost within 2 s
  ASSERT_TRUE(WaitForLog(log, 5.0, [](const auto& ev) { return ev.count({"lost", 3}) > 0; }));
  const double detection_s = NowS() - killed_at;
  EXPECT_LE(detection_s, 2.0);
  std::cout << "[ figure ] agent 3 marked lost " << detection_s << " s after SIGKILL\n";
  EXPECT_EQ(WaitExit(agents[3], 5.0), 128 + SIGKILL);

  // And the other four keep publishing and are never suspected or lost.
  SleepS(1.5);
  const auto events = MemberEvents(log);
  const double lost_t = events.at({"lost", 3});
  std::map<int, int> after;
  for (const auto& r : ReadJsonLines(log)) {
    if (r.value("kind", "") == "sample" && r["topic"] == "swarm/state" && r["t_s"] > lost_t) {
      after[r["sample"]["agent_id"].get<int>()]++;
    }
  }
  for (int id : {1, 2, 4, 5}) {
    EXPECT_GE(after[id], 8) << "agent " << id << " after the loss";  // 10 Hz for 1.5 s
    EXPECT_FALSE(events.count({"lost", id})) << "agent " << id;
    EXPECT_FALSE(events.count({"suspected", id})) << "agent " << id;
  }
  EXPECT_EQ(after[3], 0);

  // The ground station exits on SIGTERM with a summary that records the loss.
  kill(gs, SIGTERM);
  EXPECT_EQ(WaitExit(gs, 10.0), 0);
  const json summary = json::parse(ReadFile(dir + "/summary.json"));
  EXPECT_EQ(summary["discovered_agents"], 5);
  EXPECT_EQ(summary["lost_agents"], 1);
  EXPECT_EQ(summary["agents"][2]["status"], "lost");
  EXPECT_EQ(summary["agents"][0]["status"], "alive");
  EXPECT_EQ(summary["readers"]["swarm/state"]["rejected"], 0);
  for (int id : {1, 2, 4, 5}) {
    kill(agents[id], SIGTERM);
    EXPECT_EQ(WaitExit(agents[id], 10.0), 0) << "agent " << id;
  }
}

TEST(SwarmTest, LauncherRunsAScenarioAndEveryProcessExitsCleanly) {
  const std::string dir = TempDir("launch");
  const auto r =
      RunProgram(Cmd({Bin("swarm_launch"), "--scenario", Source("tools/scenarios/small_3.yaml"),
                      "--run-dir", dir, "--timeout", "30"},
                     Dds()),
                 60.0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3/3 discovered"), std::string::npos) << r.output;
  const json summary = json::parse(ReadFile(dir + "/summary.json"));
  EXPECT_EQ(summary["until_met"], true);
  const json launch = json::parse(ReadFile(dir + "/launch.json"));
  ASSERT_EQ(launch.size(), 4u);  // three agents and the ground station
  for (const auto& c : launch) EXPECT_TRUE(c["clean"].get<bool>()) << c.dump();
}

// Starts the launcher on small_3 with no end condition and waits until all three are seen.
pid_t StartLongLaunch(const std::string& dir, std::vector<pid_t>* children) {
  const pid_t launcher =
      Spawn(Cmd({Bin("swarm_launch"), "--scenario", Source("tools/scenarios/small_3.yaml"),
                 "--run-dir", dir + "/run", "--until", "elapsed>=600", "--timeout", "600"},
                Dds()),
            dir + "/launcher.out");
  const bool seen =
      WaitForLog(dir + "/run/gs_log.jsonl", 15.0, [](const auto& ev) { return AllJoined(ev, 3); });
  *children = ChildPids(ReadFile(dir + "/launcher.out"));
  EXPECT_TRUE(seen) << ReadFile(dir + "/launcher.out");
  EXPECT_EQ(children->size(), 4u) << ReadFile(dir + "/launcher.out");
  return launcher;
}

TEST(SwarmTest, InterruptedLauncherStopsEveryChildCleanly) {
  const std::string dir = TempDir("sigint");
  std::vector<pid_t> children;
  const pid_t launcher = StartLongLaunch(dir, &children);
  // When the operator presses Ctrl-C
  kill(launcher, SIGINT);
  // Then the launcher stops everything in order and exits 0 with clean children
  EXPECT_EQ(WaitExit(launcher, 20.0), 0) << ReadFile(dir + "/launcher.out");
  for (pid_t p : children) EXPECT_FALSE(Alive(p)) << "pid " << p;
  const json launch = json::parse(ReadFile(dir + "/run/launch.json"));
  for (const auto& c : launch) EXPECT_TRUE(c["clean"].get<bool>()) << c.dump();
}

TEST(SwarmTest, KilledLauncherLeavesNoOrphans) {
  const std::string dir = TempDir("orphans");
  std::vector<pid_t> children;
  const pid_t launcher = StartLongLaunch(dir, &children);
  // When the launcher itself is killed outright
  kill(launcher, SIGKILL);
  EXPECT_EQ(WaitExit(launcher, 5.0), 128 + SIGKILL);
  // Then every child it started ends by itself within 3 s
  const double deadline = NowS() + 3.0;
  std::set<pid_t> alive(children.begin(), children.end());
  while (!alive.empty() && NowS() < deadline) {
    for (auto it = alive.begin(); it != alive.end();)
      it = Alive(*it) ? std::next(it) : alive.erase(it);
    SleepS(0.05);
  }
  EXPECT_TRUE(alive.empty()) << alive.size() << " orphans left";
  for (pid_t p : alive) kill(p, SIGKILL);
}

}  // namespace
}  // namespace swarm::testing
