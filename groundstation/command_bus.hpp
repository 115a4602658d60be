// Commands and faults the console sends: ids unique per run and increasing; each repeated
// every second until every target has answered (or it timed out), the start command every
// two seconds for the whole mission, so an agent that starts late, or again, still gets it.
// Every command sent is a record of the run log.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "console_model.hpp"
#include "swarm/comms/pubsub.hpp"

namespace swarm::gs {

class CommandBus {
 public:
  /// `faults`: the operator may send faults (under DDS-Security, only with the fault grant).
  CommandBus(comms::Node* node, std::ofstream* log, double t0, bool faults, std::string* error);
  bool ok() const { return command_w_ != nullptr && error_free_; }
  /// False under DDS-Security without the fault grant: the console then offers no faults.
  bool faults_permitted() const { return fault_w_ != nullptr; }

  /// Sends `c` to each of `targets` (none: to all), expecting answers from `expect`.
  /// @returns the command's id.
  std::uint64_t Send(types::MissionCommand c,
                     const std::vector<types::AgentId>& targets,
                     const std::string& label,
                     const std::vector<types::AgentId>& expect,
                     ConsoleModel* model,
                     double now_s);
  /// Sends a fault once (it acts once). @returns its id, 0 when faults are not permitted.
  std::uint64_t SendFault(types::FaultCommand f,
                          const std::string& label,
                          ConsoleModel* model,
                          double now_s);
  /// Repeats what is still unanswered (a lost command is made good).
  void Tick(const ConsoleModel& model, double now_s);

 private:
  struct Pending {
    std::vector<types::MissionCommand> commands;
    std::string label;
    bool forever = false;
    double next_s = 0.0;
  };
  void Write(const Pending& p);

  std::ofstream* log_;
  double t0_;
  std::unique_ptr<comms::Writer<comms::topics::Command>> command_w_;
  std::unique_ptr<comms::Writer<comms::topics::Fault>> fault_w_;
  bool error_free_ = true;
  std::uint64_t next_id_ = 0;
  std::map<std::uint64_t, Pending> pending_;
};

}  // namespace swarm::gs
