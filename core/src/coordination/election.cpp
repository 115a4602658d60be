// Raft-style leader election.
#include "swarm/coordination/election.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::coordination {

bool ElectionParams::IsValid(std::string* error) const {
  if (!(heartbeat_period_s > 0.0) || !(timeout_min_s > heartbeat_period_s) ||
      !(timeout_max_s > timeout_min_s)) {
    if (error) *error = "election: heartbeat < timeout min < timeout max, all positive";
    return false;
  }
  if (!(quorum_window_s == 0.0 || quorum_window_s >= heartbeat_period_s)) {
    if (error) *error = "election: the quorum window is 0 (the timeout) or at least a heartbeat";
    return false;
  }
  return true;
}

const char* ToString(ElectionRole role) {
  switch (role) {
    case ElectionRole::kFollower:
      return "follower";
    case ElectionRole::kPreCandidate:
      return "pre_candidate";
    case ElectionRole::kCandidate:
      return "candidate";
    case ElectionRole::kLeader:
      return "leader";
    case ElectionRole::kOut:
      return "out";
  }
  return "?";
}

double PerformanceScore(double soc, double health, double d, double spread) {
  const double near = spread > 0.0 ? 1.0 - std::min(1.0, d / spread) : 1.0;
  return std::clamp(0.5 * soc + 0.4 * health + 0.1 * near, 0.0, 1.0);
}

Election::Election(types::AgentId self,
                   const std::vector<types::AgentId>& electorate,
                   const ElectionParams& params,
                   std::uint64_t seed)
    : self_(self),
      electorate_(electorate.begin(), electorate.end()),
      params_(params),
      rng_(seed ^ (0x9E3779B97F4A7C15ULL * self)) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument(error);
}

void Election::Start(double now) { ResetTimeout(now); }

void Election::ResetTimeout(double now) {
  // Better-scored agents time out sooner: they usually campaign first.
  std::uniform_real_distribution<double> u(params_.timeout_min_s, params_.timeout_max_s);
  const double rank_delay = (1.0 - score_) * 0.5 * (params_.timeout_max_s - params_.timeout_min_s);
  deadline_s_ = now + u(rng_) + rank_delay;
}

types::ElectionMessage Election::Make(types::ElectionKind kind,
                                      types::AgentId candidate,
                                      bool granted,
                                      double now) const {
  types::ElectionMessage m;
  m.sender_id = self_;
  m.kind = kind;
  m.term = term_;
  m.candidate_id = candidate;
  m.granted = granted;
  m.score = std::clamp(score_, 0.0, 1.0);
  m.mission_time_s = now;
  return m;
}

bool Election::RanksAbove(double score, types::AgentId id) const {
  // The candidate ranks at least as high as this agent: higher score, or equal and lower id.
  if (score != score_) return score > score_;
  return id <= self_;
}

void Election::BecomeFollower(std::uint32_t term) {
  if (term > term_) {
    term_ = term;
    voted_for_ = types::kNoAgent;
    leader_ = types::kNoAgent;
  }
  role_ = ElectionRole::kFollower;
  votes_.clear();
}

bool Election::LeaderRecentlyHeard(double now) const {
  return leader_ != types::kNoAgent && now - leader_heard_s_ < params_.timeout_min_s;
}

void Election::StartPreVote(double now, std::vector<types::ElectionMessage>* out) {
  role_ = ElectionRole::kPreCandidate;
  leader_ = types::kNoAgent;
  pre_votes_ = {self_};
  ResetTimeout(now);
  types::ElectionMessage m = Make(types::ElectionKind::kPreVote, self_, false, now);
  m.term = term_ + 1;
  out->push_back(m);
  if (pre_votes_.size() >= quorum()) StartElection(now, out);
}

void Election::StartElection(double now, std::vector<types::ElectionMessage>* out) {
  ++term_;
  role_ = ElectionRole::kCandidate;
  leader_ = types::kNoAgent;
  voted_for_ = self_;
  votes_ = {self_};
  ResetTimeout(now);
  out->push_back(Make(types::ElectionKind::kRequestVote, self_, false, now));
  next_resend_s_ = now + 0.5 * params_.heartbeat_period_s;
  if (votes_.size() >= quorum()) BecomeLeader(now, out);  // a swarm of one
}

void Election::BecomeLeader(double now, std::vector<types::ElectionMessage>* out) {
  role_ = ElectionRole::kLeader;
  leader_ = self_;
  leader_heard_s_ = now;
  leader_since_s_ = now;
  acks_.clear();
  out->push_back(Make(types::ElectionKind::kLeader, self_, false, now));
  next_heartbeat_s_ = now + params_.heartbeat_period_s;
}

// Over 80 lines: one message of each of the five kinds, each branch the rule of its own
// paper section (pre-vote, stale terms, stickiness, vote, heartbeat); split it and the rules
// read apart from the order they are checked in.
void Election::OnMessage(const types::ElectionMessage& m,
                         double now,
                         std::vector<types::ElectionMessage>* out) {
  if (role_ == ElectionRole::kOut || m.sender_id == self_) return;
  if (electorate_.count(m.sender_id) == 0) return;  // not a voter (or it announced its failure)
  // Pre-votes change no term.
  if (m.kind == types::ElectionKind::kPreVote) {
    // Pre-votes prefer the better: an agent ranked above the asker that is itself about to
    // campaign says no, once; a lower-ranked one says yes.
    const bool grant = m.term > term_ && !LeaderRecentlyHeard(now) &&
                       role_ != ElectionRole::kLeader && m.candidate_id == m.sender_id &&
                       (RanksAbove(m.score, m.sender_id) || role_ == ElectionRole::kFollower);
    // A refusal carries the voter's own term, so a candidate that fell
    // behind catches up instead of asking for a term nobody will grant.
    types::ElectionMessage reply =
        Make(types::ElectionKind::kPreVoteReply, m.sender_id, grant, now);
    reply.term = grant ? m.term : term_;
    out->push_back(reply);
    return;
  }
  if (m.kind == types::ElectionKind::kPreVoteReply) {
    if (m.candidate_id != self_) return;
    if (m.granted && role_ == ElectionRole::kPreCandidate && m.term == term_ + 1) {
      pre_votes_.insert(m.sender_id);
      if (pre_votes_.size() >= quorum()) StartElection(now, out);
    } else if (!m.granted && m.term > term_) {
      BecomeFollower(m.term);
    }
    return;
  }
  if (m.term < term_) {
    // A leader of an older term is still asserting itself: tell it our term, so it steps down
    // and the swarm can agree again (rather than this agent waiting for ever outside it).
    if (m.kind == types::ElectionKind::kLeader) {
      out->push_back(Make(types::ElectionKind::kVote, m.sender_id, false, now));
    }
    return;  // stale
  }
  // Leader stickiness (Raft, section 6): while a leader was heard within the minimum election
  // timeout, a vote request is ignored outright, term included. A candidate that merely lost a
  // few heartbeats, or rejoins from a partition, cannot depose a working leader.
  if (m.kind == types::ElectionKind::kRequestVote && leader_ != types::kNoAgent &&
      leader_ != m.sender_id && now - leader_heard_s_ < params_.timeout_min_s) {
    return;
  }
  if (m.term > term_) BecomeFollower(m.term);
  switch (m.kind) {
    case types::ElectionKind::kRequestVote: {
      const bool grant = (voted_for_ == types::kNoAgent || voted_for_ == m.candidate_id) &&
                         m.candidate_id == m.sender_id;
      if (grant) {
        voted_for_ = m.sender_id;
        ResetTimeout(now);  // give the candidate time to win
      }
      out->push_back(Make(types::ElectionKind::kVote, m.sender_id, grant, now));
      break;
    }
    case types::ElectionKind::kVote:
      if (role_ == ElectionRole::kCandidate && m.candidate_id == self_ && m.granted) {
        votes_.insert(m.sender_id);
        if (votes_.size() >= quorum()) BecomeLeader(now, out);
      } else if (role_ == ElectionRole::kLeader && m.candidate_id == self_ && m.granted) {
        acks_[m.sender_id] = now;  // a follower confirming it follows this term's leader
      }
      break;
    case types::ElectionKind::kPreVote:
    case types::ElectionKind::kPreVoteReply:
      break;  // handled above
    case types::ElectionKind::kLeader:
      // A leader of this term: there can only be one, so follow it.
      if (role_ != ElectionRole::kLeader) {
        role_ = ElectionRole::kFollower;
        votes_.clear();
      }
      leader_ = m.sender_id;
      leader_heard_s_ = now;
      ResetTimeout(now);
      // Acknowledge, so the leader knows it still has a quorum (check-quorum); or let this
      // agent's states, which name its leader and term, say so (ack_by_message false).
      if (params_.ack_by_message) {
        out->push_back(Make(types::ElectionKind::kVote, m.sender_id, true, now));
      }
      break;
  }
}

void Election::OnAnnouncedFailure(types::AgentId id,
                                  double now,
                                  std::vector<types::ElectionMessage>* out) {
  if (electorate_.erase(id) == 0) return;
  if (id == leader_) {
    leader_ = types::kNoAgent;
    // The leader is gone for certain: no need to wait for its heartbeats to stop. The best
    // ranked campaigns first: each waits only its rank delay, (1 - score) of the timeout range.
    if (role_ == ElectionRole::kFollower) {
      deadline_s_ = now + (1.0 - score_) * (params_.timeout_max_s - params_.timeout_min_s);
    }
  }
  if (role_ == ElectionRole::kCandidate) {
    votes_.erase(id);
    if (votes_.size() >= quorum()) BecomeLeader(now, out);
  } else if (role_ == ElectionRole::kPreCandidate) {
    pre_votes_.erase(id);
    if (pre_votes_.size() >= quorum()) StartElection(now, out);
  }
}

void Election::Leave() {
  role_ = ElectionRole::kOut;
  leader_ = types::kNoAgent;
}

void Election::OnFollowerState(types::AgentId id,
                               std::uint32_t term,
                               types::AgentId leader,
                               double now) {
  if (role_ != ElectionRole::kLeader || leader != self_ || term != term_) return;
  if (id == self_ || electorate_.count(id) == 0) return;
  acks_[id] = now;
}

void Election::Tick(double now, std::vector<types::ElectionMessage>* out) {
  if (role_ == ElectionRole::kOut) return;
  if (role_ == ElectionRole::kLeader) {
    leader_heard_s_ = now;
    // Check-quorum: a leader that has not heard a quorum acknowledge it for an election
    // timeout steps down, so that a cut-off leader stops holding its side (whose agents would
    // otherwise ignore every candidate) and the swarm can elect again once the cut heals.
    if (now - leader_since_s_ > params_.QuorumWindow()) {
      std::size_t recent = 1;  // itself
      for (const auto& [id, t] : acks_) recent += now - t <= params_.QuorumWindow() ? 1 : 0;
      if (recent < quorum()) {
        role_ = ElectionRole::kFollower;
        leader_ = types::kNoAgent;
        ResetTimeout(now);
        return;
      }
    }
    if (now >= next_heartbeat_s_) {
      out->push_back(Make(types::ElectionKind::kLeader, self_, false, now));
      next_heartbeat_s_ = now + params_.heartbeat_period_s;
    }
    return;
  }
  if (now >= deadline_s_) {
    if (!candidacy_) {  // votes, never campaigns
      ResetTimeout(now);
      return;
    }
    StartPreVote(now, out);
    next_resend_s_ = now + 0.5 * params_.heartbeat_period_s;
    return;
  }
  // A lossy link must not lose an election: ask again, twice a heartbeat period, until the
  // timeout (answers are idempotent: a voter repeats the vote it gave).
  if ((role_ == ElectionRole::kPreCandidate || role_ == ElectionRole::kCandidate) &&
      now >= next_resend_s_) {
    types::ElectionMessage m =
        Make(role_ == ElectionRole::kCandidate ? types::ElectionKind::kRequestVote
                                               : types::ElectionKind::kPreVote,
             self_, false, now);
    if (role_ == ElectionRole::kPreCandidate) m.term = term_ + 1;
    out->push_back(m);
    next_resend_s_ = now + 0.5 * params_.heartbeat_period_s;
  }
}

}  // namespace swarm::coordination
