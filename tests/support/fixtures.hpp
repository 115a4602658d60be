// What tests share: one builder of an agent's state (the fields a test cares about set by
// name, the others at their defaults) and one loader of the fixture scenarios in tests/data
// (never the shipped tools/scenarios: tuning a shipped scenario must not change a test).
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm/mission/scenario.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::testing {

/// An agent's state, built field by field: StateOf(3).Seq(7).Term(2).At({0, 0, 50}).
class StateOf {
 public:
  explicit StateOf(types::AgentId id) { s_.agent_id = id; }
  StateOf& Incarnation(std::uint32_t v) { return Set(&types::AgentState::incarnation, v); }
  StateOf& Seq(std::uint32_t v) { return Set(&types::AgentState::seq, v); }
  StateOf& Term(std::uint32_t v) { return Set(&types::AgentState::term, v); }
  StateOf& Leader(types::AgentId v) { return Set(&types::AgentState::leader_id, v); }
  StateOf& Role(types::Role v) { return Set(&types::AgentState::role, v); }
  StateOf& Mode(types::Mode v) { return Set(&types::AgentState::mode, v); }
  StateOf& Time(double mission_s) { return Set(&types::AgentState::mission_time_s, mission_s); }
  StateOf& At(const Eigen::Vector3d& p_W) { return Set(&types::AgentState::p_W, p_W); }
  StateOf& Velocity(const Eigen::Vector3d& v_W) { return Set(&types::AgentState::v_W, v_W); }
  StateOf& Onward(const Eigen::Vector3d& v_W) { return Set(&types::AgentState::onward_v_W, v_W); }
  StateOf& Attitude(const Eigen::Quaterniond& q_WB) { return Set(&types::AgentState::q_WB, q_WB); }
  StateOf& Battery(double soc, double voltage_v) {
    s_.battery_soc = soc;
    s_.battery_voltage_v = voltage_v;
    return *this;
  }
  StateOf& Health(double v) { return Set(&types::AgentState::health, v); }
  StateOf& AllocationVersion(std::uint32_t v) {
    return Set(&types::AgentState::allocation_version, v);
  }
  StateOf& UnackedReports(std::uint32_t v) { return Set(&types::AgentState::unacked_reports, v); }
  StateOf& Digest(std::uint64_t v) { return Set(&types::AgentState::scenario_digest, v); }

  types::AgentState Build() const { return s_; }
  operator types::AgentState() const { return s_; }  // NOLINT: a builder reads as its result

 private:
  template <typename Field, typename Value>
  StateOf& Set(Field types::AgentState::*field, const Value& v) {
    s_.*field = static_cast<Field>(v);
    return *this;
  }
  types::AgentState s_;
};

/// The path of a fixture of tests/data.
inline std::string TestData(const std::string& name) {
  return std::string(SWARM_SOURCE_DIR) + "/tests/data/" + name;
}

/// A fixture scenario of tests/data, loaded. @throws mission::ScenarioError if it is invalid.
inline mission::Scenario TestScenario(const std::string& name) {
  return mission::LoadScenarioFile(TestData(name));
}

}  // namespace swarm::testing
