// Which of two processes claiming one agent id keeps it: see duplicate_id.hpp.
#include "swarm/coordination/duplicate_id.hpp"

namespace swarm::coordination {

DuplicateVerdict JudgeDuplicate(const IdClaim& mine, const IdClaim& theirs) {
  if (mine.seq != theirs.seq) {
    return mine.seq < theirs.seq ? DuplicateVerdict::kLeave : DuplicateVerdict::kKeep;
  }
  return mine.incarnation < theirs.incarnation ? DuplicateVerdict::kLeave : DuplicateVerdict::kKeep;
}

}  // namespace swarm::coordination
