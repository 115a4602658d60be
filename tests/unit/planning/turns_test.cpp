// Turns flown at speed: Dubins paths (they end where and how they are asked to, are no longer
// than a known path, bend no tighter than the radius) and sweeps joined by them (tracks kept
// whole, no cell of the area skipped by a camera looking every 5 m along the way).
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "swarm/planning/coverage.hpp"
#include "swarm/planning/turns.hpp"

namespace swarm::planning {
namespace {

double AngleDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

// The radius of the circle through three points (infinite when they are collinear).
double Circumradius(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (std::abs(cross) < 1e-12) return std::numeric_limits<double>::infinity();
  return (b - a).norm() * (c - b).norm() * (c - a).norm() / (2.0 * std::abs(cross));
}

TEST(Dubins, EveryPathEndsAtItsPoseAndIsNoShorterThanTheStraightLine) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-200.0, 200.0), h(-M_PI, M_PI);
  for (int trial = 0; trial < 2000; ++trial) {
    // Given two random poses and a turn radius of 20 m
    const Pose2 from{{xy(rng), xy(rng)}, h(rng)}, to{{xy(rng), xy(rng)}, h(rng)};
    // When the shortest Dubins path is taken
    const DubinsPath p = ShortestDubins(from, to, 20.0);
    // Then it ends at the target point with the target heading
    const Pose2 end = DubinsPoseAt(from, p, p.Length());
    ASSERT_LT((end.p_W - to.p_W).norm(), 1e-6) << "trial " << trial;
    ASSERT_LT(std::abs(AngleDiff(end.heading_rad, to.heading_rad)), 1e-6) << "trial " << trial;
    // and it is at least as long as the straight line, at most that plus two full circles
    EXPECT_GE(p.Length(), (to.p_W - from.p_W).norm() - 1e-9);
    EXPECT_LE(p.Length(), (to.p_W - from.p_W).norm() + 4.0 * M_PI * 20.0 + 1e-6);
  }
}

TEST(Dubins, AUTurnBetweenTracksIsTwoQuarterCirclesAndAStraight) {
  // Given a track ending at (0, 0) heading +x and the next starting 110 m to its left, heading
  // -x, with a radius of 20 m
  const Pose2 from{{0, 0}, 0.0}, to{{0, 110}, M_PI};
  const DubinsPath p = ShortestDubins(from, to, 20.0);
  // Then the turn is left, straight, left: pi r + S - 2 r long
  EXPECT_EQ(p.word, (std::array<char, 3>{'L', 'S', 'L'}));
  EXPECT_NEAR(p.Length(), M_PI * 20.0 + 110.0 - 40.0, 1e-9);
  // and it never comes back behind the track's end, nor goes farther than the radius beyond it.
  for (const auto& q : SampleDubins(from, p, 0.1)) {
    EXPECT_GE(q.x(), -1e-9);
    EXPECT_LE(q.x(), 20.0 + 1e-9);
  }
}

TEST(Dubins, SamplesTurnByNoMoreThanAskedAndBendNoTighterThanTheRadius) {
  const Pose2 from{{0, 0}, 0.3}, to{{-35, 80}, -2.0};
  const DubinsPath p = ShortestDubins(from, to, 25.0);
  const double step = 10.0 * M_PI / 180.0;
  const Path pts = SampleDubins(from, p, step);
  ASSERT_GE(pts.size(), 3u);
  EXPECT_LT((pts.back() - to.p_W).norm(), 1e-6);
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d a = pts[i] - pts[i - 1], b = pts[i + 1] - pts[i];
    const double turn = std::abs(AngleDiff(std::atan2(b.y(), b.x()), std::atan2(a.y(), a.x())));
    EXPECT_LE(turn, step + 1e-9) << "vertex " << i;
    // Points on one arc lie on its circle; where an arc meets the straight, the circle through
    // the three points is wider still.
    EXPECT_GE(Circumradius(pts[i - 1], pts[i], pts[i + 1]), 25.0 - 1e-6) << "vertex " << i;
  }
}

TEST(Dubins, RefusesARadiusThatIsNotPositive) {
  EXPECT_THROW(ShortestDubins({}, {{10, 0}, 0.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(JoinTracks({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {-1.0}), std::invalid_argument);
}

// A camera looking straight down every `spacing_m` along the path: a square of side w.
CoverageGrid Look(const Polygon& area, const Path& path, double w, double spacing_m) {
  CoverageGrid grid(area, 10.0);
  auto look = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d h(0.5 * w, 0.5 * w);
    grid.RecordLook(Rectangle(p - h, p + h), 1.0);
  };
  double carry = 0.0;  // metres since the last look
  look(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    double at = spacing_m - carry;
    for (; at <= d.norm(); at += spacing_m) look(path[i - 1] + d.normalized() * at);
    carry = d.norm() - (at - spacing_m);
  }
  return grid;
}

TEST(JoinTracks, KeepsEveryTrackWholeAndSkipsNoCellOfTheArea) {
  // Given a parallel track over 1 km x 600 m with the footprint of 100 m at 100 m (W = 115.5 m)
  const Polygon area = Rectangle({0, 0}, {1000, 600});
  const double w = 115.47, S = 0.95 * w;
  const Path sweep = ParallelTrack(area, S, {0, 0});
  // When its tracks are joined by turns of 20 m with 5 m of overrun
  TurnParams turns;
  turns.radius_m = 20.0;
  turns.overrun_m = 5.0;
  const Path joined = JoinTracks(sweep, turns);
  // Then every track of the sweep lies on the joined path: its two ends are on it, in order,
  // with nothing between them but the straight
  size_t at = 0;
  for (size_t k = 0; k + 1 < sweep.size(); k += 2) {
    while (at < joined.size() && (joined[at] - sweep[k]).norm() > 1e-6) {
      // The track's start may lie inside the straight the overrun extends it with.
      if (at + 1 < joined.size()) {
        const Eigen::Vector2d a = joined[at], b = joined[at + 1];
        const double s = (sweep[k] - a).dot(b - a) / (b - a).squaredNorm();
        if (s > 0.0 && s < 1.0 && (a + s * (b - a) - sweep[k]).norm() < 1e-6) break;
      }
      ++at;
    }
    ASSERT_LT(at + 1, joined.size()) << "track " << k / 2 << " start not on the path";
    const Eigen::Vector2d a = joined[at], b = joined[at + 1];
    const Eigen::Vector2d u = (sweep[k + 1] - sweep[k]).normalized();
    EXPECT_GT((b - a).dot(u), 0.0);
    EXPECT_LT(std::abs(Eigen::Vector2d(-u.y(), u.x()).dot(b - a)), 1e-6) << "track " << k / 2;
    EXPECT_GE((b - sweep[k]).dot(u), (sweep[k + 1] - sweep[k]).norm() - 1e-6);
    ++at;
  }
  // and no turn goes farther than the overrun and a radius beyond the tracks' ends
  for (const auto& p : joined) {
    EXPECT_GE(p.x(), sweep[0].x() - 25.0 - 1e-6);
    EXPECT_LE(p.x(), sweep[1].x() + 25.0 + 1e-6);
  }
  // and a camera looking every 5 m sees every cell, as along the sweep flown corner to corner.
  EXPECT_DOUBLE_EQ(Look(area, joined, w, 5.0).CoveredFraction(), 1.0);
  // The joined path is longer than the sweep by the turns' extra (pi r - 2 r) and overruns,
  // less what the chords of a turn sampled every 10 degrees cut off its arcs (0.13 %).
  const int turns_n = static_cast<int>(sweep.size() / 2) - 1;
  EXPECT_NEAR(PathLength(joined) - PathLength(sweep), turns_n * ((M_PI - 2.0) * 20.0 + 2.0 * 5.0),
              turns_n * 0.0013 * M_PI * 20.0);
}

TEST(JoinTracks, ARadiusOfZeroGivesTheSweepBack) {
  const Path sweep = ParallelTrack(Rectangle({0, 0}, {500, 500}), 100.0, {0, 0});
  EXPECT_EQ(JoinTracks(sweep, {}), sweep);
}

TEST(FilletCorners, ASquaresCornersAreArcsOfTheRadiusCuttingEachByNoMoreThanItsBulge) {
  // Given the first legs of an expanding square, 100 m apart, and turns of 20 m
  const Path square = {{0, 0}, {100, 0}, {100, 100}, {-100, 100}, {-100, -100}, {200, -100}};
  TurnParams p;
  p.radius_m = 20.0;
  const Path f = FilletCorners(square, p);
  // Then it starts and ends where the square does
  EXPECT_TRUE(f.front().isApprox(square.front()));
  EXPECT_TRUE(f.back().isApprox(square.back()));
  // every sample bends no tighter than the radius and turns by 10 degrees at most
  for (size_t k = 1; k + 1 < f.size(); ++k) {
    EXPECT_GE(Circumradius(f[k - 1], f[k], f[k + 1]), 20.0 - 1e-6) << k;
    const Eigen::Vector2d a = f[k] - f[k - 1], b = f[k + 1] - f[k];
    EXPECT_LE(std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))),
              10.0 * M_PI / 180 + 1e-9);
  }
  // each of the 4 corners is 2r - pi r / 2 shorter than the square's (a chord lies inside its
  // arc, so the samples are a little shorter still), and the flight passes the corner within
  // r (sqrt 2 - cos 5 deg), the arc's bulge and its chords' sag
  double len = 0.0, square_len = 0.0;
  for (size_t k = 1; k < f.size(); ++k) len += (f[k] - f[k - 1]).norm();
  for (size_t k = 1; k < square.size(); ++k) square_len += (square[k] - square[k - 1]).norm();
  EXPECT_NEAR(square_len - len, 4 * (2.0 - M_PI / 2) * 20.0, 0.5);
  for (size_t c = 1; c + 1 < square.size(); ++c) {
    double nearest = 1e9;
    for (size_t k = 1; k < f.size(); ++k) {
      const Eigen::Vector2d d = f[k] - f[k - 1];
      const double t = std::clamp((square[c] - f[k - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (f[k - 1] + t * d - square[c]).norm());
    }
    EXPECT_LE(nearest, 20.0 * (std::sqrt(2.0) - std::cos(5.0 * M_PI / 180)) + 1e-6) << c;
    EXPECT_GE(nearest, 20.0 * (std::sqrt(2.0) - 1.0) - 1e-6) << c;
  }
}

TEST(FilletCorners, ShortLegsTakeATighterArcAndStraightPointsAndARadiusOfZeroStay) {
  TurnParams p;
  p.radius_m = 20.0;
  // Given legs of 10 m: each arc starts at most 5 m before its corner (radius 5 m at 90 deg)
  const Path zigzag = {{0, 0}, {10, 0}, {10, 10}, {20, 10}};
  const Path f = FilletCorners(zigzag, p);
  for (size_t k = 1; k + 1 < f.size(); ++k) {
    EXPECT_GE(Circumradius(f[k - 1], f[k], f[k + 1]), 5.0 - 1e-6) << k;
  }
  EXPECT_TRUE(f[1].isApprox(Eigen::Vector2d(5, 0), 1e-9));
  // A point on a straight line and a radius of 0 leave the path as it is
  const Path straight = {{0, 0}, {50, 0}, {100, 0}};
  EXPECT_EQ(FilletCorners(straight, p), straight);
  EXPECT_EQ(FilletCorners(zigzag, {}), zigzag);
  p.radius_m = -1.0;
  EXPECT_THROW(FilletCorners(zigzag, p), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::planning
