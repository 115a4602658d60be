// Process plumbing shared by the agent, the ground station and the tools: signals, clocks,
// command-line options common to every DDS process, run directories.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "swarm/comms/node.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::app {

/// Exit codes of every swarmsar program.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;    ///< runtime failure (DDS, I/O)
constexpr int kExitUsage = 2;      ///< bad command line or bad input file
constexpr int kExitCondition = 3;  ///< a --until condition was not met in time

/// SIGINT and SIGTERM set a flag instead of killing the process; a fatal signal is reported
/// first (InstallCrashReport).
void InstallStopSignals();
/// SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT write the stack to stderr (module and offset of
/// each frame, for addr2line) before the signal's default action.
void InstallCrashReport();
bool StopRequested();
/// The signal that asked to stop, 0 if none.
int StopSignal();

/// Wall clock (CLOCK_REALTIME) in ns since 1970; monotonic clock in seconds.
std::int64_t WallNowNs();
/// Makes this process' wall clock (WallNowNs) run offset_ns ahead of the host's: a host whose
/// clock disagrees, for tests on one machine (namespaces share the clock).
void SetWallClockOffsetNs(std::int64_t offset_ns);
double MonotonicNowS();
/// Sleeps until the monotonic clock reads t_s, or a stop signal arrives.
void SleepUntil(double t_s);
/// Lets the kernel wake this thread, and every thread it creates after, up to slack_s late
/// (PR_SET_TIMERSLACK), so that timers of many processes expire at one interrupt. A process
/// whose loop steps to the clock loses nothing by waking late; on a virtual machine, where each
/// timer wake costs tens of microseconds, a host of agent processes spends a sixth less CPU.
/// Call it before creating threads (the DDS participant). False if the kernel refused.
bool SetTimerSlack(double slack_s);

/// Mission time = (wall clock - epoch) * time_scale (docs/architecture.md, "Time").
struct MissionClock {
  std::int64_t epoch_unix_ns = 0;
  double time_scale = 1.0;
  double Now() const {
    return static_cast<double>(WallNowNs() - epoch_unix_ns) * 1e-9 * time_scale;
  }
};

/// Options every DDS process takes.
struct DdsOptions {
  int domain_id = 42;
  std::string transport = "udp";
  std::vector<std::string> lan_interfaces;
  std::vector<std::string> lan_peers;
  std::vector<std::string> discovery_servers;  ///< IPv4:port, primary first
  bool static_discovery = false;               ///< endpoints known, not discovered
  std::string security;           ///< PKI directory (swarm_pki); empty: the scenario's, or off
  std::string security_identity;  ///< empty: by participant id (gs, agentN, tools)
};
void AddDdsOptions(CLI::App* app, DdsOptions* options);
/// Parses a program's command line: nothing when the program goes on, else its exit code (0
/// after --help, kExitUsage on a bad option, CLI11's message printed either way).
std::optional<int> ParseCommandLine(CLI::App* cli, int argc, char** argv);
/// The command-line arguments that give a child process the same options (all but the
/// security identity: each child takes its own, by role).
std::vector<std::string> DdsArgs(const DdsOptions& options);
/// Runs argv (no shell), waiting for it. @returns its exit status (127 when it cannot run);
/// *output (if given) gets its stdout and stderr.
int RunCommand(const std::vector<std::string>& argv, std::string* output = nullptr);

/// Fills a node configuration; false with *error on a bad option value.
bool MakeNodeConfig(const DdsOptions& options,
                    const mission::Scenario& scenario,
                    const std::string& name,
                    int participant_id,
                    comms::NodeConfig* config,
                    std::string* error);

/// Under static discovery, participants announce themselves this many times less often.
constexpr double kStaticAnnouncementFactor = 4.0;

/// The silence after which a member is lost: two state leases, and the participant lease of
/// simple discovery as a margin (static discovery's longer lease is no reason to notice a
/// failure later).
double MemberLostAfterS(const comms::NodeConfig& config);

/// Loads a scenario or prints every problem to stderr and returns false.
bool LoadScenarioOrReport(const std::string& path, mission::Scenario* scenario);

/// Call once the work is done and only teardown is left: if the process has not exited
/// grace_s later, it says so on stderr and exits with exit_code. Fast DDS 2.9 can deadlock
/// between its event thread and a receive thread when a remote endpoint goes while a
/// participant's liveliness is checked (eProsima/Fast-DDS#6502, open upstream); it was met
/// when many agents stopped at once, and deleting the participant then waits for ever.
void ExitIfTeardownHangs(double grace_s, int exit_code);

/// Creates a directory and its parents; false with *error on failure.
bool MakeDirs(const std::string& path, std::string* error);

/// The local time now as YYYYmmdd-HHMMSS (what run directories are named by).
std::string LocalTimeStamp();

/// A fresh run directory for a run of that name: <under>/<name>-<local time>.
std::string DefaultRunDir(const std::string& name, const std::string& under = "runs");

/// What in directory dir shows it already holds a run (the ground station's log, a launch or
/// campaign record, an agent's log): empty when nothing does. A run directory is never reused,
/// so that nothing recorded is appended to or overwritten.
std::string RecordedRunIn(const std::string& dir);

}  // namespace swarm::app
