// The console's command bus: see command_bus.hpp.
#include "command_bus.hpp"

#include <spdlog/spdlog.h>

#include "swarm/app/json.hpp"
#include "swarm/app/process.hpp"

namespace swarm::gs {

using nlohmann::json;
namespace topics = comms::topics;

CommandBus::CommandBus(
    comms::Node* node, std::ofstream* log, double t0, bool faults, std::string* error)
    : log_(log), t0_(t0) {
  command_w_ = comms::Writer<topics::Command>::Create(node, error);
  // Under DDS-Security, publishing swarm/fault is a grant of its own (swarm_pki
  // --allow-faults): without it the console sends no faults.
  if (command_w_ && (faults || node->config().security_dir.empty())) {
    std::string fault_error;
    fault_w_ = comms::Writer<topics::Fault>::Create(node, &fault_error);
    if (!fault_w_ && node->config().security_dir.empty()) {
      *error = fault_error;
      error_free_ = false;
    } else if (!fault_w_) {
      spdlog::info("no permission to publish swarm/fault: the console sends no faults");
    }
  }
  next_id_ = static_cast<std::uint64_t>(app::WallNowNs() / 1000000) << 16;
}

std::uint64_t CommandBus::Send(types::MissionCommand c,
                               const std::vector<types::AgentId>& targets,
                               const std::string& label,
                               const std::vector<types::AgentId>& expect,
                               ConsoleModel* model,
                               double now_s) {
  c.command_id = ++next_id_;
  Pending p;
  p.label = label;
  if (targets.empty()) {
    c.target_id = types::kNoAgent;
    p.commands.push_back(c);
  } else {
    for (auto t : targets) {
      c.target_id = t;
      p.commands.push_back(c);
    }
  }
  p.forever = c.kind == types::CommandKind::kStart;
  Write(p);
  p.next_s = now_s + (p.forever ? 2.0 : 1.0);
  model->CommandSent(c.command_id, label, expect, now_s);
  *log_ << json{{"t_s", now_s - t0_},         {"kind", "command"},
                {"command_id", c.command_id}, {"label", label},
                {"targets", expect},          {"command", app::ToJson(p.commands.front())}}
               .dump()
        << "\n";
  spdlog::info("command {} sent: {}", c.command_id, label);
  pending_[c.command_id] = std::move(p);
  return c.command_id;
}

std::uint64_t CommandBus::SendFault(types::FaultCommand f,
                                    const std::string& label,
                                    ConsoleModel* model,
                                    double now_s) {
  f.fault_id = ++next_id_;
  if (!fault_w_) return 0;  // not permitted (the console does not offer it then)
  fault_w_->Write(f);       // reliable; a fault is not repeated (it acts once)
  model->CommandSent(f.fault_id, label, {f.target_id}, now_s);
  *log_ << json{{"t_s", now_s - t0_}, {"kind", "command"},        {"command_id", f.fault_id},
                {"label", label},     {"targets", {f.target_id}}, {"fault", app::ToJson(f)}}
               .dump()
        << "\n";
  spdlog::info("fault {} sent: {}", f.fault_id, label);
  return f.fault_id;
}

void CommandBus::Tick(const ConsoleModel& model, double now_s) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    Pending& p = it->second;
    const auto c = model.commands().find(it->first);
    const bool open = c != model.commands().end() && c->second.Overall() == Outcome::kPending;
    if (!p.forever && !open) {
      it = pending_.erase(it);
      continue;
    }
    if (now_s >= p.next_s) {
      Write(p);
      p.next_s = now_s + (p.forever ? 2.0 : 1.0);
    }
    ++it;
  }
}

void CommandBus::Write(const Pending& p) {
  for (const auto& c : p.commands) command_w_->Write(c);
}

}  // namespace swarm::gs
