// The product's command lines: see command_line.hpp.
#include "swarm/app/command_line.hpp"

namespace swarm::app {
namespace {

void Append(std::vector<std::string>* argv, const std::vector<std::string>& more) {
  argv->insert(argv->end(), more.begin(), more.end());
}

void AppendTimeScale(std::vector<std::string>* argv, double time_scale) {
  if (time_scale > 0.0) Append(argv, {"--time-scale", std::to_string(time_scale)});
}

}  // namespace

std::vector<std::string> AgentCommand::Argv() const {
  std::vector<std::string> argv = {bin_dir + "/swarm_agent", "--id", std::to_string(id),
                                   "--scenario", scenario};
  if (epoch_unix_ns) {
    Append(&argv, {"--epoch-unix-ns", std::to_string(*epoch_unix_ns)});
  } else {
    argv.push_back("--wait-start");
  }
  Append(&argv, dds);
  AppendTimeScale(&argv, time_scale);
  if (accept_faults) argv.push_back("--accept-faults");
  if (clock_offset_ms != 0.0) Append(&argv, {"--clock-offset-ms", std::to_string(clock_offset_ms)});
  return argv;
}

std::vector<std::string> GroundStationCommand::Argv() const {
  std::vector<std::string> argv = {bin_dir + "/swarm_gs", "--scenario", scenario, "--run-dir",
                                   run_dir};
  if (face == Face::kHeadless) argv.push_back("--headless");
  if (face == Face::kConsole) argv.push_back("--console");
  if (start_when_discovered) argv.push_back("--start-when-discovered");
  if (!until.empty()) Append(&argv, {"--until", until});
  if (quiet) argv.push_back("--quiet");
  if (timeout_s) Append(&argv, {"--timeout", std::to_string(*timeout_s)});
  if (epoch_unix_ns) Append(&argv, {"--epoch-unix-ns", std::to_string(*epoch_unix_ns)});
  if (allow_faults) argv.push_back("--allow-faults");
  Append(&argv, dds);
  AppendTimeScale(&argv, time_scale);
  return argv;
}

}  // namespace swarm::app
