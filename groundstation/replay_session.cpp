// A recorded run played back: see replay_session.hpp.
#include "replay_session.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "console_ui.hpp"
#include "report.hpp"
#include "swarm/app/process.hpp"

namespace swarm::gs {

using nlohmann::json;

ReplaySession::ReplaySession(const mission::Scenario& scenario, ReplayPlan plan)
    : scenario_(scenario),
      plan_(std::move(plan)),
      model_(scenario, plan_.membership, plan_.command_timeout_s) {}

bool ReplaySession::Open(std::string* error) { return reader_.Open(plan_.log_path, error); }

void ReplaySession::Feed(const json& rec) {
  ++records_;
  if (FeedRecord(rec, &model_)) {
    ++used_;
    end_s_ = std::max(end_s_, model_.tracker().last_time_s());
  }
}

std::string ReplaySession::WriteOutputs(bool quiet) {
  const json summary = {{"scenario", scenario_.name},
                        {"source", scenario_.source},
                        {"reason", "replay"},
                        {"replay_of", plan_.log_path},
                        {"log_lines", reader_.lines()},
                        {"records_used", used_},
                        {"records_unreadable", reader_.unreadable()},
                        {"rejected_samples", model_.rejected()},
                        {"mission", MissionJson(scenario_, model_.tracker(), end_s_)}};
  std::ofstream(plan_.out_dir + "/summary.json") << summary.dump(2) << "\n";
  const std::string report = plan_.out_dir + "/report.html";
  std::string err;
  if (!WriteReport(scenario_, model_.tracker(), plan_.log_path, summary, report, &err)) {
    if (!quiet) std::cerr << "report not written: " << err << "\n";
    return std::string("report not written: ") + err;
  }
  return report;
}

int ReplaySession::RunHeadless() {
  json rec;
  while (reader_.Next(&rec)) Feed(rec);
  const std::string report = WriteOutputs(false);
  std::cout << "replayed " << used_ << " records of " << reader_.lines() << " lines ("
            << reader_.unreadable() << " unreadable); mission "
            << (model_.tracker().MissionComplete() ? "complete" : "not complete")
            << "; report: " << report << std::endl;
  return app::kExitOk;
}

int ReplaySession::RunInConsole() {
  ConsoleUi ui;
  UiStatus status;
  status.replay = true;
  status.started = true;
  double speed = plan_.speed;
  bool paused = false, finished = false;
  double replay_t = 0.0;  // recorded console time reached
  double last_wall = app::MonotonicNowS(), next_draw = 0.0;
  json next;
  bool have_next = reader_.Next(&next);
  if (have_next) replay_t = next["t_s"].get<double>();
  while (!app::StopRequested()) {
    const double wall = app::MonotonicNowS();
    if (!paused && !finished) replay_t += (wall - last_wall) * speed;
    last_wall = wall;
    for (; have_next && next["t_s"].get<double>() <= replay_t; have_next = reader_.Next(&next)) {
      Feed(next);
    }
    if (!have_next && !finished) {
      finished = true;
      status.banner = "replay finished; report: " + WriteOutputs(true);
    }
    char src[64];
    std::snprintf(src, sizeof(src), "REPLAY x%g%s", speed, paused ? " (paused)" : "");
    status.source = src;
    bool quit = false;
    for (const auto& a : ui.PollKeys(model_, status)) {
      using K = OperatorAction::Kind;
      if (a.kind == K::kQuit) quit = true;
      if (a.kind == K::kReplayPause) paused = !paused;
      if (a.kind == K::kReplaySpeed) speed = std::clamp(speed * a.factor, 0.125, 1024.0);
      next_draw = 0.0;
    }
    if (quit) break;
    if (wall >= next_draw) {
      ui.Draw(model_, replay_t, status);
      next_draw = wall + 0.2;
    }
    app::SleepUntil(wall + 0.02);
  }
  if (!finished) WriteOutputs(true);
  return app::kExitOk;
}

}  // namespace swarm::gs
