// The agent's brain.
#include "swarm/brain/brain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "swarm/physics/airframe.hpp"
#include "swarm/planning/cell_sweep.hpp"
#include "swarm/planning/partition.hpp"
#include "swarm/planning/patterns.hpp"
#include "swarm/planning/rescue.hpp"
#include "swarm/planning/turns.hpp"

namespace swarm::brain {
namespace {

using types::AgentId;
using types::Mode;

std::vector<AgentId> AllIds(const mission::Scenario& s) {
  std::vector<AgentId> ids;
  for (const auto& a : s.agents) ids.push_back(a.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

const mission::AgentSpec& SpecOf(const mission::Scenario& s, AgentId id) {
  const auto* spec = s.FindAgent(id);
  if (spec == nullptr)
    throw std::invalid_argument("agent " + std::to_string(id) + " not in the scenario");
  return *spec;
}

// How a searcher sweeps cells at the search height: tracks one spacing apart under a footprint
// of the camera's width, joined by turns at cruise speed within the guidance's lateral
// acceleration, each flown on past its track's end (TurnParams), which the cost of a turn counts.
planning::TurnParams SweepTurns(const BrainParams& params) {
  planning::TurnParams turns;
  turns.radius_m =
      params.cruise_speed_m_s * params.cruise_speed_m_s / params.guidance.turn_accel_m_s2;
  turns.overrun_m = params.turn_overrun_m;
  return turns;
}

planning::CellSweepParams CellSweep(const mission::Scenario& s, const BrainParams& params) {
  const planning::TurnParams turns = SweepTurns(params);
  planning::CellSweepParams sweep;
  sweep.cell_m = s.coverage_cell_m;
  sweep.sweep_width_m = params.camera.SweepWidth(s.search_height_m);
  sweep.spacing_m = (1.0 - params.sweep_overlap) * sweep.sweep_width_m;
  sweep.merge_gap_m = sweep.spacing_m;
  sweep.turn_cost_m = M_PI * turns.radius_m + 2.0 * turns.overrun_m;
  return sweep;
}

// The cells a searcher's share of another's must hold at least (ReallocationParams); never in a
// squadron, whose members fly their passes as one.
int RebalanceMinCells(const mission::Scenario& s, const BrainParams& params) {
  if (params.rebalance_min_share_m2 <= 0.0 ||
      s.strategy == mission::Strategy::kSquadronCentralised ||
      s.strategy == mission::Strategy::kSquadronDecentralised) {
    return 0;
  }
  return std::max(1, static_cast<int>(std::lround(params.rebalance_min_share_m2 /
                                                  (s.coverage_cell_m * s.coverage_cell_m))));
}

}  // namespace

double SearchLowerBoundS(const mission::Scenario& s, const BrainParams& params) {
  int n = 0;
  double transit = 0.0;
  std::vector<Eigen::Vector2d> starts;
  const auto [lo, hi] = s.AreaBounds();
  for (const auto& a : s.agents) {
    if (a.role != types::Role::kSearch) continue;
    ++n;
    const Eigen::Vector2d p = a.start_W.head<2>();
    starts.push_back(p);
    transit = std::max(transit, (p.cwiseMax(lo).cwiseMin(hi) - p).norm());
  }
  const double v = params.cruise_speed_m_s;
  const double w = params.camera.SweepWidth(s.search_height_m);
  const double climb = s.search_height_m / params.climb_rate_m_s;
  const double sweep = s.AreaSize() / (std::max(1, n) * w * v) + transit / v + climb;
  // The farthest place from every start must be reached, to within a footprint's half-diagonal.
  const double reach = FarthestFromStarts(s, starts) - 0.5 * std::sqrt(2.0) * w;
  return std::max(sweep, std::max(0.0, reach) / v + climb);
}

double FarthestFromStarts(const mission::Scenario& s, const std::vector<Eigen::Vector2d>& starts) {
  if (starts.empty()) return 0.0;
  // Places of the area sampled every 10 m, vertices included: the sampled farthest is a lower
  // bound on the true one.
  std::vector<Eigen::Vector2d> places(s.area_W.begin(), s.area_W.end());
  const auto [lo, hi] = s.AreaBounds();
  const double step = std::max(10.0, std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 400.0);
  for (double x = lo.x(); x <= hi.x(); x += step) {
    for (double y = lo.y(); y <= hi.y(); y += step) {
      if (planning::Contains(s.area_W, {x, y})) places.emplace_back(x, y);
    }
  }
  double far = 0.0;
  for (const auto& p : places) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& q : starts) nearest = std::min(nearest, (p - q).norm());
    far = std::max(far, nearest);
  }
  return far;
}

Brain::Brain(const mission::Scenario& scenario,
             AgentId self,
             std::uint32_t incarnation,
             const BrainParams& params,
             std::uint64_t seed)
    : scenario_(scenario),
      self_(self),
      spec_(SpecOf(scenario, self)),
      incarnation_(incarnation),
      params_(FittedBrainParams(params, scenario.TrafficScale(), mission::AirframeOf(spec_))),
      time_scale_(scenario.time_scale > 0.0 ? scenario.time_scale : 1.0),
      routes_(scenario, self, params_.Routes()),
      terrain_(scenario.terrain),
      area_(scenario.area_W),
      grid_(scenario.area_W, scenario.coverage_cell_m, planning::kSweptPod, params_.min_sightings),
      sweep_bound_(grid_, terrain_, SweepBoundParams{params_.camera}),
      peers_(params_.membership, params_.low_battery_soc),
      election_(self, AllIds(scenario), params_.election, seed),
      follower_(params_.guidance),
      events_(self),
      publisher_(self, params_.coverage_period_s),
      desk_(self, incarnation, params_.Detection(), terrain_),
      dispatcher_({params_.association_m, params_.collection_radius_m,
                   params_.search_exhausted_after_s, scenario.battery_swap_s > 0.0}),
      reallocator_({params_.orphan_persistence_s, params_.startup_grace_s,
                    params_.leaderless_takeover_s, RebalanceMinCells(scenario, params_),
                    CellSweep(scenario, params_)}),
      energy_(params_.energy,
              scenario.wind,
              mission::AirframeOf(spec_),
              params_.cruise_speed_m_s,
              params_.climb_rate_m_s,
              params_.descent_rate_m_s),
      book_(self) {
  for (const auto& a : scenario_.agents) ranks_[a.id] = LayerRank(scenario_, a.id);
  StrategyInputs in;
  in.scenario = &scenario_;
  in.self = self_;
  in.grid = &grid_;
  in.spacing_m =
      (1.0 - params_.sweep_overlap) * params_.camera.SweepWidth(scenario_.search_height_m);
  in.params = &params_;
  strategy_ = MakeSearchStrategy(in);
  allocation_ = strategy_->Initial();
  owner_ = coordination::OwnerMap(allocation_, grid_);
  // The first election timeout already ranks: full battery and health, nearness to the
  // centre of the searchers' starts.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  int searchers = 0;
  for (const auto& a : scenario_.agents) {
    if (a.role != types::Role::kSearch) continue;
    centre += a.start_W.head<2>();
    ++searchers;
  }
  if (searchers > 0) centre /= searchers;
  const auto [lo, hi] = planning::Bounds(area_);
  election_.SetScore(coordination::PerformanceScore(
      1.0, 1.0, (spec_.start_W.head<2>() - centre).norm(), 0.5 * (hi - lo).norm()));
  election_.Start(0.0);
  follower_.Set(spec_.start_W, {});
}

void Brain::Emit(
    Outbox* out, double t, types::Severity sev, const std::string& code, const std::string& text) {
  events_.Emit(out, t, sev, code, text);
}

// --- Hearing ---------------------------------------------------------------------------------

void Brain::OnState(const types::AgentState& s, double t, Outbox* out) {
  if (s.agent_id == self_ || scenario_.FindAgent(s.agent_id) == nullptr) return;
  std::vector<coordination::MemberEvent> events;
  if (peers_.Hear(s, ProtocolTime(t), &events)) {
    // What it claimed before this state put its camera within reach is taken now.
    const auto taken = sweep_bound_.Witness(s.agent_id, s.p_W, s.mission_time_s);
    if (!taken.empty()) grid_.Merge(taken);
    election_.OnFollowerState(s.agent_id, s.term, s.leader_id, ProtocolTime(t));
  }
  HandleMemberEvents(events, t, out);
}

void Brain::OnPeerLost(AgentId id, double t, Outbox* out) {
  std::vector<coordination::MemberEvent> events;
  peers_.TransportLost(id, ProtocolTime(t), &events);
  HandleMemberEvents(events, t, out);
}

void Brain::HandleMemberEvents(const std::vector<coordination::MemberEvent>& events,
                               double t,
                               Outbox* out) {
  for (const auto& e : events) {
    if (e.kind == coordination::MemberEvent::Kind::kFailed) {
      election_.OnAnnouncedFailure(e.id, ProtocolTime(t), &out->election);
    }
    // One that (re)joins learns the map from the leader's next sample, a snapshot of all the
    // leader merged; the others' come each republish period. When every searcher answered each
    // join, a swarm that lost and regained many members at once (a stalled host) sent N
    // snapshots of the whole grid to N readers for each of them.
    if ((e.kind == coordination::MemberEvent::Kind::kJoined ||
         e.kind == coordination::MemberEvent::Kind::kRejoined ||
         e.kind == coordination::MemberEvent::Kind::kRestarted) &&
        election_.leader() == self_) {
      publisher_.SnapshotDue();
    }
    if (e.kind == coordination::MemberEvent::Kind::kLost ||
        e.kind == coordination::MemberEvent::Kind::kFailed) {
      Emit(out, t, types::Severity::kWarning,
           "member_" + std::string(coordination::ToString(e.kind)),
           "agent " + std::to_string(e.id) + " " + coordination::ToString(e.kind));
    }
  }
}

void Brain::OnElection(const types::ElectionMessage& m, double t, Outbox* out) {
  election_.OnMessage(m, ProtocolTime(t), &out->election);
}

void Brain::OnAllocation(const types::Allocation& a, double t, Outbox* out) {
  // An allocation of an older term from someone other than the leader this agent follows comes
  // from a deposed leader (one cut off, muted or frozen while the others elected anew): it is
  // history, whatever this agent last adopted.
  if (a.term < election_.term() && election_.leader() != types::kNoAgent &&
      a.issuer_id != election_.leader()) {
    return;
  }
  if (coordination::Newer(a, allocation_)) Adopt(a, t, out);
}

void Brain::OnCoverage(const types::CoverageState& c, double) {
  if (c.cols != static_cast<std::uint32_t>(grid_.cols()) ||
      c.rows != static_cast<std::uint32_t>(grid_.rows())) {
    return;
  }
  // What others swept is merged, not repeated: each agent publishes windows of its own sweeps,
  // and everything it knows in a snapshot every republish period. Only cells some peer's camera
  // could have seen count: one forged sample must not end the search.
  types::CoverageState bounded = c;
  const bool vouched = c.agent_id == election_.leader() || SoleOtherSearcher(c.agent_id);
  implausible_cells_ += sweep_bound_.Bound(&bounded, grid_.bits(), vouched).dropped;
  grid_.MergeWindow(bounded.first_byte, bounded.swept_bits);
}

void Brain::OnDetection(const types::Detection& d, double) { desk_.OnDetection(d); }

void Brain::OnDetectionAck(const types::DetectionAck& a, double) { desk_.OnAck(a); }

void Brain::OnRescue(const types::RescueTask& r, double t, Outbox* out) {
  if (!book_.Hear(r)) return;
  if (StoodDown(operator_) && r.rescuer_id == self_ &&
      r.status == types::RescueStatus::kDispatched) {
    PublishTask(r, types::RescueStatus::kAborted, t, out);  // stood down: it flies no tasks
    return;
  }
  // A task of ours given to another rescuer: drop it (go home if it was the one being flown).
  if (book_.flying_id() == r.task_id && r.rescuer_id != self_) {
    book_.Drop();
    if (OnAPath(flight_) || flight_ == FlightState::kDeliver) {
      GoHome(follower_.reference(), t, out, "task " + std::to_string(r.task_id) + " reassigned");
    }
  }
}

// --- Allocation ------------------------------------------------------------------------------

const types::AreaAssignment* Brain::MyAssignment() const {
  for (const auto& a : allocation_.assignments) {
    if (a.agent_id == self_) return &a;
  }
  return nullptr;
}

std::vector<int> Brain::MyUncoveredCells() const {
  std::vector<int> out;
  for (int c : grid_.UncoveredCells()) {
    if (owner_[static_cast<size_t>(c)] == self_) out.push_back(c);
  }
  return out;
}

void Brain::Adopt(const types::Allocation& a, double t, Outbox* out) {
  strategy_->Adopted(a);
  allocation_ = a;
  owner_ = coordination::OwnerMap(allocation_, grid_);
  const auto* mine = MyAssignment();
  const std::vector<types::Region> regions = mine ? mine->regions : std::vector<types::Region>{};
  Emit(out, t, types::Severity::kInfo, "allocation",
       "adopted allocation v" + std::to_string(a.version) + " term " + std::to_string(a.term) +
           " from agent " + std::to_string(a.issuer_id) + ": " + std::to_string(regions.size()) +
           " region(s) here");
  // Landed, nothing is planned; ready on a fresh pack, WhenReady plans its next check.
  if (spec_.role != types::Role::kSearch || going_home_ || flight_ == FlightState::kEmergency ||
      flight_ == FlightState::kLand || flight_ == FlightState::kLanded ||
      flight_ == FlightState::kReady) {
    next_ready_check_s_ = 0.0;
    return;
  }
  if (flight_ == FlightState::kGround) return;  // planned at take-off
  // In formation (or on the way to it), new shares are swept once the formation's sweep ends.
  if (flight_ == FlightState::kFormation || flight_ == FlightState::kToFormation) return;
  // Keep flying what is still ours; append what is new; replan if something was taken away.
  bool removed = false;
  for (const auto& r : planned_) {
    if (std::find(regions.begin(), regions.end(), r) == regions.end()) removed = true;
  }
  const Eigen::Vector3d from = follower_.reference();
  if (removed) {
    planned_.clear();
    rescans_ = 0;
    if (PlanRegions(regions, from, false)) {
      Go(FlightEvent::kPlanSearch);
    } else {
      Go(FlightEvent::kSearchEnded);
    }
    return;
  }
  std::vector<types::Region> fresh;
  for (const auto& r : regions) {
    if (std::find(planned_.begin(), planned_.end(), r) == planned_.end()) fresh.push_back(r);
  }
  if (fresh.empty()) return;
  const bool flying = flight_ == FlightState::kSearchPath && !follower_.Done();
  if (PlanRegions(fresh, flying ? follower_.End() : from, flying)) {
    Go(FlightEvent::kPlanSearch);
  }
}

// A sweep of the cells: transit to the first track, then tracks only where the cells lie, at
// the search height above the highest ground near each (slopes taken early, so the footprint
// and the spacing stay what they were planned for).
std::vector<Leg> Brain::SweepCellLegs(const std::vector<int>& cells, const Eigen::Vector3d& from) {
  if (cells.empty()) return {};
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(cells.size());
  for (int c : cells) centres.push_back(grid_.CellCenter(c));
  const planning::Path tracks =
      planning::SweepCells(centres, CellSweep(scenario_, params_), from.head<2>());
  return routes_.Track(planning::JoinTracks(tracks, SweepTurns(params_)), from, flown_);
}

// --- Hybrid search ---------------------------------------------------------------------------

// --- Squadron search -------------------------------------------------------------------------

Command Brain::FlyFormation(const VehicleView& v, double t, double dt, Outbox* out) {
  // The level clears the terrain on the way to the slot, not only under it.
  const auto level = [&](const Eigen::Vector2d& slot) {
    return routes_.SlotLevel(v.p_W.head<2>(), slot);
  };
  const FormationStep step = strategy_->Fly(t, dt, v.p_W, level);
  Command cmd;
  cmd.setpoint.p_W = step.p_W;
  cmd.setpoint.v_W = step.v_W;
  if (step.over) {
    // The formation's sweep is over: what is left of this agent's area (missed cells, shares
    // of a lost member's swaths) is swept alone.
    follower_.Set(v.p_W, {});
    planned_.clear();
    const auto* mine = MyAssignment();
    const bool planned = mine && PlanRegions(mine->regions, v.p_W, false);
    Go(FlightEvent::kPlanSearch);
    if (!planned) OnPathDone(v, t, out);
  }
  return cmd;
}

// Plans the strategy's own tracks of `regions`, then one sweep of the uncovered cells of the
// others, nearest first.
bool Brain::PlanRegions(const std::vector<types::Region>& regions,
                        const Eigen::Vector3d& from,
                        bool append) {
  std::vector<Leg> legs;
  std::vector<int> cells;
  Eigen::Vector3d at = from;
  for (const auto& r : regions) {
    if (r.vertices_W.size() < 3) continue;
    planned_.push_back(r);
    if (const planning::Path own = strategy_->OwnTrack(r); !own.empty()) {
      // Its corners flown at speed too; what the arcs leave of the corners is swept after.
      const auto more =
          routes_.Track(planning::FilletCorners(own, SweepTurns(params_)), at, flown_);
      legs.insert(legs.end(), more.begin(), more.end());
      if (!more.empty()) at = more.back().to_W;
      continue;
    }
    const auto in = grid_.UncoveredCellsIn(r.vertices_W);
    cells.insert(cells.end(), in.begin(), in.end());
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  const auto swept = SweepCellLegs(cells, at);
  legs.insert(legs.end(), swept.begin(), swept.end());
  if (legs.empty()) return false;
  if (append) {
    follower_.Append(legs);
  } else {
    follower_.Set(from, legs);
  }
  return true;
}

bool Brain::PlanSearch(const Eigen::Vector3d& from, double, Outbox*) {
  const auto* mine = MyAssignment();
  if (mine == nullptr) return false;
  planned_.clear();
  if (!PlanRegions(mine->regions, from, false)) return false;
  Go(FlightEvent::kPlanSearch);
  return true;
}

// --- Rescue ----------------------------------------------------------------------------------

void Brain::PublishTask(types::RescueTask task, types::RescueStatus status, double t, Outbox* out) {
  out->rescue.push_back(book_.Say(std::move(task), status, t));
}

double Brain::SocForTask(const types::RescueTask& task,
                         const Eigen::Vector3d& from,
                         double soc_now) const {
  std::vector<Leg> legs = routes_.Rescue(task, from, flown_);
  const auto home = routes_.Home(legs.back().to_W);
  legs.insert(legs.end(), home.begin(), home.end());
  std::vector<Eigen::Vector3d> points = {from};
  for (const Leg& l : legs) points.push_back(l.to_W);
  const double ground = terrain_.Height(spec_.start_W.head<2>());
  return energy_.SocFor(energy_.FlightTimeS(points, ground) + params_.delivery_time_s, soc_now);
}

void Brain::PlanRescue(const types::RescueTask& task,
                       const Eigen::Vector3d& from,
                       double t,
                       Outbox* out) {
  follower_.Set(from, routes_.Rescue(task, from, flown_));
  Go(FlightEvent::kPlanRescue);
  book_.Fly(task.task_id);
  PublishTask(task, types::RescueStatus::kEnRoute, t, out);
  Emit(out, t, types::Severity::kInfo, "rescue_en_route",
       "agent " + std::to_string(self_) + " flies task " + std::to_string(task.task_id));
}

double Brain::SocToFly(const Eigen::Vector3d& from,
                       const std::vector<Leg>& legs,
                       double soc_now) const {
  std::vector<Eigen::Vector3d> points = {from};
  for (const Leg& l : legs) points.push_back(l.to_W);
  return energy_.SocFor(energy_.FlightTimeS(points, terrain_.Height(spec_.start_W.head<2>())),
                        soc_now);
}

void Brain::GoHome(const Eigen::Vector3d& from, double t, Outbox* out, const std::string& why) {
  going_home_ = true;
  follower_.Set(from, routes_.Home(from));
  Go(FlightEvent::kPlanHome);
  publisher_.Hurry();  // what it swept goes out now
  Emit(out, t, types::Severity::kInfo, "return_to_base",
       "agent " + std::to_string(self_) + " returns to base: " + why);
}

// --- Operator commands -----------------------------------------------------------------------

CommandSituation Brain::Situation(const VehicleView& v) const {
  CommandSituation s;
  s.flight = flight_;
  s.op = operator_;
  s.role = spec_.role;
  s.landed = v.landed;
  s.going_home = going_home_;
  s.landing_path = follower_.mode() == Mode::kLanding;
  s.area = &area_;
  return s;
}

CommandReply Brain::OnCommand(const types::MissionCommand& c,
                              const VehicleView& v,
                              double t,
                              Outbox* out) {
  const CommandDecision d = DecideCommand(c, Situation(v));
  const std::string me = "agent " + std::to_string(self_);
  switch (d.action) {
    case CommandAction::kNone:
      break;
    case CommandAction::kHold:
      Apply(OperatorEvent::kPause);
      follower_.Stop();
      Emit(out, t, types::Severity::kWarning, "hold", me + " on hold by the operator");
      break;
    case CommandAction::kResume:
      Apply(OperatorEvent::kResume);
      Emit(out, t, types::Severity::kInfo, "resume", me + " resumes");
      break;
    case CommandAction::kHome:
      if (d.abort) Apply(OperatorEvent::kAbort);
      StandDown(t, out);
      if (d.fly) {
        GoHome(follower_.reference(), t, out,
               d.abort ? "mission aborted by the operator" : "operator command");
      } else if (d.on_ground) {
        going_home_ = true;
      }
      break;
    case CommandAction::kLand:
      StandDown(t, out);
      going_home_ = true;
      if (d.fly) LandHere(t, out);
      break;
    case CommandAction::kRetask:
      return Retask(c.region, d.centroid_W, v, t, out);
  }
  return d.reply;
}

// Standing down: the current rescue task goes back to the leader's pool.
void Brain::StandDown(double t, Outbox* out) {
  Apply(OperatorEvent::kStandDown);
  if (const auto* task = book_.Flying()) PublishTask(*task, types::RescueStatus::kAborted, t, out);
  book_.Drop();
}

// Down to 3 m above the ground where it is, then the touchdown (as at the base).
void Brain::LandHere(double t, Outbox* out) {
  const Eigen::Vector3d at = follower_.reference();
  follower_.Set(at, {{Eigen::Vector3d(at.x(), at.y(), terrain_.Height(at.head<2>()) + 3.0),
                      params_.descent_rate_m_s, Mode::kLanding}});
  Go(FlightEvent::kPlanHome);
  publisher_.Hurry();
  Emit(out, t, types::Severity::kWarning, "land",
       "agent " + std::to_string(self_) + " lands where it is (operator command)");
}

// The region's uncovered part swept first, then the agent's own cells.
CommandReply Brain::Retask(const types::Region& region,
                           const Eigen::Vector2d& centroid,
                           const VehicleView& v,
                           double t,
                           Outbox* out) {
  planned_.clear();
  const Eigen::Vector3d from = !v.landed ? follower_.reference() : v.p_W;
  if (!PlanRegions({region}, from, false)) return {false, "the region is already covered"};
  if (const auto* mine = MyAssignment()) planned_ = mine->regions;
  Apply(OperatorEvent::kRetask);
  going_home_ = false;
  rescans_ = 0;
  Go(FlightEvent::kPlanSearch);
  Emit(out, t, types::Severity::kInfo, "retask",
       "agent " + std::to_string(self_) + " re-tasked to a region around (" +
           std::to_string(std::lround(centroid.x())) + ", " +
           std::to_string(std::lround(centroid.y())) + ") m");
  return {true, ""};
}

// --- Flight ----------------------------------------------------------------------------------

void Brain::Apply(OperatorEvent event) {
  // Commands the table refuses are answered before they get here.
  if (const auto next = NextOperatorState(operator_, event)) operator_ = *next;
}

void Brain::Go(FlightEvent event) {
  const auto next = NextFlightState(flight_, event);
  if (!next) {
    // A transition the table does not hold is a bug in the brain, not a state of the world.
    std::fprintf(stderr, "swarm::brain: agent %u: no flight transition from %s on %s\n",
                 static_cast<unsigned>(self_), ToString(flight_), ToString(event));
    std::abort();
  }
  flight_ = *next;
}

void Brain::Fail(const std::string& why, double t, Outbox* out) {
  if (flight_ == FlightState::kEmergency) return;
  Go(FlightEvent::kEmergency);
  election_.Leave();
  const Eigen::Vector3d at = follower_.reference();
  follower_.Set(at, {{Eigen::Vector3d(at.x(), at.y(), terrain_.Height(at.head<2>()) - 2.0),
                      params_.descent_rate_m_s, Mode::kFailed}});
  Emit(out, t, types::Severity::kAlarm, "emergency_landing",
       "agent " + std::to_string(self_) + ": " + why + "; landing where it is");
}

// Its sweeps flown: the cells still uncovered swept again (up to max_rescans), then home if
// the search is over, else a loiter for more.
void Brain::SearchPathDone(double t, Outbox* out) {
  const auto missed = MyUncoveredCells();
  if (!missed.empty() && rescans_ < params_.max_rescans) {
    ++rescans_;
    planned_.clear();
    const std::vector<Leg> legs = SweepCellLegs(missed, follower_.reference());
    if (const auto* mine = MyAssignment()) planned_ = mine->regions;
    if (!legs.empty()) {
      follower_.Set(follower_.reference(), legs);
      return;
    }
  }
  if (search_complete_) {
    GoHome(follower_.reference(), t, out, "search complete");
  } else {
    Go(FlightEvent::kSearchEnded);
  }
}

// Over the collection: the task's arrival said, the delivery begins.
void Brain::RescuePathDone(double t, Outbox* out) {
  const auto* task = book_.Flying();
  if (!task) {
    GoHome(follower_.reference(), t, out, "no task");
    return;
  }
  const std::uint32_t id = task->task_id;
  PublishTask(*task, types::RescueStatus::kArrived, t, out);
  Emit(out, t, types::Severity::kInfo, "rescue_arrived",
       "agent " + std::to_string(self_) + " over collection " + std::to_string(id));
  Go(FlightEvent::kOverCollection);
  deliver_until_ = t + params_.delivery_time_s;
}

void Brain::OnPathDone(const VehicleView& v, double t, Outbox* out) {
  switch (flight_) {
    case FlightState::kSearchPath:
      SearchPathDone(t, out);
      return;
    case FlightState::kToFormation:
      Go(FlightEvent::kAtSlot);
      strategy_->AtFormationStart();
      return;
    case FlightState::kRescuePath:
      RescuePathDone(t, out);
      return;
    case FlightState::kHomePath: {
      const double ground = terrain_.Height(v.p_W.head<2>());
      follower_.Set(follower_.reference(), {{Eigen::Vector3d(v.p_W.x(), v.p_W.y(), ground - 2.0),
                                             params_.touchdown_speed_m_s, Mode::kLanding}});
      Go(FlightEvent::kHomeFlown);
      return;
    }
    case FlightState::kGround:
    case FlightState::kFormation:
    case FlightState::kLoiter:
    case FlightState::kDeliver:
    case FlightState::kLand:
    case FlightState::kLanded:
    case FlightState::kReady:
    case FlightState::kEmergency:
      return;  // no plan ends here
  }
}

Command Brain::Control(const VehicleView& v, double t, double dt, Outbox* out) {
  // The plan is flown, followed and re-planned from where the agent would be without the
  // climb and the step aside: they are layers on top (else the path follower waits for a
  // vehicle that is off its reference, and a path's end is never reached while giving way).
  VehicleView planned = v;
  planned.p_W.z() -= climb_m_;
  planned.p_W.head<2>() -= aside_W_;
  Command cmd = ControlPlanned(planned, t, dt, out);
  // Give way to traffic only while flying a plan, holding or delivering (not landing, not in
  // an emergency, not frozen by the operator); a climb or step aside under way is flown out
  // smoothly.
  const bool steer =
      !v.landed && !cmd.motors_off && !Held(operator_) &&
      (OnAPath(flight_) || flight_ == FlightState::kLoiter || flight_ == FlightState::kDeliver);
  const GiveWay give = steer ? DecideGiveWay(v, planned, cmd, t) : GiveWay{};
  // A plan going down under traffic that the most the climb may give no longer tops is held
  // where it is until the traffic is clear: a rescuer coming straight down onto a collection
  // sank through the level of a searcher hovering 4.5 m beside it, its climb at the limit.
  const bool topped_out = steer && give.climb_m >= params_.deconfliction.max_climb_m - 1e-9;
  // And a climb or descent into the level of lower-ranked traffic about to pass waits for it.
  if (give.wait && !descent_held_) {
    Emit(out, t, types::Severity::kInfo, "give_way",
         "agent " + std::to_string(self_) + " waits for traffic crossing its way");
  }
  descent_held_ = give.wait || (topped_out && (descent_held_ || cmd.setpoint.v_W.z() < -1e-6));
  const double climbed = climb_m_;
  const bool aside = aside_W_.norm() > 0.0;
  FlyGiveWay(give, steer, v, dt, &cmd);
  // What the state says of the way on: the plan's, held or not; else where the setpoint goes.
  onward_W_ = v.landed || cmd.motors_off             ? Eigen::Vector3d::Zero()
              : OnAPath(flight_) && !Held(operator_) ? follower_.Onward()
                                                     : cmd.setpoint.v_W;
  if (climbed == 0.0 && climb_m_ > 0.0) {
    Emit(out, t, types::Severity::kInfo, "give_way",
         "agent " + std::to_string(self_) + " climbs clear of traffic below it");
  }
  if (!aside && aside_W_.norm() > 0.0) {
    Emit(out, t, types::Severity::kInfo, "give_way",
         "agent " + std::to_string(self_) + " stands aside for traffic coming through its level");
  }
  return cmd;
}

Brain::GiveWay Brain::DecideGiveWay(const VehicleView& v,
                                    const VehicleView& planned,
                                    const Command& cmd,
                                    double t) const {
  const std::vector<Traffic> traffic = HeardTraffic(t);
  const int rank = ranks_.at(self_);
  const auto& params = params_.deconfliction;
  GiveWay give;
  // Looked at from where the agent is across (stood aside or not), at the plan's level.
  const Eigen::Vector3d aside(aside_W_.x(), aside_W_.y(), 0.0);
  const Eigen::Vector3d at = cmd.setpoint.p_W + aside;
  // From where the plan is and from where the vehicle is: lagging behind its setpoint, a
  // rescuer giving way over one climbing under its way let go of the climb once the setpoint
  // was past, itself still over the other, and came down onto it (fuzz seed 978: 3.8 m).
  // A climb the traffic above leaves no room for waits short of the conflict instead: one
  // giving way under another coming down through its level flew on at its level, its climb
  // capped, into the other's descent (fuzz seed 2273: 3.8 m).
  const Eigen::Vector3d flown_v(v.v_W.x(), v.v_W.y(), cmd.setpoint.v_W.z());
  bool blocked = false;
  give.climb_m = ClimbToClear({Motion{at, cmd.setpoint.v_W}, Motion{planned.p_W + aside, flown_v}},
                              rank, traffic, params, climb_m_, &blocked);
  // Off the plan's column for one coming through its level that no climb tops, the plan held
  // until it is there.
  give.aside_W = StandAside(cmd.setpoint.p_W, follower_.Onward(), rank, traffic, params, climb_m_);
  const bool stepping = give.aside_W.norm() > 0.0 && (give.aside_W - aside_W_).norm() > 0.5;
  give.wait = OnAPath(flight_) && (blocked || stepping ||
                                   HoldForTraffic(at, follower_.Onward(), rank, traffic, params,
                                                  climb_m_, v.v_W.head<2>().norm() < 1.0));
  return give;
}

void Brain::FlyGiveWay(
    const GiveWay& give, bool steer, const VehicleView& v, double dt, Command* cmd) {
  // Down again at what the descent rate leaves of the plan's own descent (the two together
  // came down at twice the rate over the base, too fast to brake on a spent battery: a
  // touchdown crash); within 10 m of the ground (an operator's landing, an emergency) at a
  // rate the landing's own touchdown speed can bear on top of it.
  const double agl = v.p_W.z() - terrain_.Height(v.p_W.head<2>());
  const double planned_down = std::max(0.0, -cmd->setpoint.v_W.z());
  const double down = steer || agl > 10.0 ? std::max(0.5 * params_.touchdown_speed_m_s,
                                                     params_.descent_rate_m_s - planned_down)
                                          : 0.5 * params_.touchdown_speed_m_s;
  const double before = climb_m_;
  climb_m_ = give.climb_m > climb_m_
                 ? std::min(give.climb_m, climb_m_ + params_.climb_rate_m_s * dt)
                 : std::max(give.climb_m, climb_m_ - down * dt);
  // Across, out and back, at the step-aside speed.
  const Eigen::Vector2d was = aside_W_;
  const Eigen::Vector2d to = give.aside_W - aside_W_;
  const double step = params_.deconfliction.aside_speed_m_s * dt;
  aside_W_ = to.norm() <= step ? give.aside_W : Eigen::Vector2d(aside_W_ + step * to.normalized());
  if (cmd->motors_off) return;
  cmd->setpoint.p_W.z() += climb_m_;
  cmd->setpoint.p_W.head<2>() += aside_W_;
  if (dt > 0.0) {
    cmd->setpoint.v_W.z() += (climb_m_ - before) / dt;
    cmd->setpoint.v_W.head<2>() += (aside_W_ - was) / dt;
  }
}

// The peers in the air as last heard, each moved on along its velocity to t, with the way on it
// said.
std::vector<Traffic> Brain::HeardTraffic(double t) const {
  std::vector<Traffic> traffic;
  for (const auto& [id, s] : peers_.states()) {
    const double age = t - s.mission_time_s;
    if (!AliveMember(id) || age > params_.deconfliction.max_age_s || age < -1.0) continue;
    if (s.mode == Mode::kIdle || s.mode == Mode::kLanded || s.mode == Mode::kStaticHold) continue;
    Traffic o{id, ranks_.at(id), s.p_W + std::max(age, 0.0) * s.v_W, s.v_W, std::nullopt};
    // Its plan from where it was heard: held then, it may be there still; set off since, it is
    // ahead of that, so a pass predicted from there is over no sooner than the real one.
    if (s.onward_v_W.norm() > 0.1) {
      o.onward = Motion{s.p_W, s.onward_v_W};
      o.onward_age_s = std::max(age, 0.0);
    }
    traffic.push_back(o);
  }
  return traffic;
}

void Brain::CheckEnergy(const VehicleView& v, double t, Outbox* out) {
  const bool airborne = !v.landed;
  energy_.Observe(t, v.battery_soc, airborne);
  if (low_battery_ || !airborne || flight_ == FlightState::kEmergency || t < next_energy_check_s_)
    return;
  next_energy_check_s_ = t + 1.0;  // the way home is costed once a mission second
  const bool floor = v.battery_soc < params_.low_battery_soc;
  const double need = going_home_ || flight_ == FlightState::kLand
                          ? 0.0
                          : SocToFly(v.p_W, routes_.Home(v.p_W), v.battery_soc);
  if (!floor && v.battery_soc >= need) return;
  low_battery_ = true;
  const std::string left = std::to_string(std::lround(100.0 * v.battery_soc)) + " %";
  Emit(out, t, types::Severity::kWarning, "low_battery",
       "agent " + std::to_string(self_) + ": battery low (" + left +
           (floor ? ")"
                  : ", " + std::to_string(std::lround(100.0 * need)) +
                        " % to get home against the wind)") +
           ", handing its task back");
  // A rescuer hands its task back to the leader's pool: it is spent.
  if (const auto* task = book_.Flying()) {
    PublishTask(*task, types::RescueStatus::kAborted, t, out);
    book_.Drop();
  }
  if (!going_home_ && flight_ != FlightState::kLand)
    GoHome(follower_.reference(), t, out, "low battery");
}

// Crashed, or the battery critical: the emergency, whatever the flight was doing.
bool Brain::CheckEmergency(const VehicleView& v, double t, Outbox* out, Command* cmd) {
  if (v.crashed) {
    if (flight_ != FlightState::kEmergency) {
      Go(FlightEvent::kEmergency);
      election_.Leave();
      Emit(out, t, types::Severity::kAlarm, "crashed",
           "agent " + std::to_string(self_) + " crashed");
    }
    cmd->motors_off = true;
    cmd->setpoint = follower_.Hold(0.0);
    return true;
  }
  if (flight_ != FlightState::kEmergency && !v.landed &&
      v.battery_soc < params_.critical_battery_soc) {
    Go(FlightEvent::kEmergency);
    election_.Leave();
    const double ground = terrain_.Height(v.p_W.head<2>());
    follower_.Set(v.p_W, {{Eigen::Vector3d(v.p_W.x(), v.p_W.y(), ground - 2.0),
                           params_.descent_rate_m_s, Mode::kFailed}});
    Emit(out, t, types::Severity::kAlarm, "emergency_landing",
         "agent " + std::to_string(self_) + ": battery critical, landing where it is");
  }
  return false;
}

Command Brain::ControlPlanned(const VehicleView& v, double t, double dt, Outbox* out) {
  Command cmd;
  if (CheckEmergency(v, t, out, &cmd)) return cmd;
  const bool airborne = !v.landed;
  if (airborne) flown_ = true;
  CheckEnergy(v, t, out);
  if (Held(operator_) && flight_ != FlightState::kEmergency && flight_ != FlightState::kLand) {
    cmd.motors_off = !airborne;
    cmd.setpoint = follower_.Hold(0.0);
    return cmd;
  }
  switch (flight_) {
    case FlightState::kGround:
      return FromGround(v, t, out);
    case FlightState::kSearchPath:
    case FlightState::kToFormation:
    case FlightState::kRescuePath:
    case FlightState::kHomePath:
      if (descent_held_) follower_.Stop();  // and sets off again from rest
      cmd.setpoint = descent_held_ ? follower_.Hold(0.0) : follower_.Step(v.p_W, dt, 0.0);
      // Home, the landing waits until any climb for traffic is flown out.
      if (follower_.Done() && (v.p_W - follower_.End()).norm() < 3.0 &&
          (flight_ != FlightState::kHomePath || climb_m_ < 0.5)) {
        OnPathDone(v, t, out);
      }
      return cmd;
    case FlightState::kFormation:
      return InFormation(v, t, dt, out);
    case FlightState::kLoiter:
      cmd.setpoint = follower_.Hold(0.0);
      return cmd;
    case FlightState::kDeliver:
      return Delivering(t, out);
    case FlightState::kLand:
    case FlightState::kEmergency:
      cmd.setpoint = follower_.Step(v.p_W, dt, 0.0);
      if (v.landed && flown_) {
        cmd.motors_off = true;
        if (flight_ == FlightState::kLand) {
          Go(FlightEvent::kTouchdown);
          Emit(out, t, types::Severity::kInfo, "landed",
               "agent " + std::to_string(self_) + " landed");
        }
      }
      return cmd;
    case FlightState::kLanded:
      return OnceLanded(v, t, out);
    case FlightState::kReady:
      return WhenReady(v, t, out);
  }
  return cmd;
}

// An agent that starts in the air hovers where it is until it has something to do.
Command Brain::FromGround(const VehicleView& v, double t, Outbox* out) {
  const bool airborne = !v.landed;
  Command cmd;
  cmd.motors_off = !airborne;
  cmd.setpoint = follower_.Hold(0.0);
  if (t < 0.0 || going_home_ || StoodDown(operator_)) return cmd;
  const bool search = spec_.role == types::Role::kSearch;
  const bool may_search = search && (!flown_ || airborne) && !search_complete_;
  const Departure departure = strategy_->Depart();
  if (search && departure.kind == Departure::Kind::kWait) {
    // Centralised: nobody moves before the leader's plan.
  } else if (may_search && departure.kind == Departure::Kind::kToSlot) {
    // To this agent's slot of the formation's first leg, at the search level.
    const Eigen::Vector2d slot = departure.slot_W;
    follower_.Set(v.p_W, routes_.Transit(
                             v.p_W, Eigen::Vector3d(slot.x(), slot.y(), routes_.SearchLevel(slot)),
                             Mode::kTakeoff));
    Go(FlightEvent::kPlanFormationStart);
    cmd.motors_off = false;
  } else if (may_search) {
    if (PlanSearch(v.p_W, t, out)) cmd.motors_off = false;
  } else if (spec_.role == types::Role::kRescue) {
    if (const auto task = book_.Next()) {
      PlanRescue(*task, v.p_W, t, out);
      cmd.motors_off = false;
    }
  } else if (search && airborne && search_complete_) {
    GoHome(v.p_W, t, out, "search complete");
    cmd.motors_off = false;
  }
  return cmd;
}

Command Brain::InFormation(const VehicleView& v, double t, double dt, Outbox* out) {
  if (t < strategy_->formation_start_s()) {
    Command cmd;
    cmd.setpoint = follower_.Hold(0.0);  // at the slot, waiting for the start
    return cmd;
  }
  const Command cmd = FlyFormation(v, t, dt, out);
  // Keeps the reference for a later plan; not once the formation is over, when
  // FlyFormation has just set the next plan (a re-sweep, or the way home).
  if (flight_ == FlightState::kFormation) follower_.Set(cmd.setpoint.p_W, {});
  return cmd;
}

Command Brain::Delivering(double t, Outbox* out) {
  Command cmd;
  cmd.setpoint = follower_.Hold(0.0);
  if (t < deliver_until_ || !book_.flying_id()) return cmd;
  const types::RescueTask served = book_.Served();
  const std::uint32_t id = served.task_id;
  PublishTask(served, types::RescueStatus::kDelivered, t, out);
  Emit(out, t, types::Severity::kInfo, "rescue_delivered",
       "agent " + std::to_string(self_) + " delivered task " + std::to_string(id));
  if (const auto next = book_.Next()) {
    PlanRescue(*next, follower_.reference(), t, out);
  } else {
    GoHome(follower_.reference(), t, out, "delivered");
  }
  return cmd;
}

// A fresh pack makes a landed agent ready to fly again; a rescuer back at base takes the next
// task it is given (unless stood down or spent).
Command Brain::OnceLanded(const VehicleView& v, double t, Outbox* out) {
  Command cmd;
  cmd.motors_off = true;
  cmd.setpoint = follower_.Hold(0.0);
  if (MayFlyAgain(v)) {
    ReadyAgain(v, t, out);
    return cmd;
  }
  if (spec_.role != types::Role::kRescue || StoodDown(operator_)) return cmd;
  const auto task = book_.Next();
  if (!task) return cmd;
  if (low_battery_ || v.battery_soc < SocForTask(*task, v.p_W, v.battery_soc)) {
    // It cannot fly this task and come back: the task goes back to the leader's pool, and
    // this rescuer, spent, takes no more.
    if (!low_battery_) {
      Emit(out, t, types::Severity::kWarning, "low_battery",
           "agent " + std::to_string(self_) + ": " +
               std::to_string(std::lround(100.0 * v.battery_soc)) + " % is not enough for task " +
               std::to_string(task->task_id) + ", handing it back");
    }
    low_battery_ = true;
    PublishTask(*task, types::RescueStatus::kAborted, t, out);
    return cmd;
  }
  going_home_ = false;
  PlanRescue(*task, v.p_W, t, out);
  cmd.motors_off = false;
  return cmd;
}

bool Brain::MayFlyAgain(const VehicleView& v) const {
  if (flight_ != FlightState::kLanded || !v.landed || !flown_ || StoodDown(operator_)) return false;
  if (v.battery_soc < params_.fresh_pack_soc) return false;
  return spec_.role == types::Role::kRescue || !search_complete_;
}

void Brain::ReadyAgain(const VehicleView& v, double t, Outbox* out) {
  low_battery_ = false;
  going_home_ = false;
  flown_ = false;  // its next climb is a take-off
  rescans_ = 0;
  next_ready_check_s_ = 0.0;
  Go(FlightEvent::kFreshPack);
  Emit(out, t, types::Severity::kInfo, "fresh_pack",
       "agent " + std::to_string(self_) + ": a fresh pack (" +
           std::to_string(std::lround(100.0 * v.battery_soc)) + " %), ready to fly again");
}

// On a fresh pack at the base: a searcher flies what is left of its share of the area (its own
// cells missed, or those re-allocated to it), a rescuer its next task; a searcher is landed
// again once the search is over.
Command Brain::WhenReady(const VehicleView& v, double t, Outbox* out) {
  if (spec_.role == types::Role::kRescue) return OnceLanded(v, t, out);
  Command cmd;
  cmd.motors_off = true;
  cmd.setpoint = follower_.Hold(0.0);
  if (search_complete_ || StoodDown(operator_)) {
    Go(FlightEvent::kSearchEnded);
    return cmd;
  }
  if (t < next_ready_check_s_) return cmd;
  next_ready_check_s_ = t + 1.0;
  planned_.clear();
  const auto* mine = MyAssignment();
  if (mine && PlanRegions(mine->regions, v.p_W, false)) {
    Go(FlightEvent::kPlanSearch);
    cmd.motors_off = false;
  }
  return cmd;
}

types::Mode Brain::mode() const {
  if (Held(operator_) && flight_ != FlightState::kEmergency && flight_ != FlightState::kLand)
    return Mode::kHold;
  switch (flight_) {
    case FlightState::kGround:
      return flown_ ? Mode::kLanded : Mode::kIdle;
    case FlightState::kSearchPath:
    case FlightState::kToFormation:
    case FlightState::kRescuePath:
    case FlightState::kHomePath:
      return follower_.mode();
    case FlightState::kFormation:
    case FlightState::kLoiter:
      return Mode::kSearch;
    case FlightState::kDeliver:
      return Mode::kRescue;
    case FlightState::kLand:
      return Mode::kLanding;
    case FlightState::kLanded:
      return Mode::kLanded;
    case FlightState::kReady:
      return Mode::kIdle;  // on the ground, waiting for work, as before the first take-off
    case FlightState::kEmergency:
      return Mode::kFailed;
  }
  return Mode::kIdle;
}

bool Brain::looking() const {
  const Mode m = mode();
  return spec_.role == types::Role::kSearch && (m == Mode::kTakeoff || m == Mode::kTransit ||
                                                m == Mode::kSearch || m == Mode::kReturnToBase);
}

void Brain::FillState(types::AgentState* s) const {
  s->agent_id = self_;
  s->incarnation = incarnation_;
  s->role = spec_.role;
  s->mode = mode();
  s->term = election_.term();
  s->leader_id = election_.leader();
  s->allocation_version = allocation_.version;
  s->unacked_reports = desk_.Unacked(election_.leader() == self_, ReporterGone());
  s->scenario_digest = scenario_.digest;
  s->onward_v_W = onward_W_;
}

// --- Sensing ---------------------------------------------------------------------------------

DeskContext Brain::DeskAt(double t) const {
  DeskContext at;
  at.t = t;
  at.p = ProtocolTime(t);
  at.leader = election_.leader() == self_;
  at.live_owner = [this](const Eigen::Vector2d& p_W) {
    const int cell = grid_.CellAt(p_W);
    const AgentId owner = cell >= 0 ? owner_[static_cast<size_t>(cell)] : types::kNoAgent;
    return owner != self_ && owner != types::kNoAgent && Available(owner) ? owner : types::kNoAgent;
  };
  return at;
}

void Brain::OnLook(const planning::Polygon& fp,
                   const std::vector<planning::Observation>& seen,
                   const planning::DetectionRates& rates,
                   double t,
                   Outbox* out) {
  if (grid_.RecordLook(fp, 1.0 - rates.beta) > 0) publisher_.Swept();
  desk_.OnLook(fp, seen, rates, DeskAt(t), &events_, out);
}

// --- Protocols -------------------------------------------------------------------------------

DetectionDesk::Gone Brain::ReporterGone() const {
  return [this](AgentId id) { return id != self_ && !AliveMember(id); };
}

bool Brain::AliveMember(AgentId id) const {
  if (id == self_) return flight_ != FlightState::kEmergency;
  return peers_.Alive(id);
}

// A task's rescuer is gone once it announced its failure, or once it has been silent for the
// membership's lost_after_s: not as soon as the transport's lease reports it lost, after a few
// missed states, which a lossy link gives a live rescuer too. At 5 % loss a leader handed such
// a rescuer's task on as it hovered over the survivors: it turned home undelivered, and a
// second rescuer flew the 800 m out again.
bool Brain::RescuerGone(AgentId id, double t) const {
  return !AliveMember(id) &&
         !peers_.RecentlyLost(id, ProtocolTime(t), params_.membership.lost_after_s);
}

// Whether `id` is the only other searcher alive: no second agent is left to confirm its claims.
bool Brain::SoleOtherSearcher(AgentId id) const {
  int alive = 0;
  bool it_is = false;
  for (const auto& spec : scenario_.agents) {
    if (spec.role != types::Role::kSearch || spec.id == self_ || !AliveMember(spec.id)) continue;
    ++alive;
    it_is = it_is || spec.id == id;
  }
  return alive == 1 && it_is;
}

// A searcher that can take area: alive, searching (or about to), battery not low.
bool Brain::Available(AgentId id) const {
  if (!AliveMember(id)) return false;
  if (id == self_) {
    return spec_.role == types::Role::kSearch && !going_home_ && !low_battery_ &&
           SearchingMode(mode());
  }
  return peers_.Searching(id);
}

std::vector<coordination::SearcherStatus> Brain::AvailableSearchers(const VehicleView& v) const {
  std::vector<coordination::SearcherStatus> searchers;
  for (const auto& spec : scenario_.agents) {
    if (spec.role != types::Role::kSearch || !Available(spec.id)) continue;
    coordination::SearcherStatus s;
    s.id = spec.id;
    if (spec.id == self_) {
      s.p_W = v.p_W.head<2>();
      s.health = v.health;
    } else {
      s.p_W = peers_.state(spec.id)->p_W.head<2>();
      s.health = peers_.state(spec.id)->health;
    }
    searchers.push_back(s);
  }
  return searchers;
}

// Without a leader nobody re-allocates. Each able searcher then computes the re-allocation the
// leader would (algorithm 6.1, from its own view) and sweeps its own share, publishing nothing:
// when a leader is back, its allocation replaces this plan.
void Brain::TakeOverOrphans(const VehicleView& v, double t, Outbox* out) {
  const auto local = reallocator_.Takeover(ViewAt(v, t));
  if (!local) return;
  for (const auto& a : local->assignments) {
    if (a.agent_id != self_) continue;
    planned_.clear();
    if (!PlanRegions(a.regions, follower_.reference(), false)) return;
    if (const auto* mine = MyAssignment()) planned_ = mine->regions;
    Go(FlightEvent::kPlanSearch);
    rescans_ = 0;
    Emit(out, t, types::Severity::kWarning, "leaderless_takeover",
         "agent " + std::to_string(self_) + ": no leader for " +
             std::to_string(std::lround(reallocator_.leaderless_for_s(ProtocolTime(t)))) +
             " s; sweeping its share of the orphaned area");
    return;
  }
}

std::vector<AgentId> Brain::KeepingTheirCells(std::vector<AgentId> available, double p) const {
  for (const auto& spec : scenario_.agents) {
    if (spec.id != self_ && peers_.RecentlyLost(spec.id, p, params_.lost_searcher_keeps_cells_s) &&
        peers_.Searching(spec.id)) {
      available.push_back(spec.id);
    }
  }
  return available;
}

SwarmView Brain::ViewAt(const VehicleView& v, double t) const {
  SwarmView view;
  view.allocation = &allocation_;
  view.owner = &owner_;
  view.grid = &grid_;
  view.members = &peers_.membership().members();
  view.searchers = AvailableSearchers(v);
  view.self = self_;
  view.term = election_.term();
  view.range_m = scenario_.comms.range_m;
  view.t = t;
  view.p = ProtocolTime(t);
  std::vector<AgentId> available;
  for (const auto& s : view.searchers) available.push_back(s.id);
  view.keeping = KeepingTheirCells(available, view.p);
  for (const auto& spec : scenario_.agents) {
    view.everyone_heard = view.everyone_heard &&
                          (spec.id == self_ || peers_.membership().members().count(spec.id) > 0);
  }
  for (const auto& [id, m] : peers_.membership().members()) {
    view.heard_alive += id != self_ && m.status == coordination::MemberStatus::kAlive;
  }
  view.quorum = election_.quorum();
  for (const auto& [id, s] : peers_.states()) {
    view.peers_disagree =
        view.peers_disagree || (AliveMember(id) && s.allocation_version != allocation_.version);
  }
  return view;
}

void Brain::MaybeReallocate(const VehicleView& v, double t, Outbox* out) {
  const auto next = reallocator_.LeaderStep(ViewAt(v, t));
  if (!next) return;
  out->allocation.push_back(*next);
  if (reallocator_.shared_work()) {
    Emit(out, t, types::Severity::kInfo, "work_shared",
         "leader " + std::to_string(self_) +
             " shares the busiest searcher's area with idle ones: v" +
             std::to_string(next->version));
  } else {
    Emit(out, t, types::Severity::kWarning, "reallocation",
         "leader " + std::to_string(self_) + " re-allocates the uncovered area: v" +
             std::to_string(next->version) + ", " + std::to_string(next->assignments.size()) +
             " searcher(s)");
  }
  Adopt(*next, t, out);
}

std::vector<RescuerView> Brain::Rescuers(const VehicleView& v) const {
  std::vector<RescuerView> out;
  for (const auto& spec : scenario_.agents) {
    if (spec.role != types::Role::kRescue) continue;
    RescuerView r;
    r.id = spec.id;
    r.alive = AliveMember(spec.id);
    if (spec.id == self_) {
      r.mode = mode();
      r.p_W = v.p_W.head<2>();
    } else if (const auto it = peers_.states().find(spec.id); it != peers_.states().end()) {
      r.mode = it->second.mode;
      r.p_W = it->second.p_W.head<2>();
    }
    out.push_back(r);
  }
  return out;
}

// The dispatcher's tasks published, each with its event, in the order it gives them.
void Brain::MaybeDispatchRescue(const VehicleView& v, double t, Outbox* out) {
  DispatchInputs in;
  in.tasks = &book_.tasks();
  in.detections = &desk_.detections();
  in.rescuers = Rescuers(v);
  in.gone = [&](AgentId id) { return RescuerGone(id, t); };
  in.self = self_;
  in.term = election_.term();
  in.protocol_s = ProtocolTime(t);
  const Dispatch d =
      dispatcher_.Step(in, [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return routes_.RescueLevel(a, b);
      });
  for (const auto& task : d.reassigned) {
    PublishTask(task, types::RescueStatus::kDispatched, t, out);
    Emit(out, t, types::Severity::kWarning, "rescue_reassigned",
         "task " + std::to_string(task.task_id) + " reassigned to agent " +
             std::to_string(task.rescuer_id));
  }
  if (d.exhausted) {
    Emit(out, t, types::Severity::kWarning, "rescue_exhausted",
         "no rescuer can fly any more: " + std::to_string(*d.exhausted) +
             " collection(s) of reported survivors left unserved");
  }
  for (const auto& task : d.dispatched) {
    PublishTask(task, types::RescueStatus::kDispatched, t, out);
    Emit(out, t, types::Severity::kInfo, "rescue_dispatched",
         "task " + std::to_string(task.task_id) + ": agent " + std::to_string(task.rescuer_id) +
             " to " + std::to_string(task.detection_ids.size()) + " survivor(s)");
  }
}

void Brain::LeaderDuties(const VehicleView& v, double t, Outbox* out) {
  const double p = ProtocolTime(t);
  if (p - leader_since_p_ < params_.leader_settle_s) return;
  if (auto issued = strategy_->PlanToIssue()) {
    types::Allocation plan = *issued;
    plan.issuer_id = self_;
    plan.term = election_.term();
    plan.version = 1;
    plan.mission_time_s = t;
    out->allocation.push_back(plan);
    Emit(out, t, types::Severity::kInfo, "squadron_plan",
         "leader " + std::to_string(self_) + " issues the squadron plan");
    Adopt(plan, t, out);
    return;
  }
  if (Held(operator_) || Aborted(operator_))
    return;  // the operator has frozen or stopped the mission
  if (!search_complete_) MaybeReallocate(v, t, out);
  if (search_complete_ || scenario_.rescue_as_found) MaybeDispatchRescue(v, t, out);
}

// The election's inputs, its step, and what a new leader means.
void Brain::TickElection(const VehicleView& v, double t, Outbox* out) {
  const double p = ProtocolTime(t);
  // Score: battery, health, nearness to the swarm's centre; rescuers rank below searchers.
  Eigen::Vector2d centre = v.p_W.head<2>();
  int n = 1;
  for (const auto& [id, s] : peers_.states()) {
    if (!AliveMember(id)) continue;
    centre += s.p_W.head<2>();
    ++n;
  }
  centre /= n;
  const auto [lo, hi] = planning::Bounds(area_);
  double score = coordination::PerformanceScore(
      v.battery_soc, v.health, (v.p_W.head<2>() - centre).norm(), 0.5 * (hi - lo).norm());
  if (spec_.role == types::Role::kRescue) score *= 0.5;
  election_.SetScore(score);
  // Searchers lead (the thesis' leader is a searcher); rescuers vote, and campaign only once
  // no searcher is left.
  bool searcher_alive = spec_.role == types::Role::kSearch;
  for (const auto& a : scenario_.agents) {
    if (a.role == types::Role::kSearch && a.id != self_ &&
        (AliveMember(a.id) ||
         (p < params_.startup_grace_s && !peers_.membership().members().count(a.id)))) {
      searcher_alive = true;
    }
  }
  election_.SetCandidacy(spec_.role == types::Role::kSearch || !searcher_alive);
  election_.Tick(p, &out->election);
  if (election_.leader() != last_leader_) {
    last_leader_ = election_.leader();
    publisher_.SnapshotDue();  // a new leader (perhaps back from a partition) hears every sweep
    if (last_leader_ == self_) leader_since_p_ = p;
    if (last_leader_ != types::kNoAgent) {
      Emit(out, t, types::Severity::kInfo, "leader",
           "agent " + std::to_string(last_leader_) + " leads term " +
               std::to_string(election_.term()));
    }
  }
}

// The search is over: the whole area covered, the mission's time up, or no searcher able to
// search for search_exhausted_after_s (and none alive for a fresh pack to bring back).
void Brain::CheckSearchOver(const VehicleView& v, double t, Outbox* out) {
  const double p = ProtocolTime(t);
  if (!search_complete_ && grid_.CoveredFraction() >= 1.0 - 1e-12) {
    search_complete_ = true;
    Emit(out, t, types::Severity::kInfo, "search_complete",
         "the whole area is covered (agent " + std::to_string(self_) + "'s view)");
  }
  if (!search_complete_ && t >= scenario_.max_duration_s) {
    search_complete_ = true;
    Emit(out, t, types::Severity::kWarning, "search_timeout",
         "maximum mission duration reached with " +
             std::to_string(100.0 * grid_.CoveredFraction()) + " % covered");
  }
  if (!search_complete_ && !Aborted(operator_) && grid_.CoveredFraction() > 0.0 &&
      AvailableSearchers(v).empty() && !SearcherMayComeBack()) {
    if (!exhausted_since_p_) exhausted_since_p_ = p;
    if (p - *exhausted_since_p_ >= params_.search_exhausted_after_s) {
      search_complete_ = true;
      Emit(out, t, types::Severity::kWarning, "search_exhausted",
           "no searcher can search any more, with " +
               std::to_string(100.0 * grid_.CoveredFraction()) +
               " % covered: the rescue goes ahead with what was found");
    }
  } else {
    exhausted_since_p_.reset();
  }
}

bool Brain::SearcherMayComeBack() const {
  if (scenario_.battery_swap_s <= 0.0) return false;
  for (const auto& spec : scenario_.agents) {
    if (spec.role == types::Role::kSearch && AliveMember(spec.id)) return true;
  }
  return false;
}

// When each searcher stopped being available, as this agent sees it, and whether there is a
// leader (kept by every agent, so that a new leader knows how long cells have been orphaned).
void Brain::TrackAvailability(const VehicleView& v, double p) {
  std::set<AgentId> now_available;
  for (const auto& a : AvailableSearchers(v)) now_available.insert(a.id);
  reallocator_.Track(AllIds(scenario_), now_available, election_.leader() == types::kNoAgent, p);
}

// What others must end up holding is said again every republish period, since a message can
// be lost (a reliable topic retransmits, but not across a partition or a restart): the
// merged coverage, the leader's allocation and open dispatches, each rescuer's task status.
void Brain::Publish(double t, Outbox* out) {
  const double p = ProtocolTime(t);
  const bool republish = p >= next_republish_p_;
  // Coverage: at most one sample per coverage period (CoveragePublisher).
  if (republish) publisher_.SnapshotDue();
  if (spec_.role != types::Role::kSearch) {
    publisher_.Quiet();
  } else {
    publisher_.Sample(&grid_, t, p, out);
  }
  if (republish) {
    if (sweep_bound_.held() > held_reported_) {
      Emit(out, t, types::Severity::kWarning, "coverage_implausible",
           std::to_string(sweep_bound_.held()) +
               " cells claimed swept where no peer's camera could have seen them are held back "
               "until a second agent or the leader confirms them");
    }
    held_reported_ = sweep_bound_.held();
    next_republish_p_ = p + params_.republish_period_s;
    const bool leader = election_.leader() == self_;
    if (leader && allocation_.issuer_id == self_) out->allocation.push_back(allocation_);
    for (const auto& task : book_.ToRepeat(leader)) out->rescue.push_back(task);
  }
  // Unacknowledged reports go again at the coverage rate: the ground station must have them
  // before the mission can end. Acknowledged ones go again each republish period: the topic
  // keeps no instance per report, so a ground station (re)started late learns them this way.
  if (p >= next_report_p_ || republish) {
    if (p >= next_report_p_) next_report_p_ = p + params_.coverage_period_s;
    desk_.Republish(republish, election_.leader() == self_, ReporterGone(), out);
  }
}

void Brain::Tick(const VehicleView& v, double t, Outbox* out) {
  const double p = ProtocolTime(t);
  std::vector<coordination::MemberEvent> events;
  peers_.Tick(p, &events);
  HandleMemberEvents(events, t, out);
  TickElection(v, t, out);
  desk_.Confirm(DeskAt(t), &events_, out);  // deferred ones
  CheckSearchOver(v, t, out);
  TrackAvailability(v, p);
  if (election_.leader() == self_ && election_.role() == coordination::ElectionRole::kLeader) {
    LeaderDuties(v, t, out);
  }
  if (reallocator_.TakeoverDue(p) && spec_.role == types::Role::kSearch &&
      flight_ == FlightState::kLoiter && operator_ == OperatorState::kFree && !search_complete_ &&
      Available(self_)) {
    TakeOverOrphans(v, t, out);
  }
  if (search_complete_ && spec_.role == types::Role::kSearch && !going_home_ &&
      (flight_ == FlightState::kLoiter || flight_ == FlightState::kSearchPath)) {
    GoHome(follower_.reference(), t, out, "search complete");
  }
  Publish(t, out);
}

}  // namespace swarm::brain
