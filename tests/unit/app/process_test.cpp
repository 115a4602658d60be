// Process plumbing: a teardown that hangs (a middleware deadlock) still ends the process.
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <string>

#include <gtest/gtest.h>

#include "swarm/app/process.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::app {
namespace {

TEST(ExitIfTeardownHangs, AHungTeardownEndsWithTheGivenCode) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ExitIfTeardownHangs(0.2, 7);
    for (;;) pause();  // a teardown that never returns
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST(ExitIfTeardownHangs, AQuickExitIsNotDisturbed) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ExitIfTeardownHangs(5.0, 7);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

// A crash leaves the stack on stderr, and still ends the process by its signal.
[[gnu::noinline]] void Crash() { raise(SIGSEGV); }

TEST(InstallCrashReport, AFatalSignalWritesTheStackAndEndsTheProcessByIt) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    InstallCrashReport();
    Crash();
    _exit(0);
  }
  close(fds[1]);
  std::string err;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) err.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGSEGV);
  EXPECT_NE(err.find("fatal signal 11"), std::string::npos) << err;
  EXPECT_NE(err.find("#0 "), std::string::npos) << err;
  EXPECT_NE(err.find("swarm_unit_tests +0x"), std::string::npos) << "frames name their module";
}

TEST(MakeNodeConfig, ALargeSwarmsStatesAndAnnouncementsComeLessOften) {
  const std::string head = R"(name: big
area: {x_min_m: 0, y_min_m: 0, x_max_m: 1000, y_max_m: 1000}
base_enu_m: [500, 0]
agents:
)";
  auto scenario_of = [&](int n, const std::string& comms) {
    std::string text = head;
    if (!comms.empty()) text = "comms: " + comms + "\n" + text;
    for (int i = 1; i <= n; ++i) {
      text += "  - {id: " + std::to_string(i) + ", role: search, start_enu_m: [" +
              std::to_string(5 * i) + ", 5, 0]}\n";
    }
    return mission::ParseScenario(text, "big.yaml");
  };
  DdsOptions o;
  comms::NodeConfig small, large;
  std::string error;
  ASSERT_TRUE(MakeNodeConfig(o, scenario_of(25, ""), "agent", 1, &small, &error)) << error;
  ASSERT_TRUE(MakeNodeConfig(o, scenario_of(75, ""), "agent", 1, &large, &error)) << error;
  EXPECT_DOUBLE_EQ(small.timing.state_period_s, 0.1);
  EXPECT_DOUBLE_EQ(large.timing.state_period_s, 0.3);
  EXPECT_DOUBLE_EQ(large.participant_lease_s, 3.0 * small.participant_lease_s);
  EXPECT_DOUBLE_EQ(large.announcement_period_s, 3.0 * small.announcement_period_s);
  comms::NodeConfig raised;
  ASSERT_TRUE(
      MakeNodeConfig(o, scenario_of(75, "{full_rate_agents: 100}"), "agent", 1, &raised, &error));
  EXPECT_DOUBLE_EQ(raised.timing.state_period_s, 0.1);
  // Static discovery reaches the node, and refuses a discovery server by the flags' names.
  DdsOptions static_options;
  static_options.static_discovery = true;
  comms::NodeConfig known;
  ASSERT_TRUE(MakeNodeConfig(static_options, scenario_of(25, ""), "agent", 1, &known, &error))
      << error;
  EXPECT_TRUE(known.static_discovery);
  // It announces its participant less often, and notices a lost member as soon.
  EXPECT_DOUBLE_EQ(known.announcement_period_s,
                   kStaticAnnouncementFactor * small.announcement_period_s);
  EXPECT_DOUBLE_EQ(MemberLostAfterS(known), MemberLostAfterS(small));
  static_options.discovery_servers = {"127.0.0.1:11811"};
  EXPECT_FALSE(MakeNodeConfig(static_options, scenario_of(25, ""), "agent", 1, &known, &error));
  EXPECT_NE(error.find("--static-discovery and --discovery-server"), std::string::npos) << error;
  // A period the state QoS cannot take is refused with the fields that made it.
  comms::NodeConfig slow;
  EXPECT_FALSE(MakeNodeConfig(o, scenario_of(75, "{state_rate_hz: 1}"), "agent", 1, &slow, &error));
  EXPECT_NE(error.find("comms.state_rate_hz"), std::string::npos) << error;
  EXPECT_NE(error.find("75 agents"), std::string::npos) << error;
}

TEST(DefaultRunDir, IsTheNameAndTheLocalTimeUnderTheGivenFolder) {
  const std::string stamp = LocalTimeStamp();
  ASSERT_EQ(stamp.size(), 15u) << stamp;  // YYYYmmdd-HHMMSS
  EXPECT_EQ(stamp[8], '-');
  for (size_t i = 0; i < stamp.size(); ++i) {
    if (i != 8) {
      EXPECT_TRUE(stamp[i] >= '0' && stamp[i] <= '9') << stamp;
    }
  }
  const std::string run = DefaultRunDir("case_study");
  EXPECT_EQ(run.rfind("runs/case_study-", 0), 0u) << run;
  EXPECT_EQ(run.size(), std::string("runs/case_study-").size() + 15u);
  const std::string fuzz = DefaultRunDir("fuzz", "runs/faults");
  EXPECT_EQ(fuzz.rfind("runs/faults/fuzz-", 0), 0u) << fuzz;
}

}  // namespace
}  // namespace swarm::app
