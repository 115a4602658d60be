// swarm_faults sim from the command line: bad campaign files, a verdict written, and a failing
// seed reported with a command that replays it exactly.
#include <signal.h>

#include <regex>

#include <gtest/gtest.h>

#include "process_util.hpp"

namespace swarm::testing {
namespace {

using nlohmann::json;

TEST(FaultsTest, ABadCampaignFileNamesFileLineFieldAndValue) {
  const auto r = RunProgram({Bin("swarm_faults"), "sim", "--campaign",
                             Source("tests/data/bad_campaign.yaml"), "--out", TempDir("badc")});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad_campaign.yaml:7: random.actions[1]: must be one of: kill"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(got 'meteor')"), std::string::npos) << r.output;
}

// True once pid has exec'd `program` (its /proc command line names it).
bool Runs(pid_t pid, const std::string& program) {
  return ReadFile("/proc/" + std::to_string(pid) + "/cmdline").find(program) != std::string::npos;
}

TEST(FaultsTest, InjectKillSignalsTheProcessOfThatAgentAndNoOther) {
  const std::string scenario = Source("tools/scenarios/small_3.yaml");
  const std::string dir = TempDir("inject_kill");
  const pid_t one =
      Spawn({Bin("swarm_agent"), "--id", "1", "--scenario", scenario, "--domain", "93"},
            dir + "/agent1.log");
  const pid_t two =
      Spawn({Bin("swarm_agent"), "--id", "2", "--scenario", scenario, "--domain", "93"},
            dir + "/agent2.log");
  const double deadline = NowS() + 30.0;
  while (NowS() < deadline && !(Runs(one, "swarm_agent") && Runs(two, "swarm_agent"))) SleepS(0.02);
  ASSERT_TRUE(Runs(two, "swarm_agent"));
  // Another domain's agent 2 is not this one.
  auto r = RunProgram({Bin("swarm_faults"), "inject", "--scenario", scenario, "--target", "2",
                       "--kind", "kill", "--domain", "94"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(Alive(two));
  r = RunProgram({Bin("swarm_faults"), "inject", "--scenario", scenario, "--target", "2", "--kind",
                  "kill", "--domain", "93"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("agent 2 (pid " + std::to_string(two) + ") sent signal 9"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(WaitExit(two, 30.0), 128 + 9);
  EXPECT_TRUE(Alive(one));
  // Agent 3 is not running; agent 0 is every agent, which a kill does not take.
  r = RunProgram({Bin("swarm_faults"), "inject", "--scenario", scenario, "--target", "3", "--kind",
                  "kill", "--domain", "93"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("kill: no swarm_agent --id 3"), std::string::npos) << r.output;
  r = RunProgram({Bin("swarm_faults"), "inject", "--scenario", scenario, "--target", "0", "--kind",
                  "kill", "--domain", "93"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  ::kill(one, SIGTERM);
  EXPECT_GE(WaitExit(one, 30.0), 0);
}

TEST(FaultsTest, AMissingCampaignFileIsAUsageError) {
  const auto r = RunProgram({Bin("swarm_faults"), "sim", "--campaign", "/nonexistent.yaml"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent.yaml: cannot open the campaign file"), std::string::npos)
      << r.output;
}

// Seeds the long campaign found failing, each fixed in the swarm: a muted leader back on the
// air (110), a leader cut off when the allocation it missed was issued (1656), homeward transits
// over another's base while it descended (3017, 7443, 3211). Replayed, every invariant holds.
TEST(FaultsTest, TheSeedsTheLongCampaignFoundReplayClean) {
  for (const char* seed : {"110", "1656", "3017", "3211", "7443"}) {
    const auto r = RunProgram(
        {Bin("swarm_faults"), "sim", "--campaign", Source("tools/campaigns/mixed_small.yaml"),
         "--seed", seed, "--verbose", "--out", TempDir(std::string("seed") + seed)},
        120.0);
    EXPECT_EQ(r.exit_code, 0) << "seed " << seed << ":\n" << r.output;
  }
}

TEST(FaultsTest, AFailingSeedIsPrintedWithACommandThatReplaysIt) {
  const std::string dir = TempDir("strict");
  const auto r = RunProgram({Bin("swarm_faults"), "sim", "--campaign",
                             Source("tests/data/strict_campaign.yaml"), "--out", dir, "--quiet"},
                            120.0);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  const json verdict = json::parse(ReadFile(dir + "/verdict.json"));
  EXPECT_FALSE(verdict["passed"].get<bool>());
  EXPECT_EQ(verdict["seeds"], 3);
  ASSERT_GE(verdict["failing"].size(), 1u);
  const json& first = verdict["failing"][0];
  EXPECT_EQ(first["violations"][0]["invariant"], "leader_within_bound");
  const std::string replay = first["replay"];
  EXPECT_NE(r.output.find(replay), std::string::npos) << "printed: " << r.output;
  // The replay line, run, fails the same way at the same time.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(replay, m, std::regex("--seed ([0-9]+)"))) << replay;
  const std::string again_dir = TempDir("strict_again");
  const auto again = RunProgram(
      {Bin("swarm_faults"), "sim", "--campaign", Source("tests/data/strict_campaign.yaml"),
       "--seed", m[1].str(), "--verbose", "--out", again_dir},
      120.0);
  EXPECT_EQ(again.exit_code, 4) << again.output;
  const json run = json::parse(ReadFile(again_dir + "/run.json"));
  EXPECT_EQ(run["violations"], first["violations"]);
  EXPECT_EQ(run["faults"], first["faults"]);
  EXPECT_EQ(run["mission_time_s"], first["mission_time_s"]);
  EXPECT_NE(again.output.find("VIOLATION leader_within_bound"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace swarm::testing
