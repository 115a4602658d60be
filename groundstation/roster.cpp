// Roster bookkeeping, --until conditions and the roster table.
#include "roster.hpp"

#include <cstdio>
#include <sstream>

#include "swarm/app/json.hpp"

namespace swarm::gs {
namespace {

bool ParseNumber(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && *out >= 0.0;
}

}  // namespace

std::optional<std::vector<UntilClause>> ParseUntil(const std::string& text, std::string* error) {
  std::vector<UntilClause> out;
  std::stringstream ss(text);
  std::string clause;
  while (std::getline(ss, clause, ',')) {
    UntilClause c;
    const auto ge = clause.find(">=");
    if (clause == "all-discovered") {
      c.kind = UntilClause::Kind::kAllDiscovered;
    } else if (clause == "mission-complete") {
      c.kind = UntilClause::Kind::kMissionComplete;
    } else if (ge != std::string::npos) {
      const std::string name = clause.substr(0, ge);
      if (name == "discovered") {
        c.kind = UntilClause::Kind::kDiscoveredAtLeast;
      } else if (name == "lost") {
        c.kind = UntilClause::Kind::kLostAtLeast;
      } else if (name == "elapsed") {
        c.kind = UntilClause::Kind::kElapsedAtLeast;
      } else {
        *error = "--until: unknown quantity '" + name + "' (discovered, lost, elapsed)";
        return std::nullopt;
      }
      if (!ParseNumber(clause.substr(ge + 2), &c.value)) {
        *error = "--until: '" + clause + "' needs a non-negative number after >=";
        return std::nullopt;
      }
    } else {
      *error = "--until: cannot read '" + clause +
               "' (all-discovered, mission-complete, discovered>=N, lost>=N, elapsed>=SECONDS)";
      return std::nullopt;
    }
    out.push_back(c);
  }
  if (out.empty()) {
    *error = "--until: empty condition";
    return std::nullopt;
  }
  return out;
}

Roster::Roster(const mission::Scenario& scenario, const coordination::MembershipParams& params)
    : scenario_(scenario), membership_(params) {}

void Roster::OnState(const types::AgentState& s,
                     double now_s,
                     std::vector<coordination::MemberEvent>* events) {
  // Keep the state only if the membership accepted the sample (not stale).
  if (membership_.OnHeard(s.agent_id, s.incarnation, s.seq, s.mode == types::Mode::kFailed, now_s,
                          events)) {
    last_[s.agent_id] = s;
  }
}

void Roster::OnTransportLost(types::AgentId id,
                             double now_s,
                             std::vector<coordination::MemberEvent>* events) {
  membership_.OnTransportLost(id, now_s, events);
}

void Roster::Tick(double now_s, std::vector<coordination::MemberEvent>* events) {
  membership_.Tick(now_s, events);
}

std::size_t Roster::lost() const {
  return membership_.members().size() - membership_.CountActive();
}

bool Roster::Holds(const std::vector<UntilClause>& until,
                   double elapsed_s,
                   bool mission_complete) const {
  for (const auto& c : until) {
    switch (c.kind) {
      case UntilClause::Kind::kMissionComplete:
        if (!mission_complete) return false;
        break;
      case UntilClause::Kind::kAllDiscovered: {
        for (const auto& a : scenario_.agents) {
          if (membership_.members().count(a.id) == 0) return false;
        }
        break;
      }
      case UntilClause::Kind::kDiscoveredAtLeast:
        if (static_cast<double>(discovered()) < c.value) return false;
        break;
      case UntilClause::Kind::kLostAtLeast:
        if (static_cast<double>(lost()) < c.value) return false;
        break;
      case UntilClause::Kind::kElapsedAtLeast:
        if (elapsed_s < c.value) return false;
        break;
    }
  }
  return true;
}

std::string Roster::Render(double now_s, double elapsed_s, const char* title) const {
  std::ostringstream os;
  char line[200];
  std::snprintf(line, sizeof(line), "--- %s at %.1f s: %zu/%zu discovered, %zu active, %zu lost\n",
                title, elapsed_s, discovered(), expected(), membership_.CountActive(), lost());
  os << line;
  std::snprintf(line, sizeof(line), "  %2s  %-6s  %-14s  %8s  %8s  %8s  %7s  %s\n", "id", "role",
                "mode", "x_m", "y_m", "z_m", "heard_s", "status");
  os << line;
  for (const auto& spec : scenario_.agents) {
    const auto m = membership_.members().find(spec.id);
    if (m == membership_.members().end()) {
      std::snprintf(line, sizeof(line), "  %2u  %-6s  %-14s  %8s  %8s  %8s  %7s  %s\n", spec.id,
                    types::ToString(spec.role), "-", "-", "-", "-", "never", "unseen");
      os << line;
      continue;
    }
    const types::AgentState& s = last_.at(spec.id);
    std::snprintf(line, sizeof(line), "  %2u  %-6s  %-14s  %8.1f  %8.1f  %8.1f  %7.2f  %s\n",
                  spec.id, types::ToString(s.role), types::ToString(s.mode), s.p_W.x(), s.p_W.y(),
                  s.p_W.z(), now_s - m->second.last_heard_s,
                  coordination::ToString(m->second.status));
    os << line;
  }
  return os.str();
}

nlohmann::json Roster::ToJson(double now_s) const {
  nlohmann::json agents = nlohmann::json::array();
  for (const auto& spec : scenario_.agents) {
    nlohmann::json a = {{"id", spec.id}, {"role", types::ToString(spec.role)}};
    const auto m = membership_.members().find(spec.id);
    if (m == membership_.members().end()) {
      a["status"] = "unseen";
    } else {
      const auto& info = m->second;
      a["status"] = coordination::ToString(info.status);
      a["samples"] = info.samples;
      a["missed"] = info.missed;
      a["stale"] = info.stale;
      a["silent_s"] = now_s - info.last_heard_s;
      a["last_state"] = app::ToJson(last_.at(spec.id));
    }
    agents.push_back(a);
  }
  return agents;
}

}  // namespace swarm::gs
