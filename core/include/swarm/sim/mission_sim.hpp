// Deterministic mission simulation: every agent of a scenario (brain, controller, airframe)
// and a ground station, stepped in lockstep over a simulated network with seeded latency,
// loss, duplication, partitions and crashes. The same brains as the agent processes; only the
// edge differs. One seed, one run: for tests, fault campaigns and exact reproductions.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "swarm/coordination/sim_network.hpp"
#include "swarm/ledger/tracker.hpp"
#include "swarm/sim/runner.hpp"

namespace swarm::sim {

struct MissionSimParams {
  coordination::SimNetworkParams network;  ///< latencies in protocol (wall) seconds
  double step_s = 0.005;                   ///< protocol seconds per lockstep step
  /// The state writer's liveliness lease (3 state periods, as the DDS edge sets it): a peer
  /// whose states stop reaching an agent for this long is reported lost to it by the
  /// transport (brain::Brain::OnPeerLost), before its membership timeout. 0: no transport reports.
  double liveliness_lease_s = 0.3;
  RunnerParams runner;
};

using SimMessage = std::variant<types::AgentState,
                                types::ElectionMessage,
                                types::Allocation,
                                types::CoverageState,
                                types::Detection,
                                types::DetectionAck,
                                types::RescueTask>;

class MissionSim {
 public:
  /// The ground station is node 0 of the network; agents are their scenario ids.
  MissionSim(const mission::Scenario& scenario, const MissionSimParams& params, std::uint64_t seed);

  /// One lockstep step: deliver due messages, advance every live agent, send what they say.
  void Step();
  /// Steps until the mission is complete or mission time reaches max_mission_s.
  /// @returns true if the mission completed.
  bool Run(double max_mission_s);

  /// Kills an agent silently (SIGKILL): it stops, nobody is told.
  void Crash(types::AgentId id);
  /// An agent fails and says so: it lands where it is, announcing the failure.
  void Fail(types::AgentId id, const std::string& why);
  /// A fault window for an agent's vehicle or radio (AgentRunner::AddFault).
  /// @returns false (and nothing happens) if the runner refuses it.
  bool AddFault(types::AgentId id, const types::FaultCommand& fault);
  /// Agents hit by an injected fault (killed, failed, frozen, faulted): their losses are
  /// expected, and the tracker's verdict says so.
  const std::set<types::AgentId>& faulted() const { return faulted_; }
  /// An operator command from the ground station, applied now to its live target (every live
  /// agent for target 0). @returns each target's acknowledgement.
  std::vector<types::CommandAck> Command(const types::MissionCommand& c);
  /// Freezes an agent (SIGSTOP): it neither runs nor hears (what is sent to it is lost) until
  /// Thaw (SIGCONT), when it catches up with mission time at once.
  void Freeze(types::AgentId id) {
    frozen_.insert(id);
    MarkFaulted(id);
  }
  void Thaw(types::AgentId id) { frozen_.erase(id); }
  bool Frozen(types::AgentId id) const { return frozen_.count(id) > 0; }
  /// The ground station dies (it hears nothing) and, later, a new one starts with an empty
  /// account: it then receives what the agents' writers still hold (their detections and
  /// rescue tasks, as DDS' transient-local history gives a late joiner) and what is re-sent.
  void CrashGroundStation() { network_.Crash(types::kNoAgent); }
  void RestartGroundStation();
  bool GroundStationUp() const { return !network_.Crashed(types::kNoAgent); }
  coordination::SimNetwork<SimMessage>& network() { return network_; }
  /// Agents in another group than the ground station's (node 0, group 0 unless given) count
  /// as hit by the fault.
  void Partition(const std::map<types::AgentId, int>& group) {
    network_.Partition(group);
    const auto gs = group.find(types::kNoAgent);
    for (const auto& [id, g] : group) {
      if (id != types::kNoAgent && g != (gs == group.end() ? 0 : gs->second)) MarkFaulted(id);
    }
  }
  void Heal() { network_.Heal(); }

  double mission_time() const { return now_p_ * time_scale_; }
  double protocol_time() const { return now_p_; }
  const ledger::MissionTracker& tracker() const { return *tracker_; }
  const mission::Scenario& scenario() const { return scenario_; }
  std::vector<types::AgentId> ids() const;
  bool Alive(types::AgentId id) const { return !network_.Crashed(id); }
  AgentRunner& agent(types::AgentId id) { return *agents_.at(id); }
  const AgentRunner& agent(types::AgentId id) const { return *agents_.at(id); }

  /// Every (term, leader) any agent ever took up: the safety check.
  const std::map<std::uint32_t, std::set<types::AgentId>>& leaders_by_term() const {
    return leaders_by_term_;
  }
  /// Smallest distance between two airborne agents seen so far, m.
  double min_separation_m() const { return min_separation_m_; }
  /// The pair that came closest, when, and in which modes.
  struct Closest {
    types::AgentId a = types::kNoAgent, b = types::kNoAgent;
    double mission_time_s = 0.0;
    types::Mode mode_a = types::Mode::kIdle, mode_b = types::Mode::kIdle;
    Eigen::Vector3d p_a = Eigen::Vector3d::Zero(), p_b = Eigen::Vector3d::Zero();
  };
  const Closest& closest() const { return closest_; }
  /// Allocations issued, in order, each once (re-publications are not counted).
  const std::vector<types::Allocation>& allocations() const { return allocations_; }
  /// Allocations that did not hold every uncovered cell (in the issuer's view) exactly once.
  std::uint64_t partition_violations() const { return partition_violations_; }
  /// Acknowledgements the ground station sent (one per detection id heard, resent on repeats).
  std::uint64_t acks_sent() const { return acks_sent_; }
  /// Every event the agents said (swarm/event), in order.
  const std::vector<types::Event>& events() const { return events_; }

 private:
  void Send(types::AgentId from, const SimMessage& m);
  void Deliver(types::AgentId to, const SimMessage& m);
  void SendOutbox(types::AgentId from, brain::Outbox* out);
  void MarkFaulted(types::AgentId id);

  mission::Scenario scenario_;
  MissionSimParams params_;
  double time_scale_;
  std::map<types::AgentId, std::unique_ptr<AgentRunner>> agents_;
  std::vector<types::AgentId> everyone_;  // agents and the ground station (0)
  coordination::SimNetwork<SimMessage> network_;
  std::unique_ptr<ledger::MissionTracker> tracker_;
  std::map<std::uint32_t, std::set<types::AgentId>> leaders_by_term_;
  std::vector<types::Allocation> allocations_;
  std::vector<types::Event> events_;
  std::set<types::AgentId> frozen_;
  std::set<types::AgentId> faulted_;
  // (receiver, sender) -> protocol time the receiver last got the sender's state; and the
  // pairs whose loss the transport has reported.
  std::map<std::pair<types::AgentId, types::AgentId>, double> last_state_p_;
  std::set<std::pair<types::AgentId, types::AgentId>> lost_reported_;
  double now_p_ = 0.0;
  double min_separation_m_ = 1e9;
  Closest closest_;
  std::uint64_t acks_sent_ = 0;
  std::uint64_t partition_violations_ = 0;
};

}  // namespace swarm::sim
