// The shared coverage grid: which cells were swept and with what cumulative probability of
// detection, and a probability-of-containment map updated by Bayes. Merging coverage from
// several agents is a bitwise OR: any order, any duplicates, the same result.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "swarm/planning/geometry.hpp"

namespace swarm::planning {

/// The probability of detection, over the looks that held it, at which a place counts as seen.
constexpr double kSweptPod = 0.99;

class CoverageGrid {
 public:
  /// Cells of `cell_m` covering the area's bounding box from its south-west corner; a sample
  /// point counts as seen once the looks that held it would, with probability `swept_pod`,
  /// have detected a survivor there at least `sightings` times: the number of sightings a
  /// searcher needs before it reports (BrainParams::min_sightings). With one look's POD p, a
  /// point under n looks is seen at P(Binomial(n, p) >= sightings) >= swept_pod.
  /// @throws std::invalid_argument if sightings is not in [1, 16].
  CoverageGrid(const Polygon& area, double cell_m, double swept_pod = kSweptPod, int sightings = 1);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double cell_m() const { return cell_m_; }
  const Eigen::Vector2d& origin_W() const { return origin_; }
  int CellCount() const { return cols_ * rows_; }
  Eigen::Vector2d CellCenter(int index) const;
  /// Index of the cell containing p, or -1 outside the grid.
  int CellAt(const Eigen::Vector2d& p_W) const;
  /// The columns and rows of the grid that a polygon's bounding box spans, clipped to the grid
  /// (empty, c0 > c1 or r0 > r1, when it misses the grid).
  struct CellSpan {
    int c0 = 0, c1 = -1, r0 = 0, r1 = -1;
  };
  CellSpan Spanned(const Polygon& poly) const;
  /// Cells whose centre lies in the area (the ones that count).
  const std::vector<int>& AreaCells() const { return area_cells_; }

  /// One look over a footprint with probability of detection `pod`: every cell whose centre is
  /// inside gets its cumulative POD 1 - (1 - POD)(1 - pod). A cell is swept once looks (any,
  /// not one) have seen all its sample points, each to `swept_pod` together: its centre, its
  /// corners that are in the area (edge included), and the area's vertices it is nearest to. A
  /// survivor at the corner of a cell, or at a corner of the area, is then under enough
  /// footprints before the cell counts (one look from a climb swept a corner with a 4 % miss).
  /// Returns the number of area cells swept for the first time; their bytes join the look
  /// window.
  int RecordLook(const Polygon& footprint_W, double pod);
  /// The bytes of the bitset that looks swept for the first time since the last call, as
  /// [first, end) (empty: first == end), and a fresh window: what an agent publishes of its
  /// own sweeps.
  std::pair<std::size_t, std::size_t> TakeLookWindow();
  bool Swept(int index) const { return (bits_[index / 8] >> (index % 8)) & 1u; }
  double CumulativePod(int index) const { return pod_[index]; }
  /// Fraction of the area's cells swept at least once (O(1): the count is kept as cells are
  /// swept and merged).
  double CoveredFraction() const;
  /// Area cells not swept yet.
  std::vector<int> UncoveredCells() const;
  /// Area cells not swept yet whose centre lies in `poly`, in index order. It visits only the
  /// cells of the polygon's bounding box: planning asks it per region.
  std::vector<int> UncoveredCellsIn(const Polygon& poly) const;

  /// The swept bitset (LSB first, index = row * cols + col), as published on swarm/coverage.
  const std::vector<std::uint8_t>& bits() const { return bits_; }
  /// ORs another agent's bitset in; false (nothing changed) if its size does not match.
  /// `fresh`, if given, receives the number of area cells it swept for the first time.
  bool Merge(const std::vector<std::uint8_t>& other, std::size_t* fresh = nullptr);
  /// ORs in bytes [first_byte, first_byte + bytes.size()) of another agent's bitset; false
  /// (nothing changed) if they run past the end.
  bool MergeWindow(std::size_t first_byte,
                   const std::vector<std::uint8_t>& bytes,
                   std::size_t* fresh = nullptr);

 private:
  Eigen::Vector2d origin_;
  double cell_m_;
  int cols_, rows_;
  std::vector<std::uint8_t> bits_;
  std::vector<double> pod_;
  std::vector<int> area_cells_;
  std::vector<bool> in_area_;
  // Per sample point, the chance of each number of detections so far short of `sightings`
  // (j = 0 .. sightings - 1); their sum is the chance a survivor there would not yet have been
  // seen often enough to be reported.
  class Tallies {
   public:
    void Reset(std::size_t points, int sightings);
    void Look(std::size_t point, float pod);
    float Short(std::size_t point) const;

   private:
    int m_ = 1;
    std::vector<float> p_;
  };
  // Sample points: corner (r, c) at index r * (cols + 1) + c, owed if in the area; each cell's
  // centre; the area's vertices (extras), each owed by its nearest area cell.
  struct Extra {
    int cell;
    Eigen::Vector2d p_W;
  };
  float seen_miss_;  // a point is seen once its Short is down to this
  bool Seen(const Tallies& t, std::size_t point) const { return t.Short(point) <= seen_miss_; }
  std::vector<bool> corner_owed_;
  Tallies corners_, centres_, extra_tallies_;
  std::vector<Extra> extras_;
  std::vector<bool> has_extra_;  // per cell: whether any extra belongs to it (AllSeen skips)
  Eigen::Vector2d Corner(int r, int c) const { return origin_ + cell_m_ * Eigen::Vector2d(c, r); }
  bool AllSeen(int cell) const;
  void MarkSwept(int cell, int* fresh);
  std::size_t swept_area_cells_ = 0;  ///< kept as bits are set: the fraction is asked every tick
  std::size_t look_first_ = 0, look_end_ = 0;  ///< the look window, bytes [first, end)
};

/// Probability of containment over the grid's cells for one target (it sums to 1 over the
/// area), updated after looks by Bayes.
class ProbabilityMap {
 public:
  /// Uniform over the area's cells.
  explicit ProbabilityMap(const CoverageGrid& grid);
  /// Circular normal around a datum (last known position) with standard deviation sigma.
  ProbabilityMap(const CoverageGrid& grid, const Eigen::Vector2d& datum_W, double sigma_m);

  double Poc(int index) const { return poc_[index]; }
  double Total() const;
  /// An unsuccessful look at cells with probability of detection pod (each):
  /// POC_a' = POC_a (1 - POD_a) / (1 - sum_b POC_b POD_b), the others renormalised alike.
  void UnsuccessfulLook(const std::vector<int>& cells, double pod);
  /// A look over `cells` with false alarm rate alpha and missed detection rate beta, with or
  /// without a detection: POC_a' is proportional to POC_a times P(outcome | target in a), which
  /// is (1 - beta) or beta inside the look and alpha or (1 - alpha) outside it.
  void Look(const std::vector<int>& cells, bool detected, double alpha, double beta);
  /// Probability of success so far: 1 - the mass left, given the looks made.
  double ProbabilityOfSuccess() const { return 1.0 - remaining_; }

 private:
  std::vector<double> poc_;
  double remaining_ = 1.0;  // P(target not yet found), to report POS
};

/// POD of random search with coverage factor C: 1 - exp(-C).
double RandomSearchPod(double coverage);
/// POD of a parallel sweep under the inverse-cube law: erf(sqrt(pi) / 2 * C).
double InverseCubePod(double coverage);
/// 1 - prod (1 - POD_k).
double CumulativePod(const std::vector<double>& pods);

}  // namespace swarm::planning
