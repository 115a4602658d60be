// The mission report: a self-contained HTML page (inline SVG, no external files) built from the
// ground station's run log and its account of the mission: tracks over the terrain, the
// coverage map, the detection and rescue timeline, battery per agent, and tables beside the
// thesis' figures.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "swarm/ledger/tracker.hpp"
#include "swarm/mission/scenario.hpp"

namespace swarm::gs {

/// Headline figures of the mission as JSON (for summary.json).
nlohmann::json MissionJson(const mission::Scenario& scenario,
                           const ledger::MissionTracker& tracker,
                           double mission_time_s);

/// Writes report.html from the run log; false with *error if it cannot.
bool WriteReport(const mission::Scenario& scenario,
                 const ledger::MissionTracker& tracker,
                 const std::string& run_log_path,
                 const nlohmann::json& summary,
                 const std::string& out_path,
                 std::string* error);

}  // namespace swarm::gs
