// Squadron search: the formation's plan, its reference on mission time, and flying a slot.
#include "swarm/brain/squadron_search.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/brain/energy.hpp"
#include "swarm/brain/guidance.hpp"
#include "swarm/brain/routes.hpp"

namespace swarm::brain {

SquadronSearch::SquadronSearch(const StrategyInputs& in, bool centralised)
    : self_(in.self),
      params_(*in.params),
      search_height_m_(in.scenario->search_height_m),
      area_(in.scenario->area_W),
      grid_origin_W_(in.grid->origin_W()),
      cell_m_(in.grid->cell_m()),
      spacing_m_(in.spacing_m),
      centralised_(centralised) {
  std::vector<mission::AgentSpec> searchers;
  for (const auto& a : in.scenario->agents) {
    if (a.role == types::Role::kSearch) searchers.push_back(a);
  }
  if (searchers.empty()) return;
  Passes box;
  std::tie(box.lo, box.hi) = planning::Bounds(area_);
  // Legs along the long axis; the formation advances across it.
  const bool legs_along_y = (box.hi.y() - box.lo.y()) >= (box.hi.x() - box.lo.x());
  box.a_axis = legs_along_y ? 1 : 0;
  box.c_axis = 1 - box.a_axis;
  across_ = Eigen::Vector2d::Zero();
  across_[box.c_axis] = 1.0;
  for (auto& sq : Squadrons(box, std::move(searchers))) {
    PlaceSlots(sq);
    const bool mine = std::any_of(sq.members.begin(), sq.members.end(),
                                  [&](const auto& a) { return a.id == self_; });
    if (mine) {
      const auto pts = ReferencePoints(sq.g);
      TimeReference(pts, PaceOf(*in.scenario, sq));
      ready_s_ = ReadyS(sq, pts[0]);
    }
    const types::Allocation swaths = Swaths(sq);
    plan_.assignments.insert(plan_.assignments.end(), swaths.assignments.begin(),
                             swaths.assignments.end());
  }
  if (reference_.empty()) reference_.push_back({});  // not a searcher: no formation of its own
  t0_s_ = centralised_ ? 1e18 : ready_s_;
}

// As many formations as the area's width fills: one while the searchers line abreast are no
// wider than two of its widths, else one per width's worth of them, each over a band of the
// area along the legs (twenty-one searchers line abreast over a 550 m wide area flew slots up to
// 840 m beyond its edge). Members go to the bands in the order of their
// starts along the legs.
std::vector<SquadronSearch::Squadron> SquadronSearch::Squadrons(
    const Passes& box, std::vector<mission::AgentSpec> searchers) const {
  const int n = static_cast<int>(searchers.size());
  const double width = box.hi[box.c_axis] - box.lo[box.c_axis];
  const int abreast = std::max(1, static_cast<int>(std::ceil(width / spacing_m_ - 1e-9)));
  const int count = std::max(1, n / abreast);
  std::vector<std::vector<mission::AgentSpec>> groups = Grouped(box, std::move(searchers), count);
  std::vector<Squadron> out;
  const double length = box.hi[box.a_axis] - box.lo[box.a_axis];
  for (int j = 0; j < count; ++j) {
    Squadron sq;
    sq.members = std::move(groups[static_cast<size_t>(j)]);
    const int size = static_cast<int>(sq.members.size());
    sq.g = box;
    sq.g.lo[box.a_axis] = box.lo[box.a_axis] + length * j / count;
    sq.g.hi[box.a_axis] = box.lo[box.a_axis] + length * (j + 1) / count;
    // As many passes as the width takes at S between slots, then the slots drawn in so that
    // they fill it exactly: no swath beyond the area's edges (8 searchers in passes 640 m wide
    // over 696 m flew 290 m outside on either side).
    sq.g.count = std::max(1, static_cast<int>(std::ceil(width / (size * spacing_m_) - 1e-9)));
    sq.g.slot_m = std::min(spacing_m_, width / (sq.g.count * size));
    sq.g.swath_m = size * sq.g.slot_m;  // the formation's swath
    sq.g.c_first = box.lo[box.c_axis] + 0.5 * sq.g.swath_m;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& a : sq.members) centre += a.start_W.head<2>();
    StartNearTheBases(Eigen::Vector2d(centre / static_cast<double>(size)), &sq.g);
    out.push_back(std::move(sq));
  }
  return out;
}

// The members of each band: bases spread along the legs go to the bands in that order; a row
// of bases across the legs is dealt out in turn along it, so each formation spreads from its
// share of the whole row (dealt in contiguous runs, each run had to spread across the width
// from its own end of the row, and crossed the next run's way to its band: 3.2 m).
std::vector<std::vector<mission::AgentSpec>> SquadronSearch::Grouped(
    const Passes& box, std::vector<mission::AgentSpec> searchers, int count) const {
  Eigen::Vector2d lo = searchers.front().start_W.head<2>(), hi = lo;
  for (const auto& a : searchers) {
    lo = lo.cwiseMin(a.start_W.head<2>());
    hi = hi.cwiseMax(a.start_W.head<2>());
  }
  const int a = box.a_axis, c = box.c_axis;
  const bool across = hi[c] - lo[c] > hi[a] - lo[a];
  const int key = across ? c : a;
  std::sort(searchers.begin(), searchers.end(), [&](const auto& x, const auto& y) {
    const double px = x.start_W[key], py = y.start_W[key];
    return px != py ? px < py : x.id < y.id;
  });
  const int n = static_cast<int>(searchers.size());
  std::vector<std::vector<mission::AgentSpec>> groups(static_cast<size_t>(count));
  size_t next = 0;
  for (int j = 0; j < count; ++j) {
    const int size = n / count + (j < n % count ? 1 : 0);
    for (int k = 0; k < size; ++k) {
      // Across: every count-th along the row; along: a contiguous run.
      const size_t i = across ? static_cast<size_t>(j + k * count) : next + static_cast<size_t>(k);
      groups[static_cast<size_t>(j)].push_back(searchers[i]);
    }
    next += static_cast<size_t>(size);
  }
  return groups;
}

// Slots in the order of the starts across the legs, so nobody crosses on the way.
void SquadronSearch::PlaceSlots(Squadron& sq) {
  const int c = sq.g.c_axis;
  std::sort(sq.members.begin(), sq.members.end(), [&](const auto& x, const auto& y) {
    const double px = x.start_W[c], py = y.start_W[c];
    return px != py ? px < py : x.id < y.id;
  });
  const int n = static_cast<int>(sq.members.size());
  for (int k = 0; k < n; ++k) {
    slot_offset_m_[sq.members[static_cast<size_t>(k)].id] = (k - 0.5 * (n - 1)) * sq.g.slot_m;
  }
}

// The reference path: legs S/2 inside the ends, alternating, joined across.
std::vector<Eigen::Vector2d> SquadronSearch::ReferencePoints(const Passes& g) const {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < g.count; ++i) {
    const int pass = g.c_reversed ? g.count - 1 - i : i;
    const double c = g.c_first + pass * g.swath_m;
    Eigen::Vector2d a, b;
    a[g.c_axis] = b[g.c_axis] = c;
    a[g.a_axis] = g.lo[g.a_axis] + 0.5 * spacing_m_;
    b[g.a_axis] = g.hi[g.a_axis] - 0.5 * spacing_m_;
    if ((i % 2 == 1) != g.a_reversed) std::swap(a, b);
    pts.push_back(a);
    pts.push_back(b);
  }
  return pts;
}

// The passes flown from whichever corner makes the way out to the first one and home from the
// last the shortest, from `bases_W`, the middle of the members' bases (a formation started at
// the far end of its area, 1.2 km from the bases, and came home into the wind from there).
void SquadronSearch::StartNearTheBases(const Eigen::Vector2d& bases_W, Passes* g) const {
  double best = 1e18;
  Passes pick = *g;
  for (const bool c_rev : {false, true}) {
    for (const bool a_rev : {false, true}) {
      g->c_reversed = c_rev;
      g->a_reversed = a_rev;
      const auto pts = ReferencePoints(*g);
      const double way = (pts.front() - bases_W).norm() + (pts.back() - bases_W).norm();
      if (way < best - 1e-6) {
        best = way;
        pick = *g;
      }
    }
  }
  *g = pick;
}

// What the formation's slowest member makes against the forecast mean wind at its highest
// member's layer: its top airspeed there, and that wind.
SquadronSearch::Pace SquadronSearch::PaceOf(const mission::Scenario& scenario,
                                            const Squadron& sq) const {
  Pace pace;
  double top_layer_m = 0.0;
  pace.top_airspeed_m_s = 1e9;
  for (const auto& a : sq.members) {
    top_layer_m = std::max(top_layer_m, LayerRank(scenario, a.id) * params_.layer_spacing_m);
    pace.top_airspeed_m_s =
        std::min(pace.top_airspeed_m_s, physics::MaxLevelAirspeed(mission::AirframeOf(a)));
  }
  const double height_m = search_height_m_ + top_layer_m;
  pace.top_airspeed_m_s = TopAirspeedIn(scenario.wind, pace.top_airspeed_m_s, height_m);
  pace.wind_W = physics::WindModel(scenario.wind, 0).MeanAt(height_m).head<2>();
  return pace;
}

// Its timing: the reference flown by a follower that is always on it, each leg at cruise or at
// kPaceFraction of the fastest ground speed the pace allows along it, whichever is less. (Timed
// at cruise into a headwind its members could not fly, the formation fell behind its slots,
// each by its own lag, and one cut the corner of a turn across another's way: 4.9 m, fuzz seed
// 827.)
void SquadronSearch::TimeReference(const std::vector<Eigen::Vector2d>& pts, const Pace& pace) {
  constexpr double kPaceFraction = 0.95;  // what is left to hold the slot in the gusts
  constexpr double kSlowestMS = 1.0;      // a leg that makes no way is flown at this, as planned
  PathFollower ref(params_.guidance);
  std::vector<Leg> legs;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2d d = pts[i] - pts[i - 1];
    const double fastest =
        d.norm() > 1e-9 ? FastestGroundSpeed(d.normalized(), pace.wind_W, pace.top_airspeed_m_s)
                        : params_.cruise_speed_m_s;
    const double speed = std::clamp(kPaceFraction * fastest, kSlowestMS, params_.cruise_speed_m_s);
    legs.push_back({Eigen::Vector3d(pts[i].x(), pts[i].y(), 0.0), speed, types::Mode::kSearch});
  }
  ref.Set(Eigen::Vector3d(pts[0].x(), pts[0].y(), 0.0), legs);
  const double dt = 0.05;
  double t = 0.0;
  Eigen::Vector3d p = ref.reference();
  reference_.push_back({0.0, p.head<2>(), Eigen::Vector2d::Zero()});
  while (!ref.Done() && t < 1e5) {
    const auto sp = ref.Step(p, dt, 0.0);
    p = sp.p_W;
    t += dt;
    reference_.push_back({t, sp.p_W.head<2>(), sp.v_W.head<2>()});
  }
}

// Start once every slot of its squadron can be reached: climb, then straight across, with a
// margin.
double SquadronSearch::ReadyS(const Squadron& sq, const Eigen::Vector2d& first_W) const {
  double ready = 0.0;
  for (const auto& a : sq.members) {
    const Eigen::Vector2d slot = first_W + slot_offset_m_.at(a.id) * across_;
    ready = std::max(ready, search_height_m_ / params_.climb_rate_m_s +
                                (slot - a.start_W.head<2>()).norm() / params_.cruise_speed_m_s);
  }
  return 1.1 * ready + 5.0;
}

// Edges through cell centres would give those cells two owners: nudge them.
void SquadronSearch::OffCellCentres(int axis, Eigen::Vector2d* v) const {
  const double u = ((*v)[axis] - grid_origin_W_[axis]) / cell_m_ - 0.5;
  if (std::abs(u - std::round(u)) < 1e-9) (*v)[axis] += 1e-6;
}

// Ownership: each slot's swath along every pass over its squadron's band (the coverage
// bookkeeping and what a re-allocation hands out if a member is lost).
types::Allocation SquadronSearch::Swaths(const Squadron& sq) const {
  const Passes& g = sq.g;
  types::Allocation plan;
  const double S = g.slot_m;
  double lowest = 1e18;
  for (const auto& a : sq.members) lowest = std::min(lowest, slot_offset_m_.at(a.id));
  for (const auto& a : sq.members) {
    types::AreaAssignment as;
    as.agent_id = a.id;
    as.pattern = types::SearchPattern::kParallelTrack;
    for (int i = 0; i < g.count; ++i) {
      const double c = g.c_first + i * g.swath_m + slot_offset_m_.at(a.id);
      Eigen::Vector2d rlo, rhi;
      rlo[g.a_axis] = g.lo[g.a_axis];
      rhi[g.a_axis] = g.hi[g.a_axis];
      // The outer slots reach the area's edge, so nothing is left between slot and edge.
      rlo[g.c_axis] = std::max(g.lo[g.c_axis], c - 0.5 * S);
      rhi[g.c_axis] = std::min(g.hi[g.c_axis], c + 0.5 * S);
      if (i == 0 && slot_offset_m_.at(a.id) <= lowest) rlo[g.c_axis] = g.lo[g.c_axis];
      if (rhi[g.c_axis] - rlo[g.c_axis] <= 1e-6) continue;
      for (Eigen::Vector2d* v : {&rlo, &rhi}) {
        OffCellCentres(g.c_axis, v);
        OffCellCentres(g.a_axis, v);
      }
      as.regions.push_back({planning::Rectangle(rlo, rhi)});
    }
    if (!as.regions.empty()) plan.assignments.push_back(as);
  }
  return plan;
}

types::Allocation SquadronSearch::Initial() const {
  return centralised_ ? types::Allocation{} : plan_;  // centralised: nothing until the leader's
}

Departure SquadronSearch::Depart() const {
  if (centralised_ && !plan_received_) return {Departure::Kind::kWait, {}};
  if (!slot_offset_m_.count(self_)) return {};
  return {Departure::Kind::kToSlot, Reference(t0_s_, nullptr) + slot_offset_m() * across_};
}

std::optional<types::Allocation> SquadronSearch::PlanToIssue() const {
  if (!centralised_ || plan_received_) return std::nullopt;
  return plan_;
}

void SquadronSearch::Adopted(const types::Allocation& a) {
  if (centralised_ && !plan_received_ && a.issuer_id != types::kNoAgent) {
    plan_received_ = true;
    t0_s_ = a.mission_time_s + ready_s_;
  }
}

double SquadronSearch::slot_offset_m() const {
  const auto it = slot_offset_m_.find(self_);
  return it == slot_offset_m_.end() ? 0.0 : it->second;
}

Eigen::Vector2d SquadronSearch::Reference(double t, Eigen::Vector2d* v_W) const {
  const auto& r = reference_;
  const double tau = std::clamp(t - t0_s_, 0.0, r.back().t);
  const double dt = r.size() > 1 ? r[1].t - r[0].t : 1.0;
  const size_t i = std::min(r.size() - 1, static_cast<size_t>(tau / dt));
  const size_t j = std::min(r.size() - 1, i + 1);
  const double f = j == i ? 0.0 : (tau - r[i].t) / (r[j].t - r[i].t);
  if (v_W) *v_W = r[i].v + f * (r[j].v - r[i].v);
  return r[i].p + f * (r[j].p - r[i].p);
}

FormationStep SquadronSearch::Fly(double t,
                                  double dt,
                                  const Eigen::Vector3d& vehicle_p_W,
                                  const SlotLevel& level) {
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  const Eigen::Vector2d p = Reference(t, &vel) + slot_offset_m() * across_;
  // The setpoint is brought to the slot at bounded rates: a member that reached its start
  // after the formation set off chased a slot hundreds of metres ahead with the raw setpoint,
  // at 27 m/s, and dove 100 m when the level over a peak on the way fell away.
  if (!join_W_) join_W_ = vehicle_p_W;
  const Eigen::Vector3d before = *join_W_;
  JoinLimits limits;
  limits.speed_m_s = 1.5 * std::max(params_.cruise_speed_m_s, vel.norm());
  limits.descent_m_s = params_.descent_rate_m_s;
  join_W_ = StepTowards(before, p, level(p), vehicle_p_W, dt, limits);
  FormationStep step;
  step.p_W = *join_W_;
  step.v_W =
      dt > 0.0 ? Eigen::Vector3d((*join_W_ - before) / dt) : Eigen::Vector3d(vel.x(), vel.y(), 0.0);
  step.over = t - t0_s_ > sweep_s();
  return step;
}

}  // namespace swarm::brain
