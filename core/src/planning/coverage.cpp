// Coverage grid and probability-of-containment map.
#include "swarm/planning/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::planning {

void CoverageGrid::Tallies::Reset(std::size_t points, int sightings) {
  m_ = sightings;
  p_.assign(points * static_cast<std::size_t>(m_), 0.0f);
  for (std::size_t k = 0; k < points; ++k) p_[k * static_cast<std::size_t>(m_)] = 1.0f;
}

void CoverageGrid::Tallies::Look(std::size_t point, float pod) {
  float* p = &p_[point * static_cast<std::size_t>(m_)];
  for (int j = m_ - 1; j >= 1; --j) p[j] = p[j] * (1.0f - pod) + p[j - 1] * pod;
  p[0] *= 1.0f - pod;
}

float CoverageGrid::Tallies::Short(std::size_t point) const {
  const float* p = &p_[point * static_cast<std::size_t>(m_)];
  float sum = 0.0f;
  for (int j = 0; j < m_; ++j) sum += p[j];
  return sum;
}

CoverageGrid::CoverageGrid(const Polygon& area, double cell_m, double swept_pod, int sightings)
    : cell_m_(cell_m), seen_miss_(static_cast<float>(1.0 - std::clamp(swept_pod, 0.0, 1.0))) {
  if (sightings < 1 || sightings > 16) {
    throw std::invalid_argument("coverage grid: sightings must be in [1, 16], not " +
                                std::to_string(sightings));
  }
  const auto [lo, hi] = Bounds(area);
  origin_ = lo;
  cols_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m - 1e-9)));
  bits_.assign((CellCount() + 7) / 8, 0);
  pod_.assign(CellCount(), 0.0);
  in_area_.assign(CellCount(), false);
  for (int i = 0; i < CellCount(); ++i) {
    if (Contains(area, CellCenter(i))) {
      in_area_[i] = true;
      area_cells_.push_back(i);
    }
  }
  centres_.Reset(static_cast<std::size_t>(CellCount()), sightings);
  corner_owed_.assign(static_cast<std::size_t>((cols_ + 1) * (rows_ + 1)), false);
  corners_.Reset(corner_owed_.size(), sightings);
  has_extra_.assign(CellCount(), false);
  for (int r = 0; r <= rows_; ++r) {
    for (int c = 0; c <= cols_; ++c) {
      corner_owed_[static_cast<std::size_t>(r * (cols_ + 1) + c)] = Contains(area, Corner(r, c));
    }
  }
  for (const auto& v : area) {
    int best = -1;
    double best_d = 1e300;
    const int at = CellAt(v);
    // The vertex's own cell if it counts, else the nearest that does (a sliver's corner).
    if (at >= 0 && in_area_[static_cast<std::size_t>(at)]) {
      best = at;
    } else {
      for (int i : area_cells_) {
        const double d = (CellCenter(i) - v).squaredNorm();
        if (d < best_d) {
          best_d = d;
          best = i;
        }
      }
    }
    if (best >= 0) {
      extras_.push_back({best, v});
      has_extra_[static_cast<std::size_t>(best)] = true;
    }
  }
  extra_tallies_.Reset(extras_.size(), sightings);
}

bool CoverageGrid::AllSeen(int i) const {
  if (!Seen(centres_, static_cast<std::size_t>(i))) return false;
  const int r = i / cols_, c = i % cols_;
  for (int dr = 0; dr <= 1; ++dr) {
    for (int dc = 0; dc <= 1; ++dc) {
      const auto k = static_cast<std::size_t>((r + dr) * (cols_ + 1) + c + dc);
      if (corner_owed_[k] && !Seen(corners_, k)) return false;
    }
  }
  if (!has_extra_[static_cast<std::size_t>(i)]) return true;
  for (std::size_t e = 0; e < extras_.size(); ++e) {
    if (extras_[e].cell == i && !Seen(extra_tallies_, e)) return false;
  }
  return true;
}

Eigen::Vector2d CoverageGrid::CellCenter(int i) const {
  return origin_ + cell_m_ * Eigen::Vector2d(i % cols_ + 0.5, i / cols_ + 0.5);
}

int CoverageGrid::CellAt(const Eigen::Vector2d& p) const {
  const int c = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_m_));
  const int r = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_m_));
  if (c < 0 || r < 0 || c >= cols_ || r >= rows_) return -1;
  return r * cols_ + c;
}

CoverageGrid::CellSpan CoverageGrid::Spanned(const Polygon& poly) const {
  CellSpan span;
  if (poly.empty()) return span;
  const auto [lo, hi] = Bounds(poly);
  span.c0 = std::max(0, static_cast<int>(std::floor((lo.x() - origin_.x()) / cell_m_)));
  span.c1 = std::min(cols_ - 1, static_cast<int>(std::floor((hi.x() - origin_.x()) / cell_m_)));
  span.r0 = std::max(0, static_cast<int>(std::floor((lo.y() - origin_.y()) / cell_m_)));
  span.r1 = std::min(rows_ - 1, static_cast<int>(std::floor((hi.y() - origin_.y()) / cell_m_)));
  return span;
}

void CoverageGrid::MarkSwept(int i, int* fresh) {
  if (Swept(i)) return;
  if (in_area_[static_cast<std::size_t>(i)]) {
    ++swept_area_cells_;
    ++*fresh;
    const auto byte = static_cast<std::size_t>(i / 8);
    if (look_first_ == look_end_) {
      look_first_ = byte;
      look_end_ = byte + 1;
    } else {
      look_first_ = std::min(look_first_, byte);
      look_end_ = std::max(look_end_, byte + 1);
    }
  }
  bits_[i / 8] |= static_cast<std::uint8_t>(1u << (i % 8));
}

int CoverageGrid::RecordLook(const Polygon& fp, double pod) {
  int fresh = 0;
  const CellSpan span = Spanned(fp);
  if (span.c0 > span.c1 || span.r0 > span.r1) return 0;
  // The sample points the footprint holds: corners of the spanned cells, centres, vertices;
  // each one's tally of detections takes this look's.
  const auto p = static_cast<float>(std::clamp(pod, 0.0, 1.0));
  for (int r = span.r0; r <= span.r1 + 1; ++r) {
    for (int c = span.c0; c <= span.c1 + 1; ++c) {
      const auto k = static_cast<std::size_t>(r * (cols_ + 1) + c);
      if (corner_owed_[k] && !Seen(corners_, k) && Contains(fp, Corner(r, c))) {
        corners_.Look(k, p);
      }
    }
  }
  for (std::size_t e = 0; e < extras_.size(); ++e) {
    if (!Seen(extra_tallies_, e) && Contains(fp, extras_[e].p_W)) extra_tallies_.Look(e, p);
  }
  for (int r = span.r0; r <= span.r1; ++r) {
    for (int c = span.c0; c <= span.c1; ++c) {
      const int i = r * cols_ + c;
      if (!Contains(fp, CellCenter(i))) continue;
      centres_.Look(static_cast<std::size_t>(i), p);
      pod_[i] = 1.0 - (1.0 - pod_[i]) * (1.0 - pod);
    }
  }
  // A cell whose last sample point this look saw is swept (a corner may complete a neighbour
  // of the span, whose centre an earlier look held).
  for (int r = std::max(0, span.r0 - 1); r <= std::min(rows_ - 1, span.r1 + 1); ++r) {
    for (int c = std::max(0, span.c0 - 1); c <= std::min(cols_ - 1, span.c1 + 1); ++c) {
      const int i = r * cols_ + c;
      if (!Swept(i) && AllSeen(i)) MarkSwept(i, &fresh);
    }
  }
  return fresh;
}

std::pair<std::size_t, std::size_t> CoverageGrid::TakeLookWindow() {
  const std::pair<std::size_t, std::size_t> w{look_first_, look_end_};
  look_first_ = look_end_ = 0;
  return w;
}

double CoverageGrid::CoveredFraction() const {
  if (area_cells_.empty()) return 0.0;
  return static_cast<double>(swept_area_cells_) / static_cast<double>(area_cells_.size());
}

std::vector<int> CoverageGrid::UncoveredCells() const {
  std::vector<int> out;
  for (int i : area_cells_) {
    if (!Swept(i)) out.push_back(i);
  }
  return out;
}

std::vector<int> CoverageGrid::UncoveredCellsIn(const Polygon& poly) const {
  std::vector<int> out;
  if (poly.size() < 3) return out;
  const CellSpan span = Spanned(poly);
  for (int r = span.r0; r <= span.r1; ++r) {
    for (int c = span.c0; c <= span.c1; ++c) {
      const int i = r * cols_ + c;
      if (in_area_[static_cast<std::size_t>(i)] && !Swept(i) && Contains(poly, CellCenter(i))) {
        out.push_back(i);
      }
    }
  }
  return out;
}

bool CoverageGrid::Merge(const std::vector<std::uint8_t>& other, std::size_t* fresh) {
  if (other.size() != bits_.size()) {
    if (fresh) *fresh = 0;
    return false;
  }
  return MergeWindow(0, other, fresh);
}

bool CoverageGrid::MergeWindow(std::size_t first_byte,
                               const std::vector<std::uint8_t>& bytes,
                               std::size_t* fresh) {
  if (fresh) *fresh = 0;
  if (first_byte > bits_.size() || bytes.size() > bits_.size() - first_byte) return false;
  for (std::size_t j = 0; j < bytes.size(); ++j) {
    const std::size_t k = first_byte + j;
    const auto gained = static_cast<std::uint8_t>(bytes[j] & ~bits_[k]);
    if (gained == 0) continue;
    for (int b = 0; b < 8; ++b) {
      const std::size_t i = 8 * k + static_cast<std::size_t>(b);
      if (((gained >> b) & 1u) && i < in_area_.size() && in_area_[i]) {
        ++swept_area_cells_;
        if (fresh) ++*fresh;
      }
    }
    bits_[k] |= bytes[j];
  }
  return true;
}

ProbabilityMap::ProbabilityMap(const CoverageGrid& grid) : poc_(grid.CellCount(), 0.0) {
  const double p = 1.0 / static_cast<double>(std::max<size_t>(1, grid.AreaCells().size()));
  for (int i : grid.AreaCells()) poc_[i] = p;
}

ProbabilityMap::ProbabilityMap(const CoverageGrid& grid, const Eigen::Vector2d& datum, double sigma)
    : poc_(grid.CellCount(), 0.0) {
  double sum = 0.0;
  for (int i : grid.AreaCells()) {
    poc_[i] = std::exp(-(grid.CellCenter(i) - datum).squaredNorm() / (2.0 * sigma * sigma));
    sum += poc_[i];
  }
  for (double& p : poc_) p /= sum;
}

double ProbabilityMap::Total() const {
  double s = 0.0;
  for (double p : poc_) s += p;
  return s;
}

void ProbabilityMap::UnsuccessfulLook(const std::vector<int>& cells, double pod) {
  double found = 0.0;  // sum_b POC_b POD_b
  for (int i : cells) found += poc_[i] * pod;
  const double den = 1.0 - found;
  if (den <= 0.0) return;  // certain detection of a certain target: nothing left to update
  for (int i : cells) poc_[i] *= (1.0 - pod);
  for (double& p : poc_) p /= den;
  remaining_ *= den;
}

void ProbabilityMap::Look(const std::vector<int>& cells, bool detected, double alpha, double beta) {
  std::vector<bool> in(poc_.size(), false);
  for (int i : cells) in[i] = true;
  double z = 0.0;
  for (size_t i = 0; i < poc_.size(); ++i) {
    const double like = in[i] ? (detected ? 1.0 - beta : beta) : (detected ? alpha : 1.0 - alpha);
    poc_[i] *= like;
    z += poc_[i];
  }
  if (z <= 0.0) return;
  for (double& p : poc_) p /= z;
}

double RandomSearchPod(double c) { return 1.0 - std::exp(-c); }
double InverseCubePod(double c) { return std::erf(std::sqrt(M_PI) / 2.0 * c); }
double CumulativePod(const std::vector<double>& pods) {
  double miss = 1.0;
  for (double p : pods) miss *= 1.0 - p;
  return 1.0 - miss;
}

}  // namespace swarm::planning
