// IAMSAR pattern geometry: leg lengths, spacing, turns, everything inside the area.
#include "swarm/planning/patterns.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "swarm/planning/coverage.hpp"

namespace swarm::planning {
namespace {

const Polygon kArea = Rectangle({0, 0}, {1000, 600});

double TurnAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - b;
  return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));  // + left, - right
}

void ExpectInside(const Polygon& area, const Path& p) {
  for (const auto& q : p) EXPECT_TRUE(Contains(area, q)) << q.transpose();
}

TEST(PatternsTest, ParallelTrackGeometry) {
  const double S = 100;
  const Path p = ParallelTrack(kArea, S, {0, 0});
  ExpectInside(kArea, p);
  ASSERT_EQ(p.size(), 12u);                                  // 6 legs of 2 points: ceil(600 / 100)
  EXPECT_TRUE(p.front().isApprox(Eigen::Vector2d(50, 50)));  // S/2 inside both sides
  for (size_t k = 0; k < 6; ++k) {
    const Eigen::Vector2d a = p[2 * k], b = p[2 * k + 1];
    EXPECT_NEAR(a.y(), S * (static_cast<double>(k) + 0.5), 1e-9);  // legs S apart
    EXPECT_NEAR(b.y(), a.y(), 1e-9);                               // along the long (x) axis
    EXPECT_NEAR((b - a).norm(), 1000 - S, 1e-9);
    EXPECT_EQ(b.x() > a.x(), k % 2 == 0);  // alternating
  }
  // n (L - S) + (n - 1) S
  EXPECT_NEAR(PathLength(p), 6 * (1000 - S) + 5 * S, 1e-6);
}

TEST(PatternsTest, ParallelTrackStartsAtTheNearestCorner) {
  const Path p = ParallelTrack(kArea, 100, {990, 590});
  EXPECT_TRUE(p.front().isApprox(Eigen::Vector2d(950, 550)));
}

TEST(PatternsTest, CreepingLineRunsAlongTheShortAxis) {
  const Path p = CreepingLine(kArea, 100, {0, 0});
  ExpectInside(kArea, p);
  ASSERT_EQ(p.size(), 20u);  // 10 legs across the 1000 m side
  EXPECT_NEAR(p[0].x(), p[1].x(), 1e-9);
  EXPECT_NEAR(std::abs(p[1].y() - p[0].y()), 500, 1e-9);
}

TEST(PatternsTest, ExpandingSquareLegsAndTurns) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const double S = 100;
  const Path p = ExpandingSquare(area, {500, 500}, S, 0.0);
  ExpectInside(area, p);
  EXPECT_TRUE(p.front().isApprox(Eigen::Vector2d(500, 500)));
  // Legs S, S, 2S, 2S, 3S, 3S ...; every turn 90 degrees left.
  for (int leg = 1; leg <= 8; ++leg) {
    EXPECT_NEAR((p[leg] - p[leg - 1]).norm(), S * ((leg + 1) / 2), 1e-9) << leg;
  }
  for (int k = 1; k <= 7; ++k) EXPECT_NEAR(TurnAngle(p[k - 1], p[k], p[k + 1]), M_PI / 2, 1e-9);
  // 2k legs total S k (k + 1).
  double eight = 0.0;
  for (int leg = 1; leg <= 8; ++leg) eight += (p[leg] - p[leg - 1]).norm();
  EXPECT_NEAR(eight, S * 4 * 5, 1e-9);
}

TEST(PatternsTest, ExpandingSquareCoversTheArea) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const double W = 100;
  const Path p = ExpandingSquare(area, {500, 500}, W, 0.0);
  CoverageGrid grid(area, 10.0);
  for (size_t i = 1; i < p.size(); ++i) {
    const double len = (p[i] - p[i - 1]).norm();
    for (double s = 0.0; s <= len; s += W / 4) {
      const Eigen::Vector2d c = p[i - 1] + (p[i] - p[i - 1]) * (s / len);
      grid.RecordLook(
          Rectangle(c - Eigen::Vector2d(W / 2, W / 2), c + Eigen::Vector2d(W / 2, W / 2)), 1.0);
    }
  }
  EXPECT_GE(grid.CoveredFraction(), 0.999);  // the geometry: every place under a footprint
}

// Whether every leg of p lies wholly inside the polygon.
bool LegsInside(const Polygon& area, const Path& p) {
  for (size_t k = 1; k < p.size(); ++k) {
    const auto in = ClipSegment(area, p[k - 1], p[k]);
    if (in.size() != 1 || (in[0].second - in[0].first).norm() < (p[k] - p[k - 1]).norm() - 1e-6) {
      return false;
    }
  }
  return true;
}

TEST(PatternsTest, ExpandingSquareWithinKeepsEveryLegInsideItsCell) {
  const double S = 110;
  // Given a square cell with the datum at its middle: whole rings until a leg would leave it
  const Polygon square = Rectangle({0, 0}, {500, 500});
  const Path p = ExpandingSquareWithin(square, {250, 250}, S, 0.0);
  EXPECT_TRUE(LegsInside(square, p));
  EXPECT_TRUE(p.front().isApprox(Eigen::Vector2d(250, 250)));
  // the legs S, S, 2S, 2S, 3S, 3S, 4S, 4S fit (the last ends at (30, 30)); 5S would leave it
  ASSERT_EQ(p.size(), 9u);
  EXPECT_TRUE(p.back().isApprox(Eigen::Vector2d(30, 30), 1e-9));
  // and the same legs as the expanding square, as far as they go
  const Path full = ExpandingSquare(square, {250, 250}, S, 0.0);
  for (size_t k = 0; k < p.size(); ++k) EXPECT_TRUE(p[k].isApprox(full[k], 1e-9)) << k;
  // Given a Voronoi-like cell cut by a diagonal (the case study's), and an L-shaped one: no leg
  // leaves the cell, and none runs along the cut, as the expanding square's clipped legs do
  const Polygon cut = {{0, 0}, {500, 0}, {500, 250}, {250, 500}, {0, 500}};
  const auto along_cut = [](const Path& path) {
    const auto on = [](const Eigen::Vector2d& q) { return std::abs(q.x() + q.y() - 750) < 1e-6; };
    for (size_t k = 1; k < path.size(); ++k) {
      if (on(path[k - 1]) && on(path[k])) return true;
    }
    return false;
  };
  const Path in_cut = ExpandingSquareWithin(cut, {250, 250}, S, 0.0);
  EXPECT_TRUE(LegsInside(cut, in_cut));
  EXPECT_FALSE(along_cut(in_cut));
  EXPECT_TRUE(along_cut(ExpandingSquare(cut, {250, 250}, S, 0.0)));
  const Polygon ell = {{0, 0}, {600, 0}, {600, 300}, {300, 300}, {300, 600}, {0, 600}};
  const Path in_ell = ExpandingSquareWithin(ell, {150, 150}, S, 0.0);
  EXPECT_GE(in_ell.size(), 3u);
  EXPECT_TRUE(LegsInside(ell, in_ell));
  // A datum outside, or a first leg that does not fit: nothing (the cell is swept instead)
  EXPECT_TRUE(ExpandingSquareWithin(square, {600, 250}, S, 0.0).empty());
  EXPECT_TRUE(ExpandingSquareWithin(square, {450, 250}, S, 0.0).empty());
}

TEST(PatternsTest, SectorSearchTriangles) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const Path p = SectorSearch(area, {500, 500}, 200, M_PI / 2);
  ASSERT_EQ(p.size(), 10u);
  for (size_t k = 1; k < p.size(); ++k) EXPECT_NEAR((p[k] - p[k - 1]).norm(), 200, 1e-9);
  for (size_t k = 1; k + 1 < p.size(); ++k) {
    EXPECT_NEAR(TurnAngle(p[k - 1], p[k], p[k + 1]), -2 * M_PI / 3, 1e-9);  // 120 right
  }
  // Every third point is back at the datum.
  EXPECT_TRUE(p[3].isApprox(Eigen::Vector2d(500, 500), 1e-9));
  EXPECT_TRUE(p[9].isApprox(Eigen::Vector2d(500, 500), 1e-9));
  EXPECT_EQ(SectorSearch(area, {500, 500}, 200, 0, true).size(), 19u);
}

TEST(PatternsTest, TrackLineReturnsOffsetToTheRight) {
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const Path p = TrackLine(area, {{100, 500}, {900, 500}}, 50);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_TRUE(p[2].isApprox(Eigen::Vector2d(900, 450)));  // right of eastbound is south
  EXPECT_TRUE(p[3].isApprox(Eigen::Vector2d(100, 450)));
}

TEST(PatternsTest, ContourSearchKeepsTheSensorHeight) {
  const physics::TerrainPeak peak{{500, 500}, 100, 120, 120};
  const physics::Terrain terrain({peak});
  const Polygon area = Rectangle({0, 0}, {1000, 1000});
  const auto p = ContourSearch(area, terrain, peak, 50, 40, 20, 300);
  ASSERT_GT(p.size(), 100u);
  for (const auto& q : p) EXPECT_NEAR(q.z() - terrain.Height(q.head<2>()), 50, 1e-9);
  // Descending overall: it starts high on the hill and ends low.
  EXPECT_GT(p.front().z(), p.back().z() + 50);
  // One turn later the spiral is S farther out.
  const size_t turn = static_cast<size_t>(std::round(2 * M_PI / 0.1));
  EXPECT_NEAR((p[turn].head<2>() - peak.center_W).norm() - (p[0].head<2>() - peak.center_W).norm(),
              40, 0.5);
}

TEST(PatternsTest, MultiUnitSweepGivesEachUnitItsStrip) {
  const auto paths = MultiUnitParallelSweep(kArea, 4, 50, {0, 0});
  ASSERT_EQ(paths.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    for (const auto& q : paths[k]) {
      EXPECT_GE(q.x(), 250.0 * k - 1e-9);
      EXPECT_LE(q.x(), 250.0 * (k + 1) + 1e-9);
    }
  }
}

TEST(PatternsTest, NonConvexAreaIsClipped) {
  // An L-shaped area: the sweep never leaves it.
  const Polygon L = {{0, 0}, {1000, 0}, {1000, 400}, {400, 400}, {400, 1000}, {0, 1000}};
  const Path p = BoustrophedonSweep(L, 100, 0.0, {0, 0});
  ExpectInside(L, p);
  for (size_t i = 0; i + 1 < p.size(); i += 2) {
    const Eigen::Vector2d mid = 0.5 * (p[i] + p[i + 1]);
    EXPECT_TRUE(Contains(L, mid));
  }
}

}  // namespace
}  // namespace swarm::planning
