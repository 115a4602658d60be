// What the swarm could have swept: see sweep_bound.hpp.
#include "swarm/brain/sweep_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::brain {

bool SweepBoundParams::IsValid(std::string* error) const {
  if (!(camera.fov_deg > 0.0 && camera.fov_deg < 170.0)) {
    if (error) *error = "camera fov_deg must be in (0, 170)";
    return false;
  }
  if (!(max_speed_m_s > 0.0 && std::isfinite(max_speed_m_s))) {
    if (error) *error = "max_speed_m_s must be finite and positive";
    return false;
  }
  return true;
}

SweepBound::SweepBound(const planning::CoverageGrid& grid,
                       const physics::Terrain& terrain,
                       SweepBoundParams params)
    : params_(params),
      origin_W_(grid.origin_W()),
      cell_m_(grid.cell_m()),
      cols_(grid.cols()),
      rows_(grid.rows()),
      floor_m_(0.0),
      mask_(grid.bits().size(), 0) {
  std::string error;
  if (!params_.IsValid(&error)) throw std::invalid_argument("sweep bound: " + error);
  double lowest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < grid.CellCount(); ++c) {
    lowest = std::min(lowest, terrain.Height(grid.CellCenter(c)));
  }
  floor_m_ = std::isfinite(lowest) ? lowest : 0.0;
}

double SweepBound::Reach(double altitude_m) const {
  const double height = std::max(0.0, altitude_m - floor_m_);
  const double t = std::tan(0.5 * params_.camera.fov_deg * M_PI / 180.0);
  return height * t * std::sqrt(2.0) + cell_m_ * std::sqrt(2.0);
}

void SweepBound::MarkCapsule(const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b,
                             double r,
                             std::vector<std::uint8_t>* taken) {
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - r, hi = a.cwiseMax(b).array() + r;
  const int c0 = std::max(0, static_cast<int>(std::floor((lo.x() - origin_W_.x()) / cell_m_)));
  const int r0 = std::max(0, static_cast<int>(std::floor((lo.y() - origin_W_.y()) / cell_m_)));
  const int c1 =
      std::min(cols_ - 1, static_cast<int>(std::floor((hi.x() - origin_W_.x()) / cell_m_)));
  const int r1 =
      std::min(rows_ - 1, static_cast<int>(std::floor((hi.y() - origin_W_.y()) / cell_m_)));
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) {
      const Eigen::Vector2d p = origin_W_ + cell_m_ * Eigen::Vector2d(col + 0.5, row + 0.5);
      const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((p - (a + s * ab)).norm() > r) continue;
      const int cell = row * cols_ + col;
      if (Reachable(cell)) continue;
      mask_[cell / 8] = static_cast<std::uint8_t>(mask_[cell / 8] | (1u << (cell % 8)));
      // A cell claimed before a camera was known to be within reach of it is taken now.
      if (held_.erase(cell) == 0) continue;
      if (taken->empty()) taken->assign(mask_.size(), 0);
      (*taken)[cell / 8] = static_cast<std::uint8_t>((*taken)[cell / 8] | (1u << (cell % 8)));
    }
  }
}

std::vector<std::uint8_t> SweepBound::Witness(types::AgentId agent,
                                              const Eigen::Vector3d& p_W,
                                              double t_s) {
  std::vector<std::uint8_t> taken;
  if (!p_W.allFinite()) return taken;
  const auto it = last_.find(agent);
  double r = Reach(p_W.z());
  Eigen::Vector2d from = p_W.head<2>();
  if (it != last_.end()) {
    const double dt = std::abs(t_s - it->second.t_s);
    const double flown = (p_W.head<2>() - it->second.p_W.head<2>()).norm();
    // A flight from the last state sweeps a corridor (at the higher of the two reaches); a jump
    // faster than any airframe flies witnesses its two ends only.
    if (flown <= params_.max_speed_m_s * dt + cell_m_) {
      from = it->second.p_W.head<2>();
      r = std::max(r, Reach(it->second.p_W.z()));
    }
  }
  MarkCapsule(from, p_W.head<2>(), r, &taken);
  last_[agent] = {p_W, t_s};
  return taken;
}

SweepBound::Verdict SweepBound::Bound(types::CoverageState* claim,
                                      const std::vector<std::uint8_t>& known,
                                      bool vouched) {
  Verdict v;
  if (claim->cols != static_cast<std::uint32_t>(cols_) ||
      claim->rows != static_cast<std::uint32_t>(rows_) || claim->first_byte >= mask_.size()) {
    return v;
  }
  for (std::size_t k = 0; k < claim->swept_bits.size(); ++k) {
    const std::size_t at = claim->first_byte + k;
    if (at >= mask_.size()) break;
    const std::uint8_t old = at < known.size() ? known[at] : 0;
    const auto outside = static_cast<std::uint8_t>(claim->swept_bits[k] & ~mask_[at] & ~old);
    if (outside == 0) continue;
    for (int bit = 0; bit < 8; ++bit) {
      if (((outside >> bit) & 1u) == 0) continue;
      const int cell = static_cast<int>(8 * at) + bit;
      if (cell >= cols_ * rows_) {  // padding past the last cell: no cell to claim
        claim->swept_bits[k] = static_cast<std::uint8_t>(claim->swept_bits[k] & ~(1u << bit));
        continue;
      }
      const auto [it, first] = held_.emplace(cell, claim->agent_id);
      if (vouched || (!first && it->second != claim->agent_id)) {
        ++v.confirmed;  // taken: the mask learns it, and nothing is held for it any more
        mask_[at] = static_cast<std::uint8_t>(mask_[at] | (1u << bit));
        held_.erase(it);
        continue;
      }
      ++v.dropped;
      claim->swept_bits[k] = static_cast<std::uint8_t>(claim->swept_bits[k] & ~(1u << bit));
    }
  }
  return v;
}

}  // namespace swarm::brain
