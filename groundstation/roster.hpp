// The ground station's picture of the swarm: latest state and membership of every agent, the
// --until conditions evaluated on it, and its text rendering.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarm/coordination/membership.hpp"
#include "swarm/mission/scenario.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::gs {

/// One clause of --until. All clauses of a condition must hold.
struct UntilClause {
  enum class Kind {
    kAllDiscovered,
    kMissionComplete,
    kDiscoveredAtLeast,
    kLostAtLeast,
    kElapsedAtLeast
  };
  Kind kind = Kind::kAllDiscovered;
  double value = 0.0;
};

/// Parses e.g. "all-discovered", "mission-complete", "discovered>=5", "lost>=1,elapsed>=3".
/// @returns nullopt with *error naming the bad clause.
std::optional<std::vector<UntilClause>> ParseUntil(const std::string& text, std::string* error);

class Roster {
 public:
  Roster(const mission::Scenario& scenario, const coordination::MembershipParams& params);

  /// Feeds one heard state; appends membership events.
  void OnState(const types::AgentState& s,
               double now_s,
               std::vector<coordination::MemberEvent>* events);
  void OnTransportLost(types::AgentId id,
                       double now_s,
                       std::vector<coordination::MemberEvent>* events);
  void Tick(double now_s, std::vector<coordination::MemberEvent>* events);

  std::size_t expected() const { return scenario_.agents.size(); }
  std::size_t discovered() const { return membership_.members().size(); }
  /// Agents declared lost or failed (and not back).
  std::size_t lost() const;
  bool Holds(const std::vector<UntilClause>& until,
             double elapsed_s,
             bool mission_complete = false) const;

  const coordination::Membership& membership() const { return membership_; }
  /// The latest accepted state of each agent heard.
  const std::map<types::AgentId, types::AgentState>& last() const { return last_; }

  /// The live table shown to the operator.
  std::string Render(double now_s, double elapsed_s, const char* title = "roster") const;
  /// Per-agent summary for the exit report.
  nlohmann::json ToJson(double now_s) const;

 private:
  const mission::Scenario& scenario_;
  coordination::Membership membership_;
  std::map<types::AgentId, types::AgentState> last_;
};

}  // namespace swarm::gs
