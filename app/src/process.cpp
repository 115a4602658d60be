// Signals, clocks, child commands and shared options of the swarmsar processes.
#include "swarm/app/process.hpp"

#include <dlfcn.h>
#include <execinfo.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <thread>
#include <vector>

namespace swarm::app {
namespace {
volatile std::sig_atomic_t g_stop_signal = 0;
void OnStopSignal(int sig) { g_stop_signal = sig; }
}  // namespace

namespace {
// A fatal signal leaves its stack in the log: each frame as its module and the offset in it,
// which `addr2line -f -C -e MODULE OFFSET` turns into a function and a line. Then the signal
// takes its default course (exit status, core dump).
void OnFatalSignal(int sig) {
  char line[512];
  int n = std::snprintf(line, sizeof line, "fatal signal %d (%s); stack:\n", sig, strsignal(sig));
  if (n > 0) (void)!write(STDERR_FILENO, line, static_cast<std::size_t>(n));
  void* frames[48];
  const int depth = backtrace(frames, 48);
  for (int i = 0; i < depth; ++i) {
    Dl_info info{};
    if (dladdr(frames[i], &info) != 0 && info.dli_fname != nullptr) {
      const auto offset = reinterpret_cast<std::uintptr_t>(frames[i]) -
                          reinterpret_cast<std::uintptr_t>(info.dli_fbase);
      n = std::snprintf(line, sizeof line, "  #%d %s +0x%zx (%s)\n", i, info.dli_fname,
                        static_cast<std::size_t>(offset),
                        info.dli_sname != nullptr ? info.dli_sname : "?");
    } else {
      n = std::snprintf(line, sizeof line, "  #%d %p\n", i, frames[i]);
    }
    if (n > 0) (void)!write(STDERR_FILENO, line, static_cast<std::size_t>(n));
  }
  std::signal(sig, SIG_DFL);
  raise(sig);
}
}  // namespace

void InstallCrashReport() {
  void* warm[1];
  backtrace(warm, 1);  // loads the unwinder now, not in the handler
  struct sigaction sa {};
  sa.sa_handler = OnFatalSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(sig, &sa, nullptr);
}

void InstallStopSignals() {
  InstallCrashReport();
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: sleeps return early so loops notice at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

bool StopRequested() { return g_stop_signal != 0; }
int StopSignal() { return static_cast<int>(g_stop_signal); }

namespace {
std::atomic<std::int64_t> g_wall_offset_ns{0};
}  // namespace

std::int64_t WallNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec +
         g_wall_offset_ns.load(std::memory_order_relaxed);
}

void SetWallClockOffsetNs(std::int64_t offset_ns) {
  g_wall_offset_ns.store(offset_ns, std::memory_order_relaxed);
}

double MonotonicNowS() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void SleepUntil(double t_s) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_s);
  ts.tv_nsec = static_cast<long>((t_s - static_cast<double>(ts.tv_sec)) * 1e9);
  while (!StopRequested()) {
    const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (rc != EINTR) break;
  }
}

bool SetTimerSlack(double slack_s) {
  const auto ns = static_cast<unsigned long>(slack_s * 1e9);
  return prctl(PR_SET_TIMERSLACK, ns, 0UL, 0UL, 0UL) == 0;
}

int RunCommand(const std::vector<std::string>& argv, std::string* output) {
  if (argv.empty()) return 127;
  // Built before the fork: between fork and exec the child of a threaded process may only make
  // async-signal-safe calls, and allocating is not one.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int fds[2];
  if (pipe(fds) != 0) return 127;
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return 127;
  }
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof(buf));
    if (n > 0) {
      text.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::optional<int> ParseCommandLine(CLI::App* cli, int argc, char** argv) {
  try {
    cli->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli->exit(e) == 0 ? 0 : kExitUsage;
  }
  return std::nullopt;
}

void AddDdsOptions(CLI::App* app, DdsOptions* o) {
  app->add_option("--domain", o->domain_id, "DDS domain id (0-200); tests use a private one")
      ->envname("SWARM_DOMAIN")
      ->check(CLI::Range(0, comms::kMaxDomain));
  app->add_option("--transport", o->transport,
                  "udp: UDPv4 on 127.0.0.1 only (default); shm: shared memory only; "
                  "lan: real interfaces, see docs/deployment.md")
      ->envname("SWARM_TRANSPORT")
      ->check(CLI::IsMember({"udp", "shm", "lan"}));
  app->add_option("--lan-interface", o->lan_interfaces,
                  "lan: address of an interface to use (repeatable; default all)");
  app->add_option("--security", o->security,
                  "DDS-Security with the PKI directory swarm_pki made (default: the scenario's "
                  "comms.security, or off)")
      ->envname("SWARM_SECURITY");
  app->add_option("--security-identity", o->security_identity,
                  "identity in that directory (default: gs, agentN or tools, by role)");
  app->add_option("--lan-peer", o->lan_peers,
                  "lan: address of a peer host for unicast discovery (repeatable; default "
                  "multicast)");
  app->add_option("--discovery-server", o->discovery_servers,
                  "IPv4:PORT of a Fast DDS discovery server (fast-discovery-server -i N, N the "
                  "position here: the primary first, then backups; repeatable): discovery goes "
                  "through the servers instead of to every peer");
  app->add_flag("--static-discovery", o->static_discovery,
                "match endpoints from the swarm's topic list instead of announcing them (Fast "
                "DDS static EDP; every process of the swarm must use it): a large swarm "
                "discovers itself with a fraction of the traffic. Needs unicast discovery over "
                "UDP (--transport udp, or lan with --lan-peer); not with --discovery-server or "
                "--security")
      ->envname("SWARM_STATIC_DISCOVERY");
}

// Not the identity: each child takes its own, by role.
std::vector<std::string> DdsArgs(const DdsOptions& d) {
  std::vector<std::string> a = {"--domain", std::to_string(d.domain_id), "--transport",
                                d.transport};
  for (const auto& i : d.lan_interfaces) a.insert(a.end(), {"--lan-interface", i});
  for (const auto& p : d.lan_peers) a.insert(a.end(), {"--lan-peer", p});
  for (const auto& s : d.discovery_servers) a.insert(a.end(), {"--discovery-server", s});
  if (!d.security.empty()) a.insert(a.end(), {"--security", d.security});
  if (d.static_discovery) a.push_back("--static-discovery");
  return a;
}

bool MakeNodeConfig(const DdsOptions& o,
                    const mission::Scenario& scenario,
                    const std::string& name,
                    int participant_id,
                    comms::NodeConfig* c,
                    std::string* error) {
  c->name = name;
  c->domain_id = o.domain_id;
  c->participant_id = participant_id;
  if (!comms::ParseTransport(o.transport, &c->transport)) {
    *error = "--transport: must be udp, shm or lan (got " + o.transport + ")";
    return false;
  }
  if (c->transport != comms::Transport::kLan &&
      (!o.lan_interfaces.empty() || !o.lan_peers.empty())) {
    *error = "--lan-interface and --lan-peer need --transport lan";
    return false;
  }
  c->security_dir = o.security.empty() ? scenario.comms.security_dir : o.security;
  c->security_identity = o.security_identity;
  c->lan_interfaces = o.lan_interfaces;
  c->lan_peers = o.lan_peers;
  c->discovery_servers = o.discovery_servers;
  c->static_discovery = o.static_discovery;
  if (o.static_discovery && !o.discovery_servers.empty()) {
    *error =
        "--static-discovery and --discovery-server do not mix: a discovery server discovers "
        "endpoints itself";
    return false;
  }
  int max_id = 1;
  for (const auto& a : scenario.agents) max_id = std::max<int>(max_id, a.id);
  c->max_agent_id = max_id;
  // A large swarm speaks less often, each agent as often as every other (see
  // comms.full_rate_agents): its states, and its participant's announcements and lease.
  const double scale = scenario.TrafficScale();
  c->timing.state_period_s = scale / scenario.comms.state_rate_hz;
  c->participant_lease_s *= scale;
  c->announcement_period_s *= scale;
  if (c->static_discovery) {
    // Participant announcements carry no endpoint news under static discovery, only that the
    // participant is there (members' failures are seen from their states' silence): send
    // them less often. At 50 agents they were 40 % of the datagrams on the host.
    c->participant_lease_s *= kStaticAnnouncementFactor;
    c->announcement_period_s *= kStaticAnnouncementFactor;
  }
  if (!c->timing.IsValid(nullptr)) {
    *error = "comms.state_rate_hz " + std::to_string(scenario.comms.state_rate_hz) + " with " +
             std::to_string(scenario.agents.size()) + " agents (comms.full_rate_agents " +
             std::to_string(scenario.comms.full_rate_agents) + ") makes a state period of " +
             std::to_string(c->timing.state_period_s) + " s, above 2 s";
    return false;
  }
  return c->IsValid(error);
}

double MemberLostAfterS(const comms::NodeConfig& c) {
  const double lease = c.static_discovery ? c.participant_lease_s / kStaticAnnouncementFactor
                                          : c.participant_lease_s;
  return 2.0 * c.timing.state_lease_s() + lease;
}

bool LoadScenarioOrReport(const std::string& path, mission::Scenario* scenario) {
  try {
    *scenario = mission::LoadScenarioFile(path);
    return true;
  } catch (const mission::ScenarioError& e) {
    for (const auto& p : e.problems()) std::cerr << p << "\n";
    std::cerr << path << ": " << e.problems().size() << " problem(s); scenario rejected\n";
    return false;
  }
}

void ExitIfTeardownHangs(double grace_s, int exit_code) {
  std::thread([grace_s, exit_code] {
    std::this_thread::sleep_for(std::chrono::duration<double>(grace_s));
    std::fflush(nullptr);
    std::fprintf(stderr,
                 "teardown did not finish within %.0f s (a Fast DDS 2.9 deadlock, "
                 "eProsima/Fast-DDS#6502): exiting with %d\n",
                 grace_s, exit_code);
    std::fflush(stderr);
    _exit(exit_code);
  }).detach();
}

bool MakeDirs(const std::string& path, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) {
    *error = path + ": cannot create directory: " + ec.message();
    return false;
  }
  return true;
}

std::string LocalTimeStamp() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);  // reentrant: std::localtime's buffer is shared between threads
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", &local);
  return stamp;
}

std::string DefaultRunDir(const std::string& name, const std::string& under) {
  return under + "/" + name + "-" + LocalTimeStamp();
}

std::string RecordedRunIn(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  for (const char* name : {"gs_log.jsonl", "summary.json", "launch.json", "verdict.json"}) {
    const fs::path p = fs::path(dir) / name;
    if (fs::exists(p, ec)) return p.string();
  }
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("agent_", 0) == 0 && entry.path().extension() == ".log") {
      return entry.path().string();
    }
  }
  return "";
}

}  // namespace swarm::app
