// The command lines of the product's processes, built from typed fields: the launcher and the
// fault harness start every agent and ground station through these, so a flag is spelled once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "swarm/types/messages.hpp"

namespace swarm::app {

/// `swarm_agent`'s command line.
struct AgentCommand {
  std::string bin_dir;  ///< where swarm_agent is
  types::AgentId id = types::kNoAgent;
  std::string scenario;                       ///< the scenario file
  std::optional<std::int64_t> epoch_unix_ns;  ///< mission time 0; none: wait for the start
  std::vector<std::string> dds;               ///< DdsArgs(...) of its host
  double time_scale = 0.0;                    ///< 0: the scenario's
  bool accept_faults = false;                 ///< obey swarm/fault (test harnesses)
  double clock_offset_ms = 0.0;               ///< a simulated host clock's offset (0: none)
  std::vector<std::string> Argv() const;
};

/// `swarm_gs`'s command line.
struct GroundStationCommand {
  enum class Face { kDefault, kHeadless, kConsole };
  std::string bin_dir;  ///< where swarm_gs is
  std::string scenario;
  std::string run_dir;
  Face face = Face::kDefault;
  bool start_when_discovered = false;
  std::string until;  ///< empty: the ground station's default
  bool quiet = false;
  std::optional<double> timeout_s;
  std::optional<std::int64_t> epoch_unix_ns;
  bool allow_faults = false;     ///< the operator may inject faults from the console
  std::vector<std::string> dds;  ///< DdsArgs(...) of its host
  double time_scale = 0.0;       ///< 0: the scenario's
  std::vector<std::string> Argv() const;
};

}  // namespace swarm::app
