// The laboratory network: namespaces, veth pairs and a bridge, built and torn down with `ip`,
// faults applied with `nft` and `tc` inside the hosts.
#include "swarm/netlab.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

namespace swarm::netlab {

using app::RunCommand;

namespace {

constexpr const char* kNetnsDir = "/var/run/netns";
constexpr const char* kCutTable = "swarmlab_cut";
constexpr const char* kLossTable = "swarmlab_loss";

// The program's full path on PATH (and the sbin directories), or "" when there is none.
std::string Which(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? std::string(path) + ":/usr/sbin:/sbin" : "/usr/sbin:/sbin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) {
      return dir + "/" + program;
    }
  }
  return "";
}

std::string Join(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

// The addresses of a set of hosts, as an nftables set: "{ 10.213.0.1, 10.213.0.2 }".
std::string AddressSet(const std::vector<std::string>& addresses) {
  std::string s = "{ ";
  for (std::size_t i = 0; i < addresses.size(); ++i) s += (i ? ", " : "") + addresses[i];
  return s + " }";
}

// Namespaces of labs whose process has gone: "swl-<pid>-..." with no such pid.
void RemoveStaleLabs() {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(kNetnsDir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("swl-", 0) != 0) continue;
    const auto dash = name.find('-', 4);
    if (dash == std::string::npos) continue;
    const std::string digits = name.substr(4, dash - 4);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (kill(pid, 0) == 0 || errno != ESRCH) continue;
    RunCommand({"ip", "netns", "del", name});
  }
}

}  // namespace

bool NetLab::Available(std::string* why) {
  if (geteuid() != 0) {
    if (why) *why = "network namespaces need root (CAP_SYS_ADMIN); this process is not root";
    return false;
  }
  for (const char* program : {"ip", "nft"}) {
    if (Which(program).empty()) {
      if (why) {
        *why = std::string(program) + " not found (Debian: apt-get install " +
               (std::string(program) == "ip" ? "iproute2" : "nftables") + ")";
      }
      return false;
    }
  }
  return true;
}

std::unique_ptr<NetLab> NetLab::Create(const std::vector<std::string>& host_names,
                                       std::string* error) {
  if (!Available(error)) return nullptr;
  if (host_names.empty() || host_names.size() > 250) {
    *error = "a lab has 1 to 250 hosts, got " + std::to_string(host_names.size());
    return nullptr;
  }
  RemoveStaleLabs();
  std::unique_ptr<NetLab> lab(new NetLab());
  lab->prefix_ = "swl-" + std::to_string(getpid()) + "-";
  lab->bridge_ns_ = lab->prefix_ + "br";
  auto run = [&](const std::vector<std::string>& argv) {
    std::string out;
    if (RunCommand(argv, &out) == 0) return true;
    *error = "network lab: '" + Join(argv) + "' failed: " + out;
    while (!error->empty() && error->back() == '\n') error->pop_back();
    return false;
  };
  const std::vector<std::string> br = {"ip", "netns", "exec", lab->bridge_ns_};
  auto in = [](std::vector<std::string> prefix, const std::vector<std::string>& argv) {
    prefix.insert(prefix.end(), argv.begin(), argv.end());
    return prefix;
  };
  // The lab's destructor removes whatever was made, should a step fail.
  if (!run({"ip", "netns", "add", lab->bridge_ns_}) ||
      !run(in(br, {"ip", "link", "add", "br0", "type", "bridge"})) ||
      !run(in(br, {"ip", "link", "set", "br0", "up"}))) {
    return nullptr;
  }
  for (std::size_t i = 0; i < host_names.size(); ++i) {
    Host h{host_names[i], lab->prefix_ + std::to_string(i + 1),
           "10.213.0." + std::to_string(i + 1)};
    const std::string port = "v" + std::to_string(i + 1);
    const std::vector<std::string> hx = {"ip", "netns", "exec", h.ns};
    lab->hosts_.push_back(h);
    if (!run({"ip", "netns", "add", h.ns}) ||
        !run({"ip", "link", "add", "eth0", "netns", h.ns, "type", "veth", "peer", "name", port,
              "netns", lab->bridge_ns_}) ||
        !run(in(br, {"ip", "link", "set", port, "master", "br0", "up"})) ||
        !run(in(hx, {"ip", "link", "set", "lo", "up"})) ||
        !run(in(hx, {"ip", "addr", "add", h.address + "/24", "dev", "eth0"})) ||
        !run(in(hx, {"ip", "link", "set", "eth0", "up"})) ||
        !run(in(hx, {"ip", "route", "replace", "224.0.0.0/4", "dev", "eth0"}))) {
      return nullptr;
    }
  }
  // netem is a kernel module that containers often lack: try it once.
  const std::vector<std::string> h1 = {"ip", "netns", "exec", lab->hosts_[0].ns};
  lab->netem_ =
      RunCommand(in(h1, {"tc", "qdisc", "add", "dev", "eth0", "root", "netem", "delay", "0ms"})) ==
      0;
  if (lab->netem_) RunCommand(in(h1, {"tc", "qdisc", "del", "dev", "eth0", "root"}));
  return lab;
}

NetLab::~NetLab() {
  for (const auto& h : hosts_) RunCommand({"ip", "netns", "del", h.ns});
  if (!bridge_ns_.empty()) RunCommand({"ip", "netns", "del", bridge_ns_});
}

const NetLab::Host* NetLab::host(const std::string& name) const {
  for (const auto& h : hosts_) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

std::vector<std::string> NetLab::Exec(const std::string& name) const {
  const Host* h = host(name);
  return {Which("ip"), "netns", "exec", h ? h->ns : std::string("no-such-host-" + name)};
}

bool NetLab::Enter(const std::string& name, std::string* error) const {
  const Host* h = host(name);
  if (!h) {
    *error = "network lab: no host " + name;
    return false;
  }
  const std::string path = std::string(kNetnsDir) + "/" + h->ns;
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
    *error = "network lab: cannot enter " + path + ": " + std::strerror(errno);
    if (fd >= 0) close(fd);
    return false;
  }
  close(fd);
  return true;
}

bool NetLab::InHost(const Host& h, std::vector<std::string> argv, std::string* error) const {
  std::vector<std::string> full = {"ip", "netns", "exec", h.ns};
  full.insert(full.end(), argv.begin(), argv.end());
  std::string out;
  if (RunCommand(full, &out) == 0) return true;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  *error = "network lab, host " + h.name + ": '" + Join(argv) + "' failed: " + out;
  return false;
}

bool NetLab::Partition(const std::vector<std::vector<std::string>>& groups, std::string* error) {
  if (!Heal(error)) return false;
  std::map<std::string, std::size_t> group_of;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const auto& name : groups[g]) {
      if (!host(name)) {
        *error = "network lab: no host " + name;
        return false;
      }
      group_of[name] = g;
    }
  }
  for (const auto& [name, g] : group_of) {
    std::vector<std::string> others;
    for (const auto& [other, og] : group_of) {
      if (og != g) others.push_back(host(other)->address);
    }
    if (others.empty()) continue;
    const std::string set = AddressSet(others);
    const std::string t = std::string("inet ") + kCutTable;
    const std::string script =
        "add table " + t + "; add chain " + t + " in { type filter hook input priority 0; }; " +
        "add chain " + t + " out { type filter hook output priority 0; }; add rule " + t +
        " in ip saddr " + set + " drop; add rule " + t + " out ip daddr " + set + " drop";
    if (!InHost(*host(name), {"nft", script}, error)) return false;
  }
  partitioned_ = true;
  return true;
}

bool NetLab::Heal(std::string* error) {
  if (!partitioned_) return true;
  for (const auto& h : hosts_) {
    // A host that was in no group has no table: list first, delete only what is there.
    if (RunCommand({"ip", "netns", "exec", h.ns, "nft", "list", "table", "inet", kCutTable}) != 0)
      continue;
    if (!InHost(h, {"nft", "delete", "table", "inet", kCutTable}, error)) return false;
  }
  partitioned_ = false;
  return true;
}

bool NetLab::Impair(
    double loss, double duplicate, double delay_ms, std::string* applied, std::string* error) {
  if (!ClearImpairment(error)) return false;
  if (!(loss >= 0.0 && loss <= 1.0) || !(duplicate >= 0.0 && duplicate <= 1.0) ||
      !(delay_ms >= 0.0 && delay_ms <= 10000.0)) {
    *error = "network lab: impairment out of range (loss " + std::to_string(loss) + ", duplicate " +
             std::to_string(duplicate) + ", delay " + std::to_string(delay_ms) + " ms)";
    return false;
  }
  char text[160];
  for (const auto& h : hosts_) {
    if (netem_) {
      // On each host's egress: every packet crosses exactly one sender.
      std::snprintf(text, sizeof(text), "%.3f", delay_ms);
      std::vector<std::string> argv = {"tc",    "qdisc", "replace",
                                       "dev",   "eth0",  "root",
                                       "netem", "delay", std::string(text) + "ms"};
      std::snprintf(text, sizeof(text), "%.4f%%", loss * 100.0);
      argv.insert(argv.end(), {"loss", text});
      std::snprintf(text, sizeof(text), "%.4f%%", duplicate * 100.0);
      argv.insert(argv.end(), {"duplicate", text});
      if (!InHost(h, argv, error)) return false;
    } else if (loss > 0.0) {
      const long per_10k = std::lround(loss * 10000.0);
      const std::string t = std::string("inet ") + kLossTable;
      const std::string script = "add table " + t + "; add chain " + t +
                                 " in { type filter hook input priority 0; }; add rule " + t +
                                 " in numgen random mod 10000 < " + std::to_string(per_10k) +
                                 " drop";
      if (!InHost(h, {"nft", script}, error)) return false;
    }
    impaired_ = true;
  }
  if (netem_) {
    std::snprintf(text, sizeof(text), "loss %.3f, duplicate %.3f, delay %.1f ms (netem)", loss,
                  duplicate, delay_ms);
  } else {
    std::snprintf(text, sizeof(text),
                  "loss %.3f (nftables); duplicate %.3f and delay %.1f ms not applied: this "
                  "kernel has no netem",
                  loss, duplicate, delay_ms);
  }
  if (applied) *applied = text;
  return true;
}

bool NetLab::ClearImpairment(std::string* error) {
  if (!impaired_) return true;
  for (const auto& h : hosts_) {
    if (netem_) {
      if (!InHost(h, {"tc", "qdisc", "del", "dev", "eth0", "root"}, error)) return false;
    } else if (RunCommand({"ip", "netns", "exec", h.ns, "nft", "list", "table", "inet",
                           kLossTable}) == 0 &&
               !InHost(h, {"nft", "delete", "table", "inet", kLossTable}, error)) {
      return false;
    }
  }
  impaired_ = false;
  return true;
}

bool NetLab::SetLink(const std::string& name, bool up, std::string* error) {
  const Host* h = host(name);
  if (!h) {
    *error = "network lab: no host " + name;
    return false;
  }
  if (!InHost(*h, {"ip", "link", "set", "eth0", up ? "up" : "down"}, error)) return false;
  // The kernel drops the multicast route with the link: put it back.
  return !up || InHost(*h, {"ip", "route", "replace", "224.0.0.0/4", "dev", "eth0"}, error);
}

}  // namespace swarm::netlab
