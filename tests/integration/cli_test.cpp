// Every program rejects bad input with a message naming file, line, field and value, and
// exit code 2.
#include <signal.h>

#include <gtest/gtest.h>

#include "../test_domain.hpp"
#include "process_util.hpp"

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

TEST(CliTest, SecondAgentWithTheSameIdFailsClearly) {
  // Given agent 1 running on a private domain
  const std::string dir = TempDir("sameid");
  const std::vector<std::string> cmd = {Bin("swarm_agent"),
                                        "--id",
                                        "1",
                                        "--scenario",
                                        Source("tools/scenarios/small_3.yaml"),
                                        "--domain",
                                        std::to_string(PrivateDomain())};
  const pid_t first = Spawn(cmd, dir + "/first.log");
  SleepS(2.5);  // past its start-up grace: it is the established one
  // When a second agent 1 starts, it hears the first and refuses to join
  const auto r = RunProgram(cmd, 20.0);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("agent id 1 is already in use by another process"), std::string::npos)
      << r.output;
  // And the first keeps running
  EXPECT_TRUE(Alive(first));
  kill(first, SIGTERM);
  EXPECT_EQ(WaitExit(first, 10.0), 0);
}

}  // namespace
}  // namespace swarm::testing
