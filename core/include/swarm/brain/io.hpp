// What an agent's brain is given of its own vehicle and what it hands back: the messages to
// send, the control decision of a step, the answer to an operator command; and the numbering
// of the events it says on swarm/event.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swarm/control/flatness.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

/// What the agent knows of its own vehicle.
struct VehicleView {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  double battery_soc = 1.0;
  double health = 1.0;
  bool landed = true;
  bool crashed = false;
};

/// Messages the brain wants sent.
struct Outbox {
  std::vector<types::ElectionMessage> election;
  std::vector<types::Allocation> allocation;
  std::vector<types::CoverageState> coverage;
  std::vector<types::Detection> detection;
  std::vector<types::RescueTask> rescue;
  std::vector<types::Event> event;
  void Clear();
  bool Empty() const;
};

/// An agent's answer to an operator command.
struct CommandReply {
  bool accepted = false;
  std::string reason;  ///< why not; or what was done when there was nothing to do
};

/// The control decision of one step.
struct Command {
  control::FlatOutput setpoint;
  bool motors_off = false;  ///< on the ground: ESCs at idle
};

/// The agent's events, numbered in the order said (one sequence per agent incarnation).
class EventLog {
 public:
  explicit EventLog(types::AgentId self) : self_(self) {}
  /// Appends one event to `out`, at mission time t; returns it (for a position to be added).
  types::Event& Emit(
      Outbox* out, double t, types::Severity sev, const std::string& code, const std::string& text);

 private:
  types::AgentId self_;
  std::uint32_t seq_ = 0;
};

}  // namespace swarm::brain
