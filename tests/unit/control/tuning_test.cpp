// NSGA-II gain tuning: the returned front is non-dominated, the knee is on it, runs repeat.
#include "swarm/control/tuning.hpp"

#include <gtest/gtest.h>

namespace swarm::control {
namespace {

bool Dominates(const TuningPoint& a, const TuningPoint& b) {
  return a.iae_m_s <= b.iae_m_s && a.energy_wh <= b.energy_wh &&
         (a.iae_m_s < b.iae_m_s || a.energy_wh < b.energy_wh);
}

TEST(TuningTest, FrontIsNonDominatedAndRepeatable) {
  TuningParams p;
  p.population = 8;
  p.generations = 3;
  p.seed = 7;
  const physics::Airframe a = physics::ThesisAirframe();
  int generations_seen = 0;
  const TuningResult r = TuneObsGains(a, p, [&](int, double) { ++generations_seen; });
  EXPECT_EQ(generations_seen, 3);
  ASSERT_FALSE(r.front.empty());
  for (const auto& x : r.front) {
    for (const auto& y : r.front) EXPECT_FALSE(Dominates(x, y));
    for (int i = 0; i < ObsGainVector::kSize; ++i) {
      EXPECT_GE(x.x[i], ObsGainVector::LowerBounds()[i]);
      EXPECT_LE(x.x[i], ObsGainVector::UpperBounds()[i]);
    }
  }
  // The knee is one of the front's points, and the same seed gives the same front.
  bool chosen_on_front = false;
  for (const auto& x : r.front) chosen_on_front |= x.x == r.chosen.x;
  EXPECT_TRUE(chosen_on_front);
  const TuningResult again = TuneObsGains(a, p);
  ASSERT_EQ(again.front.size(), r.front.size());
  for (size_t i = 0; i < r.front.size(); ++i) EXPECT_EQ(again.front[i].x, r.front[i].x);
}

TEST(TuningTest, UnstableGainsArePenalisedNotNaN) {
  std::vector<double> x = ObsGainVector::FromGains(ObsGains{});
  x[2] = 1e-3;  // almost no rate damping: the attitude loop cannot hold
  x[0] = 30.0;
  const TuningPoint p = EvaluateGains(physics::ThesisAirframe(), x, 200.0);
  EXPECT_TRUE(std::isfinite(p.iae_m_s));
  EXPECT_GT(p.iae_m_s,
            EvaluateGains(physics::ThesisAirframe(), ObsGainVector::FromGains(ObsGains{}), 200.0)
                .iae_m_s);
}

TEST(TuningTest, KneeRule) {
  std::vector<TuningPoint> front(3);
  front[0].iae_m_s = 0.0, front[0].energy_wh = 10.0;
  front[1].iae_m_s = 1.0, front[1].energy_wh = 1.0;
  front[2].iae_m_s = 10.0, front[2].energy_wh = 0.0;
  EXPECT_EQ(KneePoint(front), 1u);
}

}  // namespace
}  // namespace swarm::control
