// Deterministic mission simulation.
#include "swarm/sim/mission_sim.hpp"

#include <algorithm>

#include "swarm/coordination/allocation.hpp"

namespace swarm::sim {
namespace {

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

}  // namespace

MissionSim::MissionSim(const mission::Scenario& scenario,
                       const MissionSimParams& params,
                       std::uint64_t seed)
    : scenario_(scenario),
      params_(params),
      time_scale_(scenario.time_scale > 0.0 ? scenario.time_scale : 1.0),
      network_(params.network, seed),
      tracker_(std::make_unique<ledger::MissionTracker>(scenario_)) {
  // A large swarm speaks less often, as the agent processes do (comms.full_rate_agents): the
  // state period, the lease and the membership timeouts built on it.
  const double scale = scenario_.TrafficScale();
  params_.runner.state_period_s *= scale;
  params_.liveliness_lease_s *= scale;
  params_.runner.brain.membership.suspect_after_s *= scale;
  params_.runner.brain.membership.lost_after_s *= scale;
  everyone_.push_back(types::kNoAgent);
  for (const auto& a : scenario_.agents) {
    // Incarnation 1 and a seed per agent: the run is a function of the scenario and the seed.
    agents_[a.id] =
        std::make_unique<AgentRunner>(scenario_, a.id, 1u, params_.runner, seed * 7919ULL + a.id);
    everyone_.push_back(a.id);
  }
}

std::vector<types::AgentId> MissionSim::ids() const {
  std::vector<types::AgentId> out;
  for (const auto& [id, a] : agents_) out.push_back(id);
  return out;
}

void MissionSim::MarkFaulted(types::AgentId id) {
  faulted_.insert(id);
  tracker_->SetFaulted(id);
}

void MissionSim::Crash(types::AgentId id) {
  network_.Crash(id);
  MarkFaulted(id);
}

bool MissionSim::AddFault(types::AgentId id, const types::FaultCommand& fault) {
  if (!agents_.at(id)->AddFault(fault)) return false;
  MarkFaulted(id);
  return true;
}

void MissionSim::Fail(types::AgentId id, const std::string& why) {
  if (network_.Crashed(id)) return;
  MarkFaulted(id);
  brain::Outbox out;
  agents_.at(id)->brain().Fail(why, mission_time(), &out);
  SendOutbox(id, &out);
}

std::vector<types::CommandAck> MissionSim::Command(const types::MissionCommand& c) {
  std::vector<types::CommandAck> acks;
  for (auto& [id, a] : agents_) {
    if (network_.Crashed(id) || (c.target_id != types::kNoAgent && c.target_id != id)) continue;
    brain::Outbox out;
    const brain::CommandReply r = a->OnCommand(c, mission_time(), &out);
    acks.push_back({id, c.command_id, r.accepted, r.reason, mission_time()});
    SendOutbox(id, &out);
  }
  return acks;
}

void MissionSim::RestartGroundStation() {
  if (GroundStationUp()) return;
  network_.Revive(types::kNoAgent);
  tracker_ = std::make_unique<ledger::MissionTracker>(scenario_);
  for (const types::AgentId id : faulted_) tracker_->SetFaulted(id);
  // What the live writers hold, as a late joiner gets it: each agent's detections (as its
  // leader relayed them, where only relayed copies count) and its rescue tasks.
  for (const auto& [id, a] : agents_) {
    if (network_.Crashed(id)) continue;
    const brain::Brain& b = a->brain();
    for (auto [did, d] : b.detections()) {
      if (scenario_.comms.leader_relays && b.election().leader() == id) d.relay_id = id;
      Deliver(types::kNoAgent, d);
    }
    for (const auto& [tid, task] : b.rescue_tasks()) Deliver(types::kNoAgent, task);
  }
}

void MissionSim::Send(types::AgentId from, const SimMessage& m) {
  network_.Send(from, m, everyone_, now_p_);
}

void MissionSim::SendOutbox(types::AgentId from, brain::Outbox* out) {
  for (const auto& m : out->election) Send(from, m);
  for (const auto& m : out->allocation) {
    // Re-publications of an allocation are not new allocations.
    const bool seen = std::any_of(allocations_.begin(), allocations_.end(), [&](const auto& a) {
      return a.issuer_id == m.issuer_id && a.term == m.term && a.version == m.version;
    });
    if (!seen) {
      allocations_.push_back(m);
      // The invariant: every cell the issuer knows to be uncovered is held by exactly one
      // assignment.
      if (from != types::kNoAgent &&
          !coordination::PartitionsUncovered(m, agents_.at(from)->brain().coverage())) {
        ++partition_violations_;
      }
    }
    Send(from, m);
  }
  for (const auto& m : out->coverage) Send(from, m);
  for (const auto& m : out->detection) Send(from, m);
  for (const auto& m : out->rescue) Send(from, m);
  events_.insert(events_.end(), out->event.begin(), out->event.end());
  for (const auto& e : out->event) tracker_->OnEvent(e);  // a reliable topic: all arrive
  out->Clear();
}

void MissionSim::Deliver(types::AgentId to, const SimMessage& m) {
  const double t = mission_time();
  if (to == types::kNoAgent) {  // the ground station
    std::visit(
        Overload{[&](const types::AgentState& s) { tracker_->OnState(s); },
                 [&](const types::CoverageState& c) { tracker_->OnCoverage(c); },
                 [&](const types::Detection& d) {
                   tracker_->OnDetection(d);
                   if (tracker_->detections().count(d.detection_id)) {
                     types::DetectionAck ack;
                     ack.detection_id = d.detection_id;
                     ack.mission_time_s = t;
                     ++acks_sent_;
                     Send(types::kNoAgent, ack);
                   }
                 },
                 [&](const types::RescueTask& r) { tracker_->OnRescue(r); }, [&](const auto&) {}},
        m);
    return;
  }
  if (agents_.at(to)->CommsMuted(t) || frozen_.count(to)) return;  // radio off, or stopped
  brain::Brain& b = agents_.at(to)->brain();
  brain::Outbox out;
  std::visit(Overload{[&](const types::AgentState& s) {
                        last_state_p_[{to, s.agent_id}] = now_p_;
                        lost_reported_.erase({to, s.agent_id});
                        b.OnState(s, t, &out);
                      },
                      [&](const types::ElectionMessage& e) { b.OnElection(e, t, &out); },
                      [&](const types::Allocation& a) { b.OnAllocation(a, t, &out); },
                      [&](const types::CoverageState& c) { b.OnCoverage(c, t); },
                      [&](const types::Detection& d) { b.OnDetection(d, t); },
                      [&](const types::DetectionAck& a) { b.OnDetectionAck(a, t); },
                      [&](const types::RescueTask& r) { b.OnRescue(r, t, &out); }},
             m);
  SendOutbox(to, &out);
}

void MissionSim::Step() {
  now_p_ += params_.step_s;
  for (const auto& [to, m] : network_.Deliver(now_p_)) Deliver(to, m);
  const double t = mission_time();
  // The transport's liveliness: a peer silent past the lease is reported lost, once.
  if (params_.liveliness_lease_s > 0.0) {
    for (const auto& [pair, last] : last_state_p_) {
      const auto [to, from] = pair;
      if (now_p_ - last <= params_.liveliness_lease_s || lost_reported_.count(pair)) continue;
      if (network_.Crashed(to) || frozen_.count(to) || agents_.at(to)->CommsMuted(t)) continue;
      lost_reported_.insert(pair);
      brain::Outbox out;
      agents_.at(to)->brain().OnPeerLost(from, t, &out);
      SendOutbox(to, &out);
    }
  }
  std::vector<const AgentRunner*> airborne;
  for (auto& [id, a] : agents_) {
    if (network_.Crashed(id) || frozen_.count(id)) continue;
    brain::Outbox out;
    a->AdvanceTo(t, &out);
    const bool muted = a->CommsMuted(t);
    if (muted) out.Clear();
    SendOutbox(id, &out);
    if (a->StateDue(t)) {
      const types::AgentState s = a->MakeState(t);
      if (!muted) Send(id, s);
    }
    const auto& e = a->brain().election();
    if (e.role() == coordination::ElectionRole::kLeader) leaders_by_term_[e.term()].insert(id);
    if (!a->vehicle().quadrotor().state().landed) airborne.push_back(a.get());
  }
  for (size_t i = 0; i < airborne.size(); ++i) {
    for (size_t j = i + 1; j < airborne.size(); ++j) {
      const double d = (airborne[i]->vehicle().quadrotor().state().body.p_W -
                        airborne[j]->vehicle().quadrotor().state().body.p_W)
                           .norm();
      if (d < min_separation_m_) {
        min_separation_m_ = d;
        closest_ = {airborne[i]->brain().id(),
                    airborne[j]->brain().id(),
                    t,
                    airborne[i]->brain().mode(),
                    airborne[j]->brain().mode(),
                    airborne[i]->vehicle().quadrotor().state().body.p_W,
                    airborne[j]->vehicle().quadrotor().state().body.p_W};
      }
    }
  }
  for (const auto& [id, a] : agents_) tracker_->SetGone(id, network_.Crashed(id));
}

bool MissionSim::Run(double max_mission_s) {
  while (mission_time() < max_mission_s) {
    Step();
    if (tracker_->MissionComplete()) return true;
  }
  return false;
}

}  // namespace swarm::sim
