// Which side of a scenario disagreement leaves: see scenario_agreement.hpp.
#include "swarm/coordination/scenario_agreement.hpp"

#include <algorithm>

namespace swarm::coordination {

ScenarioAgreement::Verdict ScenarioAgreement::Heard(types::AgentId peer,
                                                    std::uint64_t digest,
                                                    std::uint32_t peer_seq,
                                                    std::uint32_t my_seq) {
  peers_[peer] = {digest, peer_seq};
  if (digest == mine_) return Verdict::kSame;
  int agree = 1, disagree = 0;
  std::uint32_t their_seq = 0;
  for (const auto& [id, p] : peers_) {
    if (p.digest == mine_) ++agree;
    if (p.digest == digest) {
      ++disagree;
      their_seq = std::max(their_seq, p.seq);
    }
  }
  if (disagree > agree || (disagree == agree && my_seq < their_seq)) return Verdict::kLeave;
  return Verdict::kOther;
}

}  // namespace swarm::coordination
