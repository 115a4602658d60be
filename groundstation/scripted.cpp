// Scripted operator commands: see scripted.hpp.
#include "scripted.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace swarm::gs {

std::optional<ScriptedCommand> ParseScriptedCommand(const std::string& text, std::string* error) {
  static const std::map<std::string, types::CommandKind> kKinds = {
      {"land", types::CommandKind::kLand},
      {"return", types::CommandKind::kReturnToBase},
      {"hold", types::CommandKind::kPause},
      {"resume", types::CommandKind::kResume},
      {"abort", types::CommandKind::kAbort}};
  auto fail = [&](const std::string& why) -> std::optional<ScriptedCommand> {
    if (error) *error = "--command-at: " + why + " (got '" + text + "')";
    return std::nullopt;
  };
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  if (parts.size() < 2 || parts.size() > 3) return fail("expected T:KIND or T:KIND:ID");
  ScriptedCommand c;
  try {
    std::size_t used = 0;
    c.at_mission_s = std::stod(parts[0], &used);
    if (used != parts[0].size() || !std::isfinite(c.at_mission_s) || c.at_mission_s < 0.0) {
      return fail("T must be a mission time in seconds, 0 or more");
    }
  } catch (const std::exception&) {
    return fail("T must be a mission time in seconds, 0 or more");
  }
  const auto kind = kKinds.find(parts[1]);
  if (kind == kKinds.end()) return fail("KIND must be land, return, hold, resume or abort");
  c.kind = kind->second;
  if (parts.size() == 3) {
    try {
      std::size_t used = 0;
      const long id = std::stol(parts[2], &used);
      if (used != parts[2].size() || id < 1 || id > 65535) return fail("ID must be an agent id");
      c.target = static_cast<types::AgentId>(id);
    } catch (const std::exception&) {
      return fail("ID must be an agent id");
    }
  }
  return c;
}

}  // namespace swarm::gs
