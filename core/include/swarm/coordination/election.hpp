// Leader election with terms (Raft's election, without its log): a pure state machine fed with
// election messages and the time, returning the messages to send.
//
// Safety rule (at most one leader per term):
// - An agent votes at most once per term, and a candidate needs a quorum of
//   floor(|E| / 2) + 1 votes, where E is its view of the electorate: the scenario's agents less
//   those that *announced* their own failure.
// - An agent that announced its failure never votes or campaigns again, so the agents that can
//   vote are a subset E_true of every agent's view, and every view has |E| >= |E_true|.
// - Two quorums, one per candidate, therefore each hold more than half of E_true, so they
//   share a voter. That voter voted for only one of them in the term.
// - Agents that fell silent are not removed: they may be alive on the other side of a
//   partition. So a minority cannot elect; it keeps flying its last allocation.
//
// Leader stickiness: while a leader was heard within the minimum election timeout, vote
// requests are ignored (Raft section 6), so a lossy or rejoining agent cannot depose it.
// Check-quorum: followers acknowledge each LEADER message, and a leader that has not heard a
// quorum for an election timeout steps down, so a cut-off leader does not hold its side.
// Pre-vote (Raft thesis 9.6): a timed-out agent first asks whether it could win the next term,
// without changing anyone's term; only with a quorum of yes does it start the real election.
// An agent cut off in a minority therefore never inflates its term, and rejoins by simply
// following the leader it hears.
//
// Ranking by performance score Y (thesis alg. 4.2), then id: election timeouts are shorter for
// higher scores, so the best live agent normally campaigns first and wins; and an agent that
// is itself campaigning refuses a pre-vote to a worse-ranked one. Votes themselves are
// first-come, so ranking never blocks an election (and never touches safety).
#pragma once

#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "swarm/types/messages.hpp"

namespace swarm::coordination {

struct ElectionParams {
  double heartbeat_period_s = 0.1;  ///< the leader's LEADER messages
  double timeout_min_s = 0.18;      ///< election timeout, randomised in [min, max]
  double timeout_max_s = 0.33;
  /// How followers tell the leader they follow it (check-quorum). True: each answers every
  /// LEADER message with an acknowledging vote, on the election topic every agent hears, so
  /// with N agents every one hears N - 1 acknowledgements per heartbeat (N^2 messages for the
  /// swarm). False: the caller passes each follower's state (which names its term and leader
  /// already) to OnFollowerState, and nobody sends acknowledgements.
  bool ack_by_message = true;
  /// A leader that has not heard a quorum acknowledge it within this window steps down.
  /// 0: timeout_max_s. With acknowledgements by state it must cover a few state periods.
  double quorum_window_s = 0.0;
  double QuorumWindow() const { return quorum_window_s > 0.0 ? quorum_window_s : timeout_max_s; }
  bool IsValid(std::string* error) const;
};

enum class ElectionRole : std::uint8_t { kFollower, kPreCandidate, kCandidate, kLeader, kOut };
const char* ToString(ElectionRole role);

/// Thesis alg. 4.2's performance score Y in [0, 1]: battery 50 %, health 40 %, nearness to the
/// swarm's centre 10 % (distance over `spread_m`, capped).
double PerformanceScore(double battery_soc,
                        double health,
                        double distance_to_centre_m,
                        double spread_m);

class Election {
 public:
  Election(types::AgentId self,
           const std::vector<types::AgentId>& electorate,
           const ElectionParams& params,
           std::uint64_t seed);

  /// Starts the clock (the first election timeout counts from here).
  void Start(double now_s);
  void OnMessage(const types::ElectionMessage& m,
                 double now_s,
                 std::vector<types::ElectionMessage>* out);
  /// An agent announced its own failure: it leaves the electorate (for ever).
  void OnAnnouncedFailure(types::AgentId id,
                          double now_s,
                          std::vector<types::ElectionMessage>* out);
  /// This agent fails: it announces nothing itself here, but stops taking part.
  void Leave();
  void SetScore(double score) { score_ = score; }
  /// Whether this agent may campaign (it always votes). Safety does not depend on it; liveness
  /// needs a quorum of voters and at least one live agent with candidacy.
  void SetCandidacy(bool candidacy) { candidacy_ = candidacy; }
  /// A follower's state: when it names this agent as the leader of this term, it counts as
  /// that follower's acknowledgement (with ack_by_message false).
  void OnFollowerState(types::AgentId id, std::uint32_t term, types::AgentId leader, double now);
  void Tick(double now_s, std::vector<types::ElectionMessage>* out);

  ElectionRole role() const { return role_; }
  std::uint32_t term() const { return term_; }
  /// The leader of the current term as far as this agent knows (0: none).
  types::AgentId leader() const { return leader_; }
  std::size_t quorum() const { return electorate_.size() / 2 + 1; }
  const std::set<types::AgentId>& electorate() const { return electorate_; }

 private:
  void BecomeFollower(std::uint32_t term);
  void StartPreVote(double now_s, std::vector<types::ElectionMessage>* out);
  void StartElection(double now_s, std::vector<types::ElectionMessage>* out);
  bool LeaderRecentlyHeard(double now_s) const;
  void BecomeLeader(double now_s, std::vector<types::ElectionMessage>* out);
  void ResetTimeout(double now_s);
  types::ElectionMessage Make(types::ElectionKind kind,
                              types::AgentId candidate,
                              bool granted,
                              double now_s) const;
  bool RanksAbove(double score, types::AgentId id) const;

  types::AgentId self_;
  std::set<types::AgentId> electorate_;
  ElectionParams params_;
  std::mt19937_64 rng_;
  ElectionRole role_ = ElectionRole::kFollower;
  std::uint32_t term_ = 0;
  types::AgentId voted_for_ = types::kNoAgent;
  types::AgentId leader_ = types::kNoAgent;
  std::set<types::AgentId> votes_;
  std::set<types::AgentId> pre_votes_;
  double score_ = 1.0;
  bool candidacy_ = true;
  double deadline_s_ = 0.0;       // election timeout
  double leader_heard_s_ = -1e9;  // last LEADER message of the current leader
  double leader_since_s_ = 0.0;
  std::map<types::AgentId, double> acks_;  // as leader: last acknowledgement per follower
  double next_heartbeat_s_ = 0.0;          // as leader
  double next_resend_s_ = 0.0;             // as (pre-)candidate
};

}  // namespace swarm::coordination
