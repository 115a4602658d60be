// A simulated network for deterministic simulation of the swarm's protocols: seeded latency,
// loss, duplication (and so reordering), partitions and crashes. Time is the caller's.
#pragma once

#include <cstdint>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <vector>

#include "swarm/types/messages.hpp"

namespace swarm::coordination {

struct SimNetworkParams {
  double latency_min_s = 0.002;
  double latency_max_s = 0.02;
  double loss = 0.0;       ///< probability a copy is dropped
  double duplicate = 0.0;  ///< probability a copy is delivered twice
};

template <typename Message>
class SimNetwork {
 public:
  SimNetwork(const SimNetworkParams& params, std::uint64_t seed) : params_(params), rng_(seed) {}

  /// Broadcast from `from` to every agent in `to` but itself, at time now_s.
  void Send(types::AgentId from,
            const Message& m,
            const std::vector<types::AgentId>& to,
            double now_s) {
    if (crashed_.count(from)) return;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_real_distribution<double> lat(params_.latency_min_s, params_.latency_max_s);
    for (types::AgentId dst : to) {
      if (dst == from) continue;
      const int copies = u(rng_) < params_.duplicate ? 2 : 1;
      for (int c = 0; c < copies; ++c) {
        if (u(rng_) < params_.loss) continue;
        queue_.push({now_s + lat(rng_), seq_++, from, dst, m});
      }
    }
  }

  /// Messages due by now_s, in delivery order, as (destination, message). Messages to crashed
  /// agents and across partitions (judged at delivery) are dropped.
  std::vector<std::pair<types::AgentId, Message>> Deliver(double now_s) {
    std::vector<std::pair<types::AgentId, Message>> out;
    while (!queue_.empty() && queue_.top().at_s <= now_s) {
      const Pending p = queue_.top();
      queue_.pop();
      if (crashed_.count(p.to) || crashed_.count(p.from) || !Connected(p.from, p.to)) continue;
      out.emplace_back(p.to, p.message);
    }
    return out;
  }

  /// Agents in different groups cannot talk; agents not listed are in group 0.
  void Partition(const std::map<types::AgentId, int>& group) { group_ = group; }
  void Heal() { group_.clear(); }
  void Crash(types::AgentId id) { crashed_.insert(id); }
  /// A crashed node back (a restarted process): it sends and receives again.
  void Revive(types::AgentId id) { crashed_.erase(id); }
  /// Changes loss, duplication and latency from now on.
  void SetParams(const SimNetworkParams& params) { params_ = params; }
  const SimNetworkParams& params() const { return params_; }
  bool Crashed(types::AgentId id) const { return crashed_.count(id) > 0; }
  bool Connected(types::AgentId a, types::AgentId b) const { return GroupOf(a) == GroupOf(b); }

 private:
  struct Pending {
    double at_s;
    std::uint64_t seq;  // ties in time keep send order, for determinism
    types::AgentId from, to;
    Message message;
    bool operator>(const Pending& o) const { return at_s != o.at_s ? at_s > o.at_s : seq > o.seq; }
  };
  int GroupOf(types::AgentId id) const {
    const auto it = group_.find(id);
    return it == group_.end() ? 0 : it->second;
  }

  SimNetworkParams params_;
  std::mt19937_64 rng_;
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> queue_;
  std::uint64_t seq_ = 0;
  std::map<types::AgentId, int> group_;
  std::set<types::AgentId> crashed_;
};

}  // namespace swarm::coordination
