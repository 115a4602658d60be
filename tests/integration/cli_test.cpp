// Every program rejects bad input with a message naming file, line, field and value, and
// exit code 2.
#include <signal.h>

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "process_util.hpp"
#include "support/test_domain.hpp"

namespace swarm::testing {
namespace {

const std::string kBad = Source("tests/data/bad_duplicate_id.yaml");
const std::string kExpected = "bad_duplicate_id.yaml:6: agents[1].id: duplicate agent id (got 1)";

TEST(CliTest, AgentRejectsABadScenario) {
  const auto r = RunProgram({Bin("swarm_agent"), "--id", "1", "--scenario", kBad});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(kExpected), std::string::npos) << r.output;
}

TEST(CliTest, GroundStationRejectsABadScenario) {
  const auto r = RunProgram({Bin("swarm_gs"), "--scenario", kBad, "--run-dir", TempDir("gsbad")});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(kExpected), std::string::npos) << r.output;
}

TEST(CliTest, LauncherRejectsABadScenarioAndStartsNothing) {
  const std::string dir = TempDir("launchbad");
  const auto r = RunProgram({Bin("swarm_launch"), "--scenario", kBad, "--run-dir", dir + "/run"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(kExpected), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("started"), std::string::npos) << r.output;
}

// A run directory that holds a run is refused before anything is written, and its files are
// left as they were.
TEST(CliTest, GroundStationAndLauncherRefuseARunDirectoryThatHoldsARun) {
  const std::string dir = TempDir("recorded");
  const std::string log = "{\"t_s\": 0.0, \"kind\": \"start\"}\n";
  {
    std::ofstream(dir + "/gs_log.jsonl") << log;
    std::ofstream(dir + "/summary.json") << "{}\n";
  }
  const std::string small = Source("tools/scenarios/small_3.yaml");
  auto r = RunProgram({Bin("swarm_gs"), "--scenario", small, "--run-dir", dir, "--headless",
                       "--timeout", "5", "--domain", std::to_string(PrivateDomain())});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir + "/gs_log.jsonl: --run-dir: holds an earlier run's log"),
            std::string::npos)
      << r.output;
  r = RunProgram({Bin("swarm_launch"), "--scenario", small, "--run-dir", dir, "--domain",
                  std::to_string(PrivateDomain())});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir + ": --run-dir: holds an earlier run"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("started"), std::string::npos) << r.output;
  // An agent's log alone is a run too, for the launcher (it would truncate it).
  const std::string agents_only = TempDir("agents_only");
  std::ofstream(agents_only + "/agent_2.log") << "earlier\n";
  r = RunProgram({Bin("swarm_launch"), "--scenario", small, "--run-dir", agents_only});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("agent_2.log"), std::string::npos) << r.output;
  EXPECT_EQ(ReadFile(dir + "/gs_log.jsonl"), log);
  EXPECT_EQ(ReadFile(dir + "/summary.json"), "{}\n");
  EXPECT_EQ(ReadFile(agents_only + "/agent_2.log"), "earlier\n");
}

// A large swarm's processes start apart (by default above comms.full_rate_agents agents).
TEST(CliTest, TheLauncherStartsAgentsApartWhenAsked) {
  const std::string dir = TempDir("stagger");
  const auto r =
      RunProgram({Bin("swarm_launch"), "--scenario", Source("tools/scenarios/small_3.yaml"),
                  "--run-dir", dir + "/run", "--stagger-ms", "400", "--start-delay", "1", "--until",
                  "elapsed>=1", "--domain", std::to_string(PrivateDomain())});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("agents start 400 ms apart; mission time 0 in 2.2 s"), std::string::npos)
      << r.output;
  // Each agent's first log line ("HH:MM:SS.mmm [agent N] ... up: ...") tells when it started.
  std::vector<double> up_s;
  for (int id : {1, 2, 3}) {
    const std::string log = ReadFile(dir + "/run/agent_" + std::to_string(id) + ".log");
    ASSERT_GE(log.size(), 12u) << "agent " << id;
    up_s.push_back(3600.0 * std::stod(log.substr(0, 2)) + 60.0 * std::stod(log.substr(3, 2)) +
                   std::stod(log.substr(6, 6)));
  }
  EXPECT_GE(up_s[1] - up_s[0], 0.35);
  EXPECT_GE(up_s[2] - up_s[1], 0.35);
}

// --resume carries a recorded run on: the log keeps what it had and grows.
TEST(CliTest, AResumedGroundStationAppendsToTheRunLog) {
  const std::string dir = TempDir("resumed");
  const std::string log = "{\"t_s\": 0.0, \"kind\": \"start\"}\n";
  std::ofstream(dir + "/gs_log.jsonl") << log;
  const auto r =
      RunProgram({Bin("swarm_gs"), "--scenario", Source("tools/scenarios/small_3.yaml"),
                  "--run-dir", dir, "--resume", "--headless", "--quiet", "--until", "elapsed>=0.2",
                  "--no-report", "--domain", std::to_string(PrivateDomain())});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string after = ReadFile(dir + "/gs_log.jsonl");
  EXPECT_EQ(after.substr(0, log.size()), log);
  EXPECT_NE(after.find("\"resumed\":true", log.size()), std::string::npos) << after;
}

// Placed on hosts, the launcher prints (or writes as a script per host) the exact command of
// every process: each speaks on its host's address and finds the others as the profile says.
TEST(CliTest, LauncherPrintsAndWritesTheCommandsOfEveryHost) {
  const std::string scenario = Source("tests/data/nine_agents.yaml");
  const std::string hosts = Source("tests/data/three_hosts.yaml");
  auto r = RunProgram({Bin("swarm_launch"), "--scenario", scenario, "--hosts", hosts, "--discovery",
                       "unicast", "--print-commands", "--run-dir", "/tmp/x"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* host : {"ground", "alpha", "bravo", "charlie"}) {
    EXPECT_NE(r.output.find(std::string("on host ") + host), std::string::npos) << host;
  }
  EXPECT_NE(r.output.find("swarm_agent --id 4 --scenario " + scenario +
                          " --wait-start --domain 42 --transport lan --lan-interface "
                          "192.168.10.12 --lan-peer 192.168.10.1 --lan-peer 192.168.10.11 "
                          "--lan-peer 192.168.10.13"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--clock-offset-ms 300"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--start-when-discovered"), std::string::npos) << r.output;
  // Static discovery goes to every process of every host, and refuses a discovery server.
  r = RunProgram({Bin("swarm_launch"), "--scenario", scenario, "--hosts", hosts, "--discovery",
                  "unicast", "--static-discovery", "--print-commands"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--lan-peer 192.168.10.13 --static-discovery"), std::string::npos)
      << r.output;
  r = RunProgram({Bin("swarm_launch"), "--scenario", scenario, "--hosts", hosts, "--discovery",
                  "server", "--static-discovery", "--print-commands"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--discovery server and --static-discovery do not mix"),
            std::string::npos)
      << r.output;
  const std::string dir = TempDir("scripts");
  r = RunProgram({Bin("swarm_launch"), "--scenario", scenario, "--hosts", hosts, "--discovery",
                  "server", "--write-scripts", dir});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string ground = ReadFile(dir + "/ground.sh");
  EXPECT_NE(ground.find("swarm_discovery --id 0 --listen 192.168.10.1:11811"), std::string::npos)
      << ground;
  EXPECT_NE(ground.find("--discovery-server 192.168.10.1:11811 --discovery-server "
                        "192.168.10.11:11812"),
            std::string::npos)
      << ground;
  EXPECT_NE(ReadFile(dir + "/alpha.sh").find("swarm_discovery --id 1"), std::string::npos);
  EXPECT_NE(ReadFile(dir + "/charlie.sh").find("--id 9"), std::string::npos);
}

TEST(CliTest, ABadPlacementNamesFileLineFieldAndValue) {
  const std::string dir = TempDir("badhosts");
  std::ofstream(dir + "/hosts.yaml")
      << "hosts:\n  - {name: ground, ground_station: true, address: 10.0.0.1}\n"
      << "  - {name: a, address: 10.0.0.2, agents: [1, 2, 3, 4, 5]}\n"
      << "  - {name: b, address: 10.0.0.300, agents: [5, 6, 7, 8, 9, 12]}\n";
  const auto r =
      RunProgram({Bin("swarm_launch"), "--scenario", Source("tests/data/nine_agents.yaml"),
                  "--hosts", dir + "/hosts.yaml", "--print-commands"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("hosts.yaml:4: hosts[2].address: must be an IPv4 address (got "
                          "'10.0.0.300')"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("hosts.yaml:4: hosts[2].agents[0]: agent already placed on host a "
                          "(got '5')"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("hosts[2].agents[5]: no such agent in the scenario nine_agents (got "
                          "'12')"),
            std::string::npos)
      << r.output;
}

TEST(CliTest, AgentNotInTheScenario) {
  const auto r = RunProgram(
      {Bin("swarm_agent"), "--id", "9", "--scenario", Source("tools/scenarios/small_3.yaml")});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("agents: no agent with id 9 (--id)"), std::string::npos) << r.output;
}

TEST(CliTest, BadUntilCondition) {
  const auto r = RunProgram({Bin("swarm_gs"), "--scenario", Source("tools/scenarios/small_3.yaml"),
                             "--until", "found>=2", "--run-dir", TempDir("gsuntil")});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--until: unknown quantity 'found'"), std::string::npos) << r.output;
}

TEST(CliTest, BadOptionValues) {
  EXPECT_EQ(RunProgram({Bin("swarm_agent"), "--id", "1", "--scenario",
                        Source("tools/scenarios/small_3.yaml"), "--transport", "carrier-pigeon"})
                .exit_code,
            2);
  EXPECT_EQ(RunProgram({Bin("swarm_launch"), "--scenario", Source("tools/scenarios/small_3.yaml"),
                        "--agents", "4"})
                .exit_code,
            2);
}

// Waits until the file at path contains text; false after timeout_s.
bool WaitForText(const std::string& path, const std::string& text, double timeout_s) {
  const double until = NowS() + timeout_s;
  while (NowS() < until) {
    if (ReadFile(path).find(text) != std::string::npos) return true;
    SleepS(0.05);
  }
  return false;
}

// Runs agent 1 (small_3, with `extra` options), waits until its log shows `ready`, then starts
// a second agent 1 with the same options and expects it to leave with code 2, the first
// running on.
void ExpectTheSecondAgentOneLeaves(const std::string& name,
                                   const std::vector<std::string>& extra,
                                   const std::string& ready) {
  const std::string dir = TempDir(name);
  std::vector<std::string> cmd = {Bin("swarm_agent"),
                                  "--id",
                                  "1",
                                  "--scenario",
                                  Source("tools/scenarios/small_3.yaml"),
                                  "--domain",
                                  std::to_string(PrivateDomain())};
  cmd.insert(cmd.end(), extra.begin(), extra.end());
  const pid_t first = Spawn(cmd, dir + "/first.log");
  ASSERT_TRUE(WaitForText(dir + "/first.log", ready, 30.0)) << ReadFile(dir + "/first.log");
  SleepS(1.0);  // it has said more than the newcomer will have when they meet
  const auto r = RunProgram(cmd, 30.0);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("agent id 1 is already in use by another process"), std::string::npos)
      << r.output;
  EXPECT_TRUE(Alive(first));
  kill(first, SIGTERM);
  EXPECT_EQ(WaitExit(first, 10.0), 0);
}

TEST(CliTest, SecondAgentWithTheSameIdFailsClearlyWhenTheFirstIsFlying) {
  // Given agent 1 flying its mission; when a second agent 1 joins mid-mission, it hears the
  // first and leaves, and the first flies on
  ExpectTheSecondAgentOneLeaves("sameid", {}, "mode search");
}

TEST(CliTest, OfTwoAgentsWaitingWithTheSameIdTheLaterOneLeaves) {
  // Given agent 1 waiting on the ground for the operator's start; when a second agent 1
  // starts, waiting too, it is the one that leaves, however long the two take to meet
  ExpectTheSecondAgentOneLeaves("sameid_waiting", {"--wait-start"}, " up: start");
}

TEST(CliTest, AnAgentStartedWithAnotherVersionOfTheScenarioLeaves) {
  // Given agent 1 waiting on the swarm's scenario
  const std::string dir = TempDir("other_scenario");
  const std::string domain = std::to_string(PrivateDomain());
  const std::string ours = Source("tools/scenarios/small_3.yaml");
  const pid_t first = Spawn(
      {Bin("swarm_agent"), "--id", "1", "--scenario", ours, "--wait-start", "--domain", domain},
      dir + "/first.log");
  ASSERT_TRUE(WaitForText(dir + "/first.log", " up: start", 30.0)) << ReadFile(dir + "/first.log");
  SleepS(1.0);  // it has said more than the newcomer will have when they meet
  // When agent 2 starts with an edited copy of the file (one more comment line)
  const std::string theirs = dir + "/small_3_edited.yaml";
  {
    std::ofstream out(theirs);
    out << ReadFile(ours) << "\n# edited on another host\n";
  }
  const auto r = RunProgram(
      {Bin("swarm_agent"), "--id", "2", "--scenario", theirs, "--wait-start", "--domain", domain},
      30.0);
  // Then it tells the operator which file disagrees and leaves with exit code 2
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("small_3_edited.yaml: this agent flies scenario"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("another file, or another version of it"), std::string::npos) << r.output;
  // And the first stays
  EXPECT_TRUE(Alive(first));
  kill(first, SIGTERM);
  EXPECT_EQ(WaitExit(first, 10.0), 0);
}

}  // namespace
}  // namespace swarm::testing
