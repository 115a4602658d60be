// The parameters of an agent's brain (flight, detection, energy, rescue, protocols), their
// validation, and the one place they are fitted to a scenario: scaled for a large swarm and to
// the airframe's pack, before anything is built from them.
#pragma once

#include <string>

#include "swarm/brain/deconfliction.hpp"
#include "swarm/brain/detections.hpp"
#include "swarm/brain/energy.hpp"
#include "swarm/brain/guidance.hpp"
#include "swarm/brain/routes.hpp"
#include "swarm/coordination/election.hpp"
#include "swarm/coordination/membership.hpp"
#include "swarm/physics/airframe.hpp"
#include "swarm/planning/sensor.hpp"

namespace swarm::brain {

struct BrainParams {
  // Flight, mission time.
  double cruise_speed_m_s = 10.0;
  double climb_rate_m_s = 5.0;
  double descent_rate_m_s = 3.0;
  /// Sweeps follow the terrain: the reference keeps the search height above the highest
  /// ground within this distance, re-sampled every terrain_step_m along each leg.
  double terrain_window_m = 25.0;
  double terrain_step_m = 20.0;
  double touchdown_speed_m_s = 0.5;
  double transit_clearance_m = 20.0;  ///< above the terrain on transits
  /// Agents of one role fly their levels this far apart (by their rank in the scenario), so
  /// crossing transits are separated vertically.
  double layer_spacing_m = mission::kLayerSpacingM;  ///< 5 m kept with 1 m of tracking error
  double sweep_overlap = 0.05;                       ///< track spacing S = (1 - overlap) W
  /// A sweep's tracks are joined by turns flown at cruise speed (radius v^2 over the guidance's
  /// turn_accel_m_s2), each track flown this far past its end before it turns. A survivor at
  /// the edge of the area is under the footprint only while the vehicle is within W/2 of the
  /// edge: past the track's end (S/2 inside the edge) by the overlap's (W - S)/2 = 2.9 m and
  /// this: 13 m makes a window of 15.9 m, which holds min_sightings' three looks 5 m apart (a
  /// look every 0.5 s at 10 m/s) wherever they fall, with a metre to spare.
  double turn_overrun_m = 13.0;
  planning::CameraParams camera;
  GuidanceParams guidance;
  /// Going home on the energy it takes (against the forecast wind) rather than at a fixed
  /// charge; low_battery_soc stays a floor.
  EnergyParams energy;
  // Detection.
  double detection_prior = 0.1;     ///< P(survivor) of a first sighting
  double confirm_posterior = 0.95;  ///< a candidate is reported above this
  double association_m = 15.0;      ///< sightings this close are one candidate
  int min_sightings = 3;            ///< and it must have been seen this often
  /// A survivor in another live searcher's cells is that searcher's to report: one report per
  /// survivor. Others report it only if the owner has not within this time (protocol s).
  double defer_to_owner_s = 2.0;
  double min_look_agl_fraction = 0.6;  ///< no looks below this fraction of the search height
  // Energy.
  double low_battery_soc = 0.25;  ///< hand the task back and go home
  /// Emergency landing where it is; raised to where the airframe's pack still gives 1.2 g.
  double critical_battery_soc = 0.05;
  /// Landed after a flight with at least this much: a fresh pack (swapped at the base), the
  /// agent flies again where work is left.
  double fresh_pack_soc = 0.95;
  // Rescue.
  double collection_radius_m = 100.0;
  double delivery_height_m = 20.0;  ///< above the terrain at the collection
  double delivery_time_s = 10.0;    ///< hovering there
  double rescue_clearance_m = 10.0;
  int max_rescans = 5;  ///< re-sweeps of own cells missed by the first pass
  /// Agents come home over a point this far beyond the line of bases (towards the area), then
  /// straight to their own base at their own level, and descend there.
  double approach_m = 15.0;
  // Protocols, protocol (wall) seconds. Above comms.full_rate_agents agents the brain
  // multiplies the periods and waits below that are built on its own publications (coverage,
  // republish, leader settle, orphan persistence, startup grace) and the election's heartbeat
  // period and timeouts by the scenario's traffic scale.
  double coverage_period_s = 0.2;   ///< at most one coverage sample (window or snapshot)
  double republish_period_s = 1.0;  ///< coverage snapshots, allocations and tasks said again
  /// A new leader listens this long before re-allocating: one coverage period, in which every
  /// searcher sends it a snapshot (they do when the leader changes), so that a leader just back
  /// from a partition has everyone's sweeps.
  double leader_settle_s = 0.2;
  /// Uncovered cells of an agent no longer available wait this long (from when the leader saw
  /// them orphaned, or from their owner's last word) before re-allocation: its last coverage
  /// may still be in flight. Above the coverage period.
  double orphan_persistence_s = 0.3;
  /// A searcher the transport found lost (its liveliness lease ran out after a few missed
  /// states, which a lossy link does to a live one) keeps its cells until it has been silent
  /// this long (protocol s): at 5 % loss the case study re-allocated seven times on live
  /// searchers, left them idle, and ran out of battery short of the area.
  double lost_searcher_keeps_cells_s = 0.6;
  /// Until then an agent never heard is not taken for dead (it may still be starting).
  double startup_grace_s = 1.0;
  /// No leader for this long (no quorum can be formed: e.g. the last searchers of a swarm
  /// whose others died silently): an able searcher with its own cells done sweeps its share of
  /// the orphaned cells without one. Redundant at worst (a minority partition may do the
  /// same), never unsafe: coverage merges, reports are counted once by id, layers separate.
  double leaderless_takeover_s = 5.0;
  /// The leader shares the uncovered cells of the searcher holding the most with searchers
  /// that hold none (done with their own), when each share is at least this much area; not in
  /// a squadron (its members fly as one). 0: never. About 30 s of sweeping at 60 m.
  double rebalance_min_share_m2 = 20000.0;
  /// Once something is swept, no searcher able to search any more (each gone, going home,
  /// landed or low on battery) for this long: the search is over short of the whole area, and
  /// the rescue goes ahead with what was found, not at max_duration_s. Landed searchers never
  /// take off again, so only a lost one heard again could have searched on (protocol s).
  /// Also how long reported survivors wait unserved with no rescuer able to fly (each failed,
  /// gone or stood down) before the leader says `rescue_exhausted`: the mission then ends
  /// short of the rescue instead of waiting for max_duration_s.
  double search_exhausted_after_s = 2.0;
  coordination::MembershipParams membership;
  coordination::ElectionParams election;
  DeconflictionParams deconfliction;
  /// The routes' share of these.
  RouteParams Routes() const {
    return {cruise_speed_m_s,   climb_rate_m_s,      descent_rate_m_s, terrain_window_m,
            terrain_step_m,     transit_clearance_m, layer_spacing_m,  delivery_height_m,
            rescue_clearance_m, approach_m};
  }
  /// The detection desk's share of these.
  DetectionParams Detection() const {
    return {detection_prior, confirm_posterior, association_m, min_sightings, defer_to_owner_s};
  }
  /// Every field in range and the nested params valid; names the field and its value.
  bool IsValid(std::string* error) const;
};

/// The params a brain of `airframe` runs by in a swarm of traffic scale `traffic_scale`
/// (mission::Scenario::TrafficScale): the protocol periods and the waits built on them, and the
/// election's heartbeat and timeouts, multiplied by the scale; the landing and critical charges
/// raised to where the airframe's pack still gives 1.5 g and 1.2 g; the give-way climb flown at
/// the brain's climb rate.
/// @throws std::invalid_argument naming the field and value when `params` or the result is
/// not valid, or the scale is below 1.
BrainParams FittedBrainParams(const BrainParams& params,
                              double traffic_scale,
                              const physics::Airframe& airframe);

}  // namespace swarm::brain
