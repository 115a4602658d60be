// A searcher's coverage samples: windows of its own sweeps and snapshots of its map.
#include "swarm/brain/coverage_publisher.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace swarm::brain {

CoveragePublisher::CoveragePublisher(types::AgentId self, double period_s)
    : self_(self), period_s_(period_s) {
  if (!(period_s_ > 0.0 && std::isfinite(period_s_))) {
    throw std::invalid_argument("coverage publisher: period_s must be positive (got " +
                                std::to_string(period_s_) + ")");
  }
}

void CoveragePublisher::Sample(planning::CoverageGrid* grid, double t, double p, Outbox* out) {
  if (p < next_p_ || !(snapshot_due_ || dirty_)) return;
  types::CoverageState c;
  c.agent_id = self_;
  c.mission_time_s = t;
  c.origin_W = grid->origin_W();
  c.cell_size_m = grid->cell_m();
  c.cols = static_cast<std::uint32_t>(grid->cols());
  c.rows = static_cast<std::uint32_t>(grid->rows());
  const auto [first, end] = grid->TakeLookWindow();
  if (snapshot_due_) {
    if (grid->CoveredFraction() > 0.0) c.swept_bits = grid->bits();
  } else if (end > first) {
    c.first_byte = static_cast<std::uint32_t>(first);
    c.swept_bits.assign(grid->bits().begin() + static_cast<std::ptrdiff_t>(first),
                        grid->bits().begin() + static_cast<std::ptrdiff_t>(end));
  }
  if (!c.swept_bits.empty()) {
    c.seq = ++seq_;
    out->coverage.push_back(std::move(c));
  }
  snapshot_due_ = dirty_ = false;
  next_p_ = p + period_s_;
}

}  // namespace swarm::brain
