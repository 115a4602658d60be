// Formation control: graph matrices, consensus references, shapes, sliding-mode convergence.
#include "swarm/control/formation.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace swarm::control {
namespace {

TEST(FormationGraphTest, MatricesOfTheDiamond) {
  const FormationGraph g = FormationGraph::Complete(4);
  const Eigen::MatrixXd L = g.Laplacian();
  EXPECT_TRUE(L.rowwise().sum().isZero(1e-12));
  EXPECT_TRUE(L.isApprox(L.transpose()));
  EXPECT_DOUBLE_EQ(g.Degree()(0, 0), 3.0);
  const Eigen::MatrixXd G = g.Interaction();
  EXPECT_DOUBLE_EQ(G(0, 0), 4.0);  // degree 3 plus being the leader
  EXPECT_TRUE(g.Connected());
  EXPECT_TRUE(g.Invertible());
  // G~ = (G^D + G^L)^-1 G has a unit diagonal.
  const Eigen::MatrixXd Gn = g.NormalisedInteraction();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(Gn(i, i), 1.0, 1e-12);
}

TEST(FormationGraphTest, InvertibleOnlyConnectedWithALeader) {
  FormationGraph no_leader = FormationGraph::Complete(4);
  no_leader.leaders.setZero();
  EXPECT_FALSE(no_leader.Invertible());
  FormationGraph split = FormationGraph::Complete(4);
  split.adjacency.setZero();
  split.adjacency(0, 1) = split.adjacency(1, 0) = 1;
  split.adjacency(2, 3) = split.adjacency(3, 2) = 1;  // {2, 3} sees no leader
  EXPECT_FALSE(split.Connected());
  EXPECT_FALSE(split.Invertible());
  EXPECT_TRUE(FormationGraph::Chain(6).Invertible());
}

TEST(FormationGraphTest, ConsensusReferencesConvergeToTheFormation) {
  const FormationGraph g = FormationGraph::Chain(5);
  const auto d = ShapeOffsets(Shape::kWedge, 5, 10.0);
  const Eigen::Vector2d r(100, 50);
  // In formation, every reference is the agent's own desired place (a fixed point).
  std::vector<Eigen::Vector2d> x;
  for (const auto& di : d) x.push_back(r + di);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(ConsensusReference(g, i, x, d, r).isApprox(x[i]));
  // From anywhere, moving each agent to its reference converges to the formation.
  std::vector<Eigen::Vector2d> y = {{0, 0}, {5, 80}, {-40, 3}, {200, 200}, {17, -60}};
  for (int iter = 0; iter < 2000; ++iter) {
    std::vector<Eigen::Vector2d> next;
    for (int i = 0; i < 5; ++i) next.push_back(ConsensusReference(g, i, y, d, r));
    y = next;
  }
  for (int i = 0; i < 5; ++i) EXPECT_LT((y[i] - (r + d[i])).norm(), 1e-6) << i;
}

TEST(FormationShapeTest, SeparationAndSizes) {
  for (Shape s : {Shape::kLine, Shape::kColumn, Shape::kRectangle, Shape::kWedge}) {
    for (int n = 2; n <= 10; ++n) {
      const auto o = ShapeOffsets(s, n, 10.0);
      ASSERT_EQ(o.size(), static_cast<size_t>(n));
      EXPECT_EQ(o[0], Eigen::Vector2d::Zero());
      EXPECT_GE(MinimumSeparation(o), 10.0 - 1e-9) << ToString(s) << " " << n;
    }
  }
  EXPECT_NEAR(MinimumSeparation(ShapeOffsets(Shape::kTriangle, 3, 10.0)), 10.0, 1e-9);
  EXPECT_NEAR(MinimumSeparation(ShapeOffsets(Shape::kDiamond, 4, 10.0)), 10.0, 1e-9);
  EXPECT_EQ(ShapeFor(4), Shape::kDiamond);
  EXPECT_EQ(ShapeFor(3), Shape::kTriangle);  // after a loss, diamond becomes triangle
}

TEST(FormationShapeTest, ActualOffsetInTheLeaderFrame) {
  const Eigen::Vector2d leader(10, 20);
  const double yaw = 0.7;
  const Eigen::Vector2d off(-3, 2);
  const Eigen::Vector2d follower = leader + Eigen::Rotation2Dd(yaw).toRotationMatrix() * off;
  EXPECT_TRUE(ActualOffset(leader, yaw, follower).isApprox(off, 1e-12));
}

// Followers as double integrators under the sliding-mode law, the leader flying the thesis'
// scenario 1 path (0,0) to (0,10) over 10 s; returns the largest error after `after_s`.
double FlyDiamond(double gust_from_s, double gust_to_s, double after_s, double* worst_sep) {
  SlidingModeParams p;
  const std::vector<Eigen::Vector2d> offsets = {{0, 0}, {-2, -2}, {0, -4}, {2, -2}};
  std::vector<Eigen::Vector2d> pos = {{0, 0}, {-3, 0}, {-1, -1}, {3, -4}};
  std::vector<Eigen::Vector2d> vel(4, Eigen::Vector2d::Zero());
  double worst = 0.0;
  *worst_sep = 1e9;
  const double dt = 0.005;
  for (double t = 0.0; t < 40.0; t += dt) {
    // Leader: smooth 0 -> 10 m along y in 10 s (yaw 0 keeps the thesis' offsets world-aligned).
    const double s = std::min(t / 10.0, 1.0);
    const double y = 10.0 * (3 * s * s - 2 * s * s * s);
    const double vy = t < 10.0 ? 10.0 * (6 * s - 6 * s * s) / 10.0 : 0.0;
    const double ay = t < 10.0 ? 10.0 * (6 - 12 * s) / 100.0 : 0.0;
    pos[0] = {0, y};
    vel[0] = {0, vy};
    const Eigen::Vector2d gust =
        (t >= gust_from_s && t < gust_to_s) ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d::Zero();
    for (int i = 1; i < 4; ++i) {
      const Eigen::Vector2d a =
          SlidingModeFormation(pos[0], vel[0], {0, ay}, 0.0, offsets[i], pos[i], vel[i], p);
      // The gust acts as a drag push of about 0.5 m/s^2 per m/s of relative wind.
      vel[i] += (a + 0.5 * gust) * dt;
      pos[i] += vel[i] * dt;
      if (t >= after_s) worst = std::max(worst, (pos[0] + offsets[i] - pos[i]).norm());
    }
    *worst_sep = std::min(*worst_sep, MinimumSeparation(pos));
  }
  return worst;
}

TEST(SlidingModeTest, DiamondConvergesAsInScenario1) {
  double sep = 0;
  // Thesis: the formation errors converge in 13 s.
  EXPECT_LT(FlyDiamond(1e9, 1e9, 13.0, &sep), 0.05);
  EXPECT_GT(sep, 0.5);  // they never collide on the way
}

TEST(SlidingModeTest, RecoversFromAGustAsInScenario2) {
  double sep = 0;
  // A gust from 20 s to 25 s; thesis: back to zero error 1 s after it.
  EXPECT_LT(FlyDiamond(20.0, 25.0, 27.0, &sep), 0.05);
  // And during the gust the boundary-layer SMC keeps the error small.
  EXPECT_LT(FlyDiamond(20.0, 25.0, 20.5, &sep), 0.3);
}

}  // namespace
}  // namespace swarm::control
