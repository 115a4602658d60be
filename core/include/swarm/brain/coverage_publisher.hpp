// What a searcher says of its coverage map: at most one sample a coverage period, a window of
// the bytes its own looks swept since its last sample, or a snapshot of everything it knows
// swept (each republish period, and when a leader or a member is new). Windows keep the
// traffic of a large swarm small (a snapshot of a 2 km square is 5 kB); snapshots carry what a
// lost window or a partition kept from others.
#pragma once

#include <cstdint>
#include <string>

#include "swarm/brain/io.hpp"
#include "swarm/planning/coverage.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::brain {

class CoveragePublisher {
 public:
  /// @throws std::invalid_argument unless period_s is positive.
  CoveragePublisher(types::AgentId self, double period_s);

  /// Own looks swept new cells: the next sample carries them.
  void Swept() { dirty_ = true; }
  /// The next sample is a snapshot.
  void SnapshotDue() { snapshot_due_ = true; }
  /// The next sample may go at once (what was swept goes out now: e.g. on the way home).
  void Hurry() { next_p_ = 0.0; }
  /// At protocol time p (mission time t): the sample due, taken from `grid`'s look window, if
  /// the period is up and something is to be said. An empty grid is never said.
  void Sample(planning::CoverageGrid* grid, double t, double p, Outbox* out);
  /// An agent that does not search says nothing: what is due is forgotten.
  void Quiet() { snapshot_due_ = dirty_ = false; }

 private:
  types::AgentId self_;
  double period_s_;
  double next_p_ = 0.0;
  std::uint32_t seq_ = 0;
  bool dirty_ = false;         // own looks swept new cells since the last sample
  bool snapshot_due_ = false;  // the next sample is a snapshot
};

}  // namespace swarm::brain
