// Scripted operator commands for a headless ground station: `--command-at T:KIND[:ID]` sends
// KIND (land, return, hold, resume, abort) at mission time T to agent ID, or to every agent.
// What a test, a campaign or an exercise needs of the operator without a person at the console.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "swarm/types/messages.hpp"

namespace swarm::gs {

struct ScriptedCommand {
  double at_mission_s = 0.0;
  types::CommandKind kind = types::CommandKind::kLand;
  types::AgentId target = types::kNoAgent;  ///< 0: every agent
  bool sent = false;
};

/// Parses "T:KIND" or "T:KIND:ID"; nothing, with *error naming the text and the fault.
std::optional<ScriptedCommand> ParseScriptedCommand(const std::string& text, std::string* error);

}  // namespace swarm::gs
