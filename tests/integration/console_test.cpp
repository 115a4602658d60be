// The operator console in a real terminal (tmux), with real agent processes over DDS: the
// roster renders, a start and a hold make the round trip to every agent and back, the run log
// records the commands and their answers, and the replay of that log gives the live figures.
#include <signal.h>
#include <stdlib.h>

#include <regex>

#include <gtest/gtest.h>

#include "process_util.hpp"
#include "support/test_domain.hpp"

namespace swarm::testing {
namespace {

using nlohmann::json;

const std::string kScenario = "tests/data/mission_3.yaml";

std::vector<std::string> Dds() {
  return {"--domain", std::to_string(PrivateDomain()), "--transport", "udp"};
}

std::string Quote(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "'" : " '") + a + "'";
  return s;
}

// Kills what it holds when the test ends, however it ends (an ASSERT returns early).
struct Reaper {
  std::vector<pid_t> pids;
  ~Reaper() {
    for (pid_t p : pids) {
      if (Alive(p)) kill(p, SIGKILL);
    }
    for (pid_t p : pids) WaitExit(p, 5.0);
  }
};

// Where tmux is; empty when it is not installed.
std::string TmuxPath() {
  std::string out = RunProgram({"/bin/sh", "-c", "command -v tmux"}, 10.0).output;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

// One detached tmux session on a private server socket, killed at the end.
class Tmux {
 public:
  Tmux(const std::string& tmux, const std::string& name)
      : tmux_(tmux), socket_("swarm-test-" + std::to_string(getpid())), name_(name) {}
  ~Tmux() { RunProgram({tmux_, "-L", socket_, "kill-server"}, 10.0); }
  bool Start(const std::vector<std::string>& argv) {
    // TERM for curses; the shell keeps the pane open after the program ends, for the record.
    return RunProgram({tmux_, "-L", socket_, "new-session", "-d", "-s", name_, "-x", "160", "-y",
                       "50", "env TERM=xterm-256color " + Quote(argv) + "; sleep 60"},
                      10.0)
               .exit_code == 0;
  }
  std::string Screen() {
    return RunProgram({tmux_, "-L", socket_, "capture-pane", "-p", "-t", name_}, 10.0).output;
  }
  void Keys(const std::string& keys) {
    if (!keys.empty()) RunProgram({tmux_, "-L", socket_, "send-keys", "-t", name_, keys}, 10.0);
  }
  // Sends keys, then waits for the screen to match; the screen goes into *screen.
  bool Step(const std::string& keys,
            const std::string& pattern,
            double timeout_s,
            std::string* screen) {
    Keys(keys);
    bool found = false;
    *screen = WaitFor(pattern, timeout_s, &found);
    return found;
  }
  // Polls the screen until it matches; the last screen either way.
  std::string WaitFor(const std::string& pattern, double timeout_s, bool* found) {
    const std::regex re(pattern);
    const double deadline = NowS() + timeout_s;
    std::string screen;
    while (NowS() < deadline) {
      screen = Screen();
      if (std::regex_search(screen, re)) {
        *found = true;
        return screen;
      }
      SleepS(0.2);
    }
    *found = false;
    return screen;
  }

 private:
  std::string tmux_;
  std::string socket_;
  std::string name_;
};

// Over 80 lines: one console session driven key by key (roster, start, hold, resume), each
// step waiting on what the screen shows before the next; kept whole as the session it is.
TEST(ConsoleTest, RosterRendersAndStartAndHoldRoundTripToEveryAgent) {
  const std::string tmux_path = TmuxPath();
  if (tmux_path.empty()) GTEST_SKIP() << "tmux is not installed (tools/run.sh installs it)";
  const std::string dir = TempDir("console_round_trip");
  std::vector<pid_t> agents;
  Reaper reaper;
  for (int id = 1; id <= 3; ++id) {
    std::vector<std::string> argv = {Bin("swarm_agent"), "--id",
                                     std::to_string(id), "--scenario",
                                     Source(kScenario),  "--wait-start"};
    for (const auto& d : Dds()) argv.push_back(d);
    agents.push_back(Spawn(argv, dir + "/agent_" + std::to_string(id) + ".log"));
    reaper.pids.push_back(agents.back());
  }
  Tmux tmux(tmux_path, "console");
  std::vector<std::string> gs = {Bin("swarm_gs"),     "--scenario", Source(kScenario),
                                 "--run-dir",         dir + "/run", "--console",
                                 "--command-timeout", "20",         "--allow-faults"};
  for (const auto& d : Dds()) gs.push_back(d);
  ASSERT_TRUE(tmux.Start(gs));
  bool ok = false;
  // The roster: a row per agent, waiting on the ground.
  std::string screen = tmux.WaitFor(
      R"(1 search idle[^\n]*\n[^\n]*2 search idle[^\n]*\n[^\n]*3 search idle)", 30.0, &ok);
  ASSERT_TRUE(ok) << screen;
  EXPECT_NE(screen.find("waiting for start"), std::string::npos) << screen;
  EXPECT_NE(screen.find("agents alive 3/3"), std::string::npos) << screen;
  // Start: confirmation asked, then every agent answers.
  ASSERT_TRUE(tmux.Step("s", R"(Start the mission for all 3 agents)", 10.0, &screen)) << screen;
  ASSERT_TRUE(tmux.Step("y", R"(start +done +3/3)", 30.0, &screen)) << screen;
  EXPECT_TRUE(tmux.Step("", R"(\| mission +[0-9.]+ s)", 10.0, &screen)) << screen;
  // A refused confirmation sends nothing.
  ASSERT_TRUE(tmux.Step("a", R"(ABORT the mission)", 10.0, &screen)) << screen;
  EXPECT_TRUE(tmux.Step("n", R"(cancelled)", 10.0, &screen)) << screen;
  // Hold everyone: done, and every row shows the hold.
  ASSERT_TRUE(tmux.Step("h", R"(Hold all)", 10.0, &screen)) << screen;
  ASSERT_TRUE(tmux.Step("y", R"(hold all +done +3/3)", 30.0, &screen)) << screen;
  EXPECT_TRUE(tmux.Step(
      "", R"(1 search hold[^\n]*\n[^\n]*2 search hold[^\n]*\n[^\n]*3 search hold)", 20.0, &screen))
      << screen;
  // Resume.
  ASSERT_TRUE(tmux.Step("r", R"(Resume all)", 10.0, &screen)) << screen;
  EXPECT_TRUE(tmux.Step("y", R"(resume all +done +3/3)", 30.0, &screen)) << screen;
  // A fault to agent 1 (the cursor's), which was not started to take faults: it refuses, and
  // the console shows the refusal with its reason.
  ASSERT_TRUE(tmux.Step("f", R"(fault for agent 1)", 10.0, &screen)) << screen;
  tmux.Keys("crash 0 1 0 0");
  ASSERT_TRUE(tmux.Step("Enter", R"(Inject crash)", 10.0, &screen)) << screen;
  EXPECT_TRUE(tmux.Step("y", R"(crash fault 1 +failed +0/1)", 30.0, &screen)) << screen;
  EXPECT_NE(screen.find("(1: this mission takes no"), std::string::npos) << screen;
  // Quit: the console exits with its summary.
  ASSERT_TRUE(tmux.Step("q", R"(Quit the console)", 10.0, &screen)) << screen;
  EXPECT_TRUE(tmux.Step("y", R"("reason": "operator")", 30.0, &screen)) << screen;
  for (pid_t p : agents) kill(p, SIGINT);
  for (pid_t p : agents) EXPECT_EQ(WaitExit(p, 15.0), 0);

  // The run log has the commands and every agent's answer to each.
  std::map<std::uint64_t, std::string> sent;
  std::map<std::uint64_t, std::set<int>> accepted;
  for (const auto& r : ReadJsonLines(dir + "/run/gs_log.jsonl")) {
    if (r.value("kind", "") == "command") sent[r["command_id"]] = r["label"];
    if (r.value("kind", "") == "sample" && r["topic"] == "swarm/command_ack" &&
        r["sample"]["accepted"].get<bool>()) {
      accepted[r["sample"]["command_id"]].insert(r["sample"]["agent_id"].get<int>());
    }
  }
  ASSERT_EQ(sent.size(), 4u) << "start, hold, resume, fault; the cancelled abort was not sent";
  for (const auto& [id, label] : sent) {
    if (label.find("fault") != std::string::npos) {
      EXPECT_TRUE(accepted[id].empty()) << label << " was refused";
    } else {
      EXPECT_EQ(accepted[id], (std::set<int>{1, 2, 3})) << label;
    }
  }
  // The replay of the log gives the live figures.
  const json live = json::parse(ReadFile(dir + "/run/summary.json"));
  const auto replay = RunProgram({Bin("swarm_gs"), "--scenario", Source(kScenario), "--replay",
                                  dir + "/run/gs_log.jsonl", "--headless"},
                                 60.0);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const json again = json::parse(ReadFile(dir + "/run/replay/summary.json"));
  EXPECT_EQ(again["mission"]["coverage"], live["mission"]["coverage"]);
  EXPECT_EQ(again["mission"]["survivors_reported"], live["mission"]["survivors_reported"]);
  EXPECT_EQ(again["mission"]["detections"], live["mission"]["detections"]);
  EXPECT_NE(ReadFile(dir + "/run/replay/report.html").find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace swarm::testing
