// Sweeps of scattered cells: tracks only where the cells lie, every cell's corners under a
// footprint of the sweep width, a full strip swept as a parallel track along its length,
// runs joined across small gaps only, nearest first.
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "swarm/planning/cell_sweep.hpp"

namespace swarm::planning {
namespace {

constexpr double kCell = 10.0;
constexpr double kSpacing = 110.0;
constexpr double kWidth = kSpacing / 0.95;  // the sweep width the spacing leaves 5 % of

CellSweepParams Params() {
  CellSweepParams p;
  p.cell_m = kCell;
  p.spacing_m = kSpacing;
  p.sweep_width_m = kWidth;
  p.merge_gap_m = kSpacing;
  p.turn_cost_m = 89.0;
  return p;
}

// Cell centres of the cells [c0, c1) x [r0, r1) of a grid from the origin.
std::vector<Eigen::Vector2d> Block(int c0, int c1, int r0, int r1) {
  std::vector<Eigen::Vector2d> out;
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) out.emplace_back((c + 0.5) * kCell, (r + 0.5) * kCell);
  }
  return out;
}

// Whether q lies under a square footprint of side kWidth flown along the track a-b.
bool UnderTrack(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d n(-d.y(), d.x());
  const double along = (q - a).dot(d), across = (q - a).dot(n);
  return std::abs(across) <= 0.5 * kWidth + 1e-9 && along >= -0.5 * kWidth - 1e-9 &&
         along <= (b - a).norm() + 0.5 * kWidth + 1e-9;
}

bool CornersSeen(const Path& tracks, const Eigen::Vector2d& centre) {
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      const Eigen::Vector2d corner = centre + kCell * Eigen::Vector2d(sx, sy);
      bool seen = false;
      for (size_t k = 0; k + 1 < tracks.size() && !seen; k += 2) {
        seen = UnderTrack(tracks[k], tracks[k + 1], corner);
      }
      if (!seen) return false;
    }
  }
  return true;
}

double TrackLength(const Path& tracks) {
  double len = 0.0;
  for (size_t k = 0; k + 1 < tracks.size(); k += 2) len += (tracks[k + 1] - tracks[k]).norm();
  return len;
}

TEST(SweepCells, AFullStripIsSweptAlongItsLengthFromTheCornerNearestTheStart) {
  // Given a strip of 200 m x 1000 m of cells and a start below its south-west corner
  const auto cells = Block(0, 20, 0, 100);
  // When it is swept
  const Path p = SweepCells(cells, Params(), {0.0, -50.0});
  // Then two tracks run its length, half a spacing inside its ends, the first from the
  // south-west, each down the middle of its half
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0].x(), 50.0, 1e-9);
  EXPECT_NEAR(p[0].y(), 55.0, 1e-9);
  EXPECT_NEAR(p[1].y(), 945.0, 1e-9);
  EXPECT_NEAR(p[2].x(), 150.0, 1e-9);
  EXPECT_NEAR(p[2].y(), 945.0, 1e-9);
  EXPECT_NEAR(p[3].y(), 55.0, 1e-9);
}

TEST(SweepCells, EveryCellOfScatteredPatchesHasItsCornersUnderTheFootprint) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> at(0, 80), size(1, 25);
  for (int trial = 0; trial < 200; ++trial) {
    // Given a few random rectangular patches of cells
    std::vector<Eigen::Vector2d> cells;
    const int patches = 1 + trial % 5;
    for (int k = 0; k < patches; ++k) {
      const int c0 = at(rng), r0 = at(rng);
      const auto b = Block(c0, c0 + size(rng), r0, r0 + size(rng));
      cells.insert(cells.end(), b.begin(), b.end());
    }
    // When they are swept
    const Path p = SweepCells(cells, Params(), {0.0, 0.0});
    // Then every corner of every cell lies under a footprint of the sweep width on a track
    ASSERT_EQ(p.size() % 2, 0u);
    for (const auto& c : cells) ASSERT_TRUE(CornersSeen(p, c)) << "trial " << trial;
  }
}

TEST(SweepCells, AFrameIsSweptOnlyWhereItsCellsLie) {
  // Given the frame 80 m wide that a square pattern of 500 m left unseen around its rings
  std::vector<Eigen::Vector2d> cells;
  for (const auto& c : Block(0, 50, 0, 50)) {
    if (c.x() < 80.0 || c.x() > 420.0 || c.y() < 80.0 || c.y() > 420.0) cells.push_back(c);
  }
  // When it is swept
  const Path p = SweepCells(cells, Params(), {0.0, 0.0});
  // Then one track runs along each side (never across the middle), about a perimeter's worth
  for (const auto& c : cells) ASSERT_TRUE(CornersSeen(p, c));
  EXPECT_LE(TrackLength(p), 4.0 * 500.0);
  for (size_t k = 0; k + 1 < p.size(); k += 2) {
    const Eigen::Vector2d mid = 0.5 * (p[k] + p[k + 1]);
    EXPECT_FALSE(mid.x() > 120.0 && mid.x() < 380.0 && mid.y() > 120.0 && mid.y() < 380.0)
        << "track " << k / 2 << " crosses the swept middle";
  }
}

TEST(SweepCells, RunsOfABandAreOneTrackAcrossAGapUnderTheMergeGapOnly) {
  // Given two runs of one row of cells, 60 m apart, then 300 m apart
  auto two_runs = [](int gap_cells) {
    auto cells = Block(0, 20, 0, 1);
    const auto more = Block(20 + gap_cells, 40 + gap_cells, 0, 1);
    cells.insert(cells.end(), more.begin(), more.end());
    return cells;
  };
  // Then the near ones are one track and the far ones two, flown on from the first's end
  EXPECT_EQ(SweepCells(two_runs(6), Params(), {0.0, 0.0}).size(), 2u);
  const Path far = SweepCells(two_runs(30), Params(), {0.0, 0.0});
  ASSERT_EQ(far.size(), 4u);
  EXPECT_LT(far[1].x(), far[2].x());
  EXPECT_LT(far[2].x(), far[3].x());
}

TEST(SweepCells, OneCellIsAShortTrackThroughItsMiddle) {
  const Path p = SweepCells({{105.0, 205.0}}, Params(), {0.0, 0.0});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR((0.5 * (p[0] + p[1]) - Eigen::Vector2d(105.0, 205.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((p[1] - p[0]).norm(), 2.0, 1e-9);
}

TEST(SweepCells, NoCellsNoTracksAndBadParamsAreRefused) {
  EXPECT_TRUE(SweepCells({}, Params(), {0.0, 0.0}).empty());
  CellSweepParams bad = Params();
  bad.spacing_m = 5.0;  // under a cell
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("spacing_m"), std::string::npos);
  EXPECT_THROW(SweepCells({{5.0, 5.0}}, bad, {0.0, 0.0}), std::invalid_argument);
  bad = Params();
  bad.turn_cost_m = -1.0;
  EXPECT_THROW(SweepCells({{5.0, 5.0}}, bad, {0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::planning
