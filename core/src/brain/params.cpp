// The brain's parameters: their validation, and their fitting to a swarm's size and an airframe.
#include "swarm/brain/params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swarm::brain {
namespace {

// One range check of a named field: the message names the field and the value it had.
class Checker {
 public:
  explicit Checker(std::string* error) : error_(error) {}
  bool Positive(const char* field, double value) {
    return Check(field, value, value > 0.0 && std::isfinite(value), "must be positive");
  }
  bool NonNegative(const char* field, double value) {
    return Check(field, value, value >= 0.0 && std::isfinite(value), "must not be negative");
  }
  bool Fraction(const char* field, double value) {  // in [0, 1)
    return Check(field, value, value >= 0.0 && value < 1.0, "must be in [0, 1)");
  }
  bool Check(const char* field, double value, bool ok, const char* rule) {
    if (ok) return true;
    if (error_ != nullptr) {
      std::ostringstream os;
      os << field << " " << rule << " (got " << value << ")";
      *error_ = os.str();
    }
    return false;
  }
  bool Nested(const char* field, bool ok) {
    if (!ok && error_ != nullptr) *error_ = std::string(field) + ": " + *error_;
    return ok;
  }

 private:
  std::string* error_;
};

bool FlightValid(const BrainParams& p, Checker& c) {
  return c.Positive("cruise_speed_m_s", p.cruise_speed_m_s) &&
         c.Positive("climb_rate_m_s", p.climb_rate_m_s) &&
         c.Positive("descent_rate_m_s", p.descent_rate_m_s) &&
         c.NonNegative("terrain_window_m", p.terrain_window_m) &&
         c.Positive("terrain_step_m", p.terrain_step_m) &&
         c.Positive("touchdown_speed_m_s", p.touchdown_speed_m_s) &&
         c.NonNegative("transit_clearance_m", p.transit_clearance_m) &&
         c.NonNegative("layer_spacing_m", p.layer_spacing_m) &&
         c.Fraction("sweep_overlap", p.sweep_overlap) &&
         c.NonNegative("turn_overrun_m", p.turn_overrun_m) &&
         c.NonNegative("approach_m", p.approach_m);
}

bool EnergyAndRescueValid(const BrainParams& p, Checker& c) {
  return c.Fraction("critical_battery_soc", p.critical_battery_soc) &&
         c.Check("low_battery_soc", p.low_battery_soc,
                 p.low_battery_soc > p.critical_battery_soc && p.low_battery_soc < 1.0,
                 "must be in (critical_battery_soc, 1)") &&
         c.Check("fresh_pack_soc", p.fresh_pack_soc,
                 p.fresh_pack_soc > p.low_battery_soc && p.fresh_pack_soc <= 1.0,
                 "must be in (low_battery_soc, 1]") &&
         c.Positive("collection_radius_m", p.collection_radius_m) &&
         c.Positive("delivery_height_m", p.delivery_height_m) &&
         c.NonNegative("delivery_time_s", p.delivery_time_s) &&
         c.NonNegative("rescue_clearance_m", p.rescue_clearance_m) &&
         c.Check("max_rescans", p.max_rescans, p.max_rescans >= 0, "must not be negative");
}

bool ProtocolsValid(const BrainParams& p, Checker& c) {
  return c.Positive("coverage_period_s", p.coverage_period_s) &&
         c.Positive("republish_period_s", p.republish_period_s) &&
         c.NonNegative("leader_settle_s", p.leader_settle_s) &&
         c.Check("orphan_persistence_s", p.orphan_persistence_s,
                 p.orphan_persistence_s > p.coverage_period_s, "must exceed coverage_period_s") &&
         c.NonNegative("lost_searcher_keeps_cells_s", p.lost_searcher_keeps_cells_s) &&
         c.NonNegative("startup_grace_s", p.startup_grace_s) &&
         c.Positive("leaderless_takeover_s", p.leaderless_takeover_s) &&
         c.NonNegative("rebalance_min_share_m2", p.rebalance_min_share_m2) &&
         c.Positive("search_exhausted_after_s", p.search_exhausted_after_s);
}

// The charge an airframe must land with and the one at which it lands where it is, from its
// own pack: with the thesis cell curve the thesis airframe cannot hover under 6.8 % (it fell
// onto its base at 7 % left). Landing with thrust for 1.5 g, giving up at 1.2 g.
constexpr double kLandingThrustToWeight = 1.5;
constexpr double kCriticalThrustToWeight = 1.2;

}  // namespace

bool BrainParams::IsValid(std::string* error) const {
  Checker c(error);
  return FlightValid(*this, c) && EnergyAndRescueValid(*this, c) && ProtocolsValid(*this, c) &&
         (Detection().IsValid(error) &&
          c.Check("min_look_agl_fraction", min_look_agl_fraction,
                  min_look_agl_fraction >= 0.0 && min_look_agl_fraction <= 1.0,
                  "must be in [0, 1]")) &&
         c.Nested("camera", camera.IsValid(error)) &&
         c.Nested("guidance", guidance.IsValid(error)) &&
         c.Nested("energy", energy.IsValid(error)) &&
         c.Nested("membership", membership.IsValid(error)) &&
         c.Nested("election", election.IsValid(error)) &&
         c.Nested("deconfliction", deconfliction.IsValid(error));
}

BrainParams FittedBrainParams(const BrainParams& params,
                              double traffic_scale,
                              const physics::Airframe& airframe) {
  std::string error;
  if (!params.IsValid(&error)) throw std::invalid_argument("brain params: " + error);
  if (!(traffic_scale >= 1.0 && std::isfinite(traffic_scale))) {
    throw std::invalid_argument("brain params: traffic scale must be at least 1 (got " +
                                std::to_string(traffic_scale) + ")");
  }
  BrainParams p = params;
  // A large swarm speaks less often (comms.full_rate_agents): the brain's own periods, and the
  // waits built on them, grow with the traffic scale. The edge scales the state period.
  p.coverage_period_s *= traffic_scale;
  p.republish_period_s *= traffic_scale;
  p.leader_settle_s *= traffic_scale;
  p.orphan_persistence_s *= traffic_scale;
  p.startup_grace_s *= traffic_scale;
  p.search_exhausted_after_s *= traffic_scale;
  // The leader's heartbeats and the timeouts that wait for them: a large swarm on busy
  // computers must not take a late heartbeat for a dead leader (a campaign costs N^2 votes).
  p.election.heartbeat_period_s *= traffic_scale;
  p.election.timeout_min_s *= traffic_scale;
  p.election.timeout_max_s *= traffic_scale;
  // A window set by the caller is built on the state period, which the edge scaled already.
  if (p.election.quorum_window_s > 0.0) {
    p.election.quorum_window_s = std::max(p.election.quorum_window_s, p.election.timeout_max_s);
  }
  p.energy.floor_soc =
      std::max(p.energy.floor_soc, physics::SocFloorForThrust(airframe, kLandingThrustToWeight));
  p.critical_battery_soc = std::max(p.critical_battery_soc,
                                    physics::SocFloorForThrust(airframe, kCriticalThrustToWeight));
  // The give-way climb is flown at the brain's own climb rate.
  p.deconfliction.climb_rate_m_s = p.climb_rate_m_s;
  if (!p.IsValid(&error)) throw std::invalid_argument("brain params for this airframe: " + error);
  return p;
}

}  // namespace swarm::brain
