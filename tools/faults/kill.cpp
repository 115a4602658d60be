// The agent process of an id, found and signalled.
#include "kill.hpp"

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

namespace swarm::faults {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> CommandLine(const fs::path& proc) {
  std::ifstream in(proc / "cmdline", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string arg;
  for (const char c : raw) {
    if (c == '\0') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg.push_back(c);
    }
  }
  if (!arg.empty()) args.push_back(arg);
  return args;
}

// The value after `flag` (also as flag=value), or `fallback`.
std::string Flag(const std::vector<std::string>& args,
                 const std::string& flag,
                 const std::string& fallback) {
  for (size_t k = 1; k < args.size(); ++k) {
    if (args[k] == flag && k + 1 < args.size()) return args[k + 1];
    if (args[k].rfind(flag + "=", 0) == 0) return args[k].substr(flag.size() + 1);
  }
  return fallback;
}

std::string Canonical(const std::string& path, const fs::path& cwd) {
  std::error_code ec;
  const fs::path p = fs::path(path).is_absolute() ? fs::path(path) : cwd / path;
  const fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal().string() : c.string();
}

}  // namespace

std::vector<AgentProcess> FindAgentProcesses(int id, const std::string& scenario_path, int domain) {
  std::vector<AgentProcess> found;
  const std::string want = Canonical(scenario_path, fs::current_path());
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto args = CommandLine(entry.path());
    if (args.empty() || fs::path(args[0]).filename() != "swarm_agent") continue;
    if (Flag(args, "--id", "") != std::to_string(id)) continue;
    if (Flag(args, "--domain", "42") != std::to_string(domain)) continue;
    std::error_code cwd_ec;
    const fs::path cwd = fs::read_symlink(entry.path() / "cwd", cwd_ec);
    if (cwd_ec || Canonical(Flag(args, "--scenario", ""), cwd) != want) continue;
    std::string command;
    for (const auto& a : args) command += (command.empty() ? "" : " ") + a;
    found.push_back({std::stoi(name), command});
  }
  return found;
}

int KillAgent(int id, const std::string& scenario_path, int domain, int signal) {
  const auto found = FindAgentProcesses(id, scenario_path, domain);
  if (found.empty()) {
    std::cerr << "kill: no swarm_agent --id " << id << " on " << scenario_path << ", domain "
              << domain << ", runs on this host\n";
    return 1;
  }
  if (found.size() > 1) {
    std::cerr << "kill: " << found.size() << " processes are agent " << id << ":\n";
    for (const auto& p : found) std::cerr << "  " << p.pid << ": " << p.command << "\n";
    return 2;
  }
  if (::kill(found[0].pid, signal) != 0) {
    std::cerr << "kill: pid " << found[0].pid << ": " << std::strerror(errno) << "\n";
    return 1;
  }
  std::cout << "agent " << id << " (pid " << found[0].pid << ") sent signal " << signal << " ("
            << ::strsignal(signal) << ")" << std::endl;
  return 0;
}

}  // namespace swarm::faults
