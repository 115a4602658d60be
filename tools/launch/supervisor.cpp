// Child process supervision: fork/exec with a parent-death signal, one process group, reaping.
#include "supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "swarm/app/process.hpp"

namespace swarm::launch {

std::string ChildStatus::Describe() const {
  if (running) return "running";
  if (term_signal != 0) {
    std::string s = std::string("killed by ") + strsignal(term_signal);
    if (stop_requested && term_signal == SIGTERM) s += " (stopped)";
    return s;
  }
  return "exit " + std::to_string(exit_code);
}

bool ChildStatus::Clean() const {
  if (running) return false;
  if (term_signal != 0) return stop_requested && term_signal == SIGTERM;
  return exit_code == 0;
}

Supervisor::~Supervisor() {
  for (auto& c : children_) {
    if (c.running) kill(c.pid, SIGKILL);
  }
  for (auto& c : children_) {
    if (c.running) waitpid(c.pid, nullptr, 0);
  }
}

bool Supervisor::Spawn(const ChildSpec& spec, std::string* error) {
  // A close-on-exec pipe tells the parent whether exec worked: it closes with no data on
  // success and carries errno on failure.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    *error = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  std::vector<char*> argv;
  for (const auto& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    close(report[0]);
    close(report[1]);
    return false;
  }
  if (pid == 0) {
    close(report[0]);
    setpgid(0, group_);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the launcher died before prctl took effect
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigaction(SIGINT, &dfl, nullptr);
    sigaction(SIGTERM, &dfl, nullptr);
    sigaction(SIGPIPE, &dfl, nullptr);
    if (!spec.log_path.empty()) {
      const int fd = open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
      if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) {
        const int e = errno;
        (void)!write(report[1], &e, sizeof(e));
        _exit(127);
      }
    }
    execv(argv[0], argv.data());
    const int e = errno;
    (void)!write(report[1], &e, sizeof(e));
    _exit(127);
  }
  close(report[1]);
  if (group_ == 0) group_ = pid;
  setpgid(pid, group_);  // also here, so the group exists whichever side runs first
  int child_errno = 0;
  ssize_t n;
  do {
    n = read(report[0], &child_errno, sizeof(child_errno));
  } while (n < 0 && errno == EINTR);
  close(report[0]);
  ChildStatus status;
  status.name = spec.name;
  status.pid = pid;
  status.running = true;
  if (n > 0) {
    waitpid(pid, nullptr, 0);
    *error = spec.argv[0] + ": cannot start " + spec.name + ": " + std::strerror(child_errno);
    return false;
  }
  children_.push_back(status);
  return true;
}

std::vector<std::size_t> Supervisor::Reap() {
  std::vector<std::size_t> exited;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    ChildStatus& c = children_[i];
    if (!c.running) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r != c.pid) continue;
    c.running = false;
    if (WIFEXITED(status)) c.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) c.term_signal = WTERMSIG(status);
    exited.push_back(i);
  }
  return exited;
}

void Supervisor::Stop(std::size_t index) {
  ChildStatus& c = children_.at(index);
  if (!c.running) return;
  c.stop_requested = true;
  kill(c.pid, SIGTERM);
}

void Supervisor::StopAll(double grace_s) {
  for (std::size_t i = 0; i < children_.size(); ++i) Stop(i);
  const double deadline = app::MonotonicNowS() + grace_s;
  while (app::MonotonicNowS() < deadline) {
    Reap();
    bool any = false;
    for (const auto& c : children_) any = any || c.running;
    if (!any) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& c : children_) {
    if (c.running) kill(c.pid, SIGKILL);
  }
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    waitpid(c.pid, &status, 0);
    c.running = false;
    if (WIFSIGNALED(status)) c.term_signal = WTERMSIG(status);
    if (WIFEXITED(status)) c.exit_code = WEXITSTATUS(status);
  }
}

}  // namespace swarm::launch
