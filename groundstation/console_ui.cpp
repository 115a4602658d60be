#include "console_ui.hpp"

#include <curses.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>

#include "map_view.hpp"

namespace swarm::gs {

namespace {

enum Pair : short {
  kHeader = 1,
  kGood,
  kWarn,
  kAlarm,
  kCovered,
  kUncovered,
  kBoundary,
  kTrack,
  kAgentPair,
  kLeaderPair,
  kDown,
  kReportPair,
  kRescuedPair,
  kSightingPair,
  kCollectionPair,
  kSelected,
};

attr_t Pair(short p) { return has_colors() ? static_cast<attr_t>(COLOR_PAIR(p)) : A_NORMAL; }

attr_t StyleAttr(MapStyle s) {
  switch (s) {
    case MapStyle::kOutside:
      return A_DIM;
    case MapStyle::kUncovered:
      return Pair(kUncovered);
    case MapStyle::kCovered:
      return Pair(kCovered);
    case MapStyle::kBoundary:
      return Pair(kBoundary) | A_BOLD;
    case MapStyle::kTrack:
      return Pair(kTrack);
    case MapStyle::kBase:
      return A_BOLD | A_REVERSE;
    case MapStyle::kCollection:
      return Pair(kCollectionPair) | A_BOLD;
    case MapStyle::kSighting:
      return Pair(kSightingPair) | A_BOLD;
    case MapStyle::kReport:
      return Pair(kReportPair) | A_BOLD;
    case MapStyle::kRescued:
      return Pair(kRescuedPair) | A_BOLD;
    case MapStyle::kAgent:
      return Pair(kAgentPair) | A_BOLD;
    case MapStyle::kLeader:
      return Pair(kLeaderPair) | A_BOLD;
    case MapStyle::kAgentDown:
      return Pair(kDown) | A_BOLD;
    case MapStyle::kLabel:
      return Pair(kAgentPair);
  }
  return A_NORMAL;
}

attr_t SeverityAttr(types::Severity s) {
  switch (s) {
    case types::Severity::kInfo:
      return A_NORMAL;
    case types::Severity::kWarning:
      return Pair(kWarn) | A_BOLD;
    case types::Severity::kAlarm:
      return Pair(kAlarm) | A_BOLD;
  }
  return A_NORMAL;
}

void Put(int row, int col, const std::string& text, int max_cols, attr_t attr = A_NORMAL) {
  if (max_cols <= 0) return;
  attron(attr);
  mvaddnstr(row, col, text.c_str(), max_cols);
  attroff(attr);
}

std::string Fmt(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

std::string Join(const std::vector<types::AgentId>& ids) {
  std::string s;
  for (auto id : ids) s += (s.empty() ? "" : ",") + std::to_string(id);
  return s;
}

std::string Bar(double f, int width) {
  if (f < 0.0) return std::string(static_cast<size_t>(width + 7), ' ');
  const int full = static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * width));
  return "[" + std::string(static_cast<size_t>(full), '#') +
         std::string(static_cast<size_t>(width - full), '-') + "]" +
         Fmt("%4.0f%%", 100.0 * std::clamp(f, 0.0, 1.0));
}

constexpr const char* kHelp =
    "s start  h hold  r resume  a abort  b base  l land  t re-task  f fault  o load  "
    "spc select  * all  q quit";
constexpr const char* kReplayHelp = "+ faster  - slower  p pause  q quit";

}  // namespace

std::optional<types::Region> ParseRectangle(const std::string& text) {
  std::istringstream in(text);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string extra;
  if (!(in >> x0 >> y0 >> x1 >> y1) || (in >> extra)) return std::nullopt;
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1) ||
      x0 == x1 || y0 == y1) {
    return std::nullopt;
  }
  const double lx = std::min(x0, x1), hx = std::max(x0, x1);
  const double ly = std::min(y0, y1), hy = std::max(y0, y1);
  types::Region r;
  r.vertices_W = {{lx, ly}, {hx, ly}, {hx, hy}, {lx, hy}};
  return r;
}

std::optional<types::FaultCommand> ParseFault(const std::string& text,
                                              types::AgentId target,
                                              double now_s,
                                              std::string* error) {
  std::istringstream in(text);
  std::string kind, extra;
  int index = 0;
  double magnitude = 0, start_in = 0, duration = 0;
  if (!(in >> kind >> index >> magnitude >> start_in >> duration) || (in >> extra)) {
    *error = "expected: KIND INDEX MAGNITUDE START_IN_S DURATION_S, e.g. \"motor 2 0 5 30\"";
    return std::nullopt;
  }
  types::FaultCommand f;
  bool known = false;
  for (int k = 0; k <= static_cast<int>(types::FaultKind::kCrash); ++k) {
    if (kind == types::ToString(static_cast<types::FaultKind>(k))) {
      f.kind = static_cast<types::FaultKind>(k);
      known = true;
    }
  }
  if (!known) {
    *error = "kind \"" + kind + "\": one of motor, battery_drain, sensor_noise, comms_mute, crash";
    return std::nullopt;
  }
  if (index < 0 || index > 3) {
    *error = "index " + std::to_string(index) + ": a motor 0-3";
    return std::nullopt;
  }
  if (!std::isfinite(magnitude) || magnitude < 0.0 || !std::isfinite(start_in) || start_in < 0 ||
      !std::isfinite(duration)) {
    *error = "magnitude and start must be finite and >= 0";
    return std::nullopt;
  }
  f.target_id = target;
  f.index = static_cast<std::uint16_t>(index);
  f.magnitude = magnitude;
  f.start_mission_s = now_s + start_in;
  f.duration_s = duration;
  return f;
}

ConsoleUi::ConsoleUi() {
  initscr();
  cbreak();
  noecho();
  nodelay(stdscr, TRUE);
  keypad(stdscr, TRUE);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(kHeader, COLOR_BLACK, COLOR_CYAN);
    init_pair(kGood, COLOR_GREEN, -1);
    init_pair(kWarn, COLOR_YELLOW, -1);
    init_pair(kAlarm, COLOR_RED, -1);
    init_pair(kCovered, COLOR_GREEN, -1);
    init_pair(kUncovered, COLOR_WHITE, -1);
    init_pair(kBoundary, COLOR_WHITE, -1);
    init_pair(kTrack, COLOR_BLUE, -1);
    init_pair(kAgentPair, COLOR_CYAN, -1);
    init_pair(kLeaderPair, COLOR_MAGENTA, -1);
    init_pair(kDown, COLOR_RED, -1);
    init_pair(kReportPair, COLOR_RED, -1);
    init_pair(kRescuedPair, COLOR_GREEN, -1);
    init_pair(kSightingPair, COLOR_YELLOW, -1);
    init_pair(kCollectionPair, COLOR_CYAN, -1);
    init_pair(kSelected, COLOR_BLACK, COLOR_WHITE);
  }
}

ConsoleUi::~ConsoleUi() { endwin(); }

std::vector<types::AgentId> ConsoleUi::Targets(const ConsoleModel& model, bool all_if_none) const {
  if (!selected_.empty()) return {selected_.begin(), selected_.end()};
  if (all_if_none) return {};  // everyone
  const auto& agents = model.scenario().agents;
  if (cursor_ >= 0 && cursor_ < static_cast<int>(agents.size())) {
    return {agents[static_cast<size_t>(cursor_)].id};
  }
  return {};
}

void ConsoleUi::Ask(OperatorAction a, const std::string& question) {
  pending_ = std::move(a);
  question_ = question + " [y/N] ";
  prompt_ = Prompt::kConfirm;
}

void ConsoleUi::AskText(OperatorAction a, const std::string& question) {
  pending_ = std::move(a);
  question_ = question;
  text_.clear();
  prompt_ = Prompt::kText;
}

void ConsoleUi::TextDone(const ConsoleModel& model) {
  OperatorAction a = pending_;
  prompt_ = Prompt::kNone;
  if (a.kind == OperatorAction::Kind::kLoadScenario) {
    a.path = text_;
    if (a.path.empty()) return;
    Ask(a, "Load and validate scenario " + a.path + "?");
  } else if (a.kind == OperatorAction::Kind::kFault) {
    std::string error;
    const auto f = ParseFault(text_, a.fault.target_id, model.mission_time_s(), &error);
    if (!f) {
      notice_ = "fault not sent: " + error;
      return;
    }
    a.fault = *f;
    a.label = std::string(types::ToString(f->kind)) + " fault " + std::to_string(f->target_id);
    Ask(a, Fmt("Inject %s (index %u, magnitude %g) into agent %u at t=%.0f s for %g s?",
               types::ToString(f->kind), f->index, f->magnitude, f->target_id, f->start_mission_s,
               f->duration_s));
  } else {  // re-task
    const auto r = ParseRectangle(text_);
    if (!r) {
      notice_ = "re-task not sent: expected four numbers x0 y0 x1 y1 (m), a non-empty rectangle";
      return;
    }
    a.region = *r;
    Ask(a, "Re-task agent(s) " + Join(a.targets) + " to [" + text_ + "]?");
  }
}

void ConsoleUi::Key(int ch,
                    const ConsoleModel& model,
                    const UiStatus& status,
                    std::vector<OperatorAction>* out) {
  if (prompt_ == Prompt::kConfirm) {
    prompt_ = Prompt::kNone;
    if (ch == 'y' || ch == 'Y') {
      out->push_back(pending_);
    } else {
      notice_ = "cancelled";
    }
    return;
  }
  if (prompt_ == Prompt::kText) {
    if (ch == 27) {
      prompt_ = Prompt::kNone;
      notice_ = "cancelled";
    } else if (ch == '\n' || ch == '\r' || ch == KEY_ENTER) {
      TextDone(model);
    } else if (ch == KEY_BACKSPACE || ch == 127 || ch == 8) {
      if (!text_.empty()) text_.pop_back();
    } else if (ch >= 32 && ch < 127 && text_.size() < 200) {
      text_ += static_cast<char>(ch);
    }
    return;
  }
  notice_.clear();
  const int n = static_cast<int>(model.scenario().agents.size());
  using K = types::CommandKind;
  auto command = [&](K kind, std::vector<types::AgentId> targets, const std::string& label) {
    OperatorAction a;
    a.kind = OperatorAction::Kind::kCommand;
    a.command = kind;
    a.targets = std::move(targets);
    a.label = label;
    return a;
  };
  auto who = [&](const std::vector<types::AgentId>& t) {
    return t.empty() ? std::string("all") : Join(t);
  };
  if (status.replay) {
    OperatorAction a;
    switch (ch) {
      case '+':
      case '=':
        a.kind = OperatorAction::Kind::kReplaySpeed;
        a.factor = 2.0;
        out->push_back(a);
        return;
      case '-':
        a.kind = OperatorAction::Kind::kReplaySpeed;
        a.factor = 0.5;
        out->push_back(a);
        return;
      case 'p':
      case ' ':
        a.kind = OperatorAction::Kind::kReplayPause;
        out->push_back(a);
        return;
      case 'q':
        a.kind = OperatorAction::Kind::kQuit;
        out->push_back(a);
        return;
      default:
        break;
    }
  }
  switch (ch) {
    case KEY_UP:
    case 'k':
      cursor_ = std::max(0, cursor_ - 1);
      return;
    case KEY_DOWN:
    case 'j':
      cursor_ = std::min(n - 1, cursor_ + 1);
      return;
    case ' ': {
      if (cursor_ < 0 || cursor_ >= n || status.replay) return;
      const auto id = model.scenario().agents[static_cast<size_t>(cursor_)].id;
      if (!selected_.erase(id)) selected_.insert(id);
      return;
    }
    case '*':
      if (selected_.size() == static_cast<size_t>(n)) {
        selected_.clear();
      } else {
        for (const auto& a : model.scenario().agents) selected_.insert(a.id);
      }
      return;
    case 'q': {
      OperatorAction a;
      a.kind = OperatorAction::Kind::kQuit;
      Ask(a, "Quit the console? The agents fly on.");
      return;
    }
    default:
      break;
  }
  if (status.replay) {
    notice_ = "a replay takes no commands";
    return;
  }
  switch (ch) {
    case 's':
      if (status.started) {
        notice_ = "the mission has started";
        return;
      }
      Ask(command(K::kStart, {}, "start"),
          Fmt("Start the mission for all %d agents (mission time 0 in 2 s)?", n));
      return;
    case 'h': {
      const auto t = Targets(model, true);
      Ask(command(K::kPause, t, "hold " + who(t)), "Hold " + who(t) + " (hover in place)?");
      return;
    }
    case 'r': {
      const auto t = Targets(model, true);
      Ask(command(K::kResume, t, "resume " + who(t)), "Resume " + who(t) + "?");
      return;
    }
    case 'a':
      Ask(command(K::kAbort, {}, "abort"),
          "ABORT the mission: every agent returns to base and lands?");
      return;
    case 'b': {
      const auto t = Targets(model, false);
      if (t.empty()) return;
      Ask(command(K::kReturnToBase, t, "return to base " + who(t)),
          "Return agent(s) " + who(t) + " to base (they stand down)?");
      return;
    }
    case 'l': {
      const auto t = Targets(model, false);
      if (t.empty()) return;
      Ask(command(K::kLand, t, "land " + who(t)),
          "Land agent(s) " + who(t) + " where they are (they stand down)?");
      return;
    }
    case 't': {
      const auto t = Targets(model, false);
      if (t.empty()) return;
      AskText(command(K::kRetask, t, "re-task " + who(t)),
              "re-task " + who(t) + " to the rectangle x0 y0 x1 y1 (m), Esc cancels: ");
      return;
    }
    case 'f': {
      if (!status.faults_allowed) {
        notice_ =
            "fault injection is off for this mission (scenario fault_injection: true, or "
            "--allow-faults)";
        return;
      }
      const auto t = Targets(model, false);
      if (t.size() != 1) {
        notice_ = "a fault goes to one agent: select one (or none, for the cursor's)";
        return;
      }
      OperatorAction a;
      a.kind = OperatorAction::Kind::kFault;
      a.fault.target_id = t[0];
      AskText(a, "fault for agent " + std::to_string(t[0]) +
                     ": KIND INDEX MAGNITUDE START_IN_S DURATION_S (e.g. motor 2 0 5 30): ");
      return;
    }
    case 'o': {
      OperatorAction a;
      a.kind = OperatorAction::Kind::kLoadScenario;
      AskText(a, "scenario file to load and validate: ");
      return;
    }
    default:
      return;
  }
}

std::vector<OperatorAction> ConsoleUi::PollKeys(const ConsoleModel& model, const UiStatus& status) {
  std::vector<OperatorAction> out;
  for (int ch = getch(); ch != ERR; ch = getch()) Key(ch, model, status, &out);
  return out;
}

void ConsoleUi::DrawRoster(const ConsoleModel& model, double now_s, int top, int rows, int cols) {
  Put(top, 0,
      "   id role   mode             x_m     y_m   alt_m  m/s  batt   volt   link  task    "
      "           progress",
      cols, A_BOLD | A_UNDERLINE);
  const auto all = model.Rows(now_s);
  // Keep the cursor's row in view.
  const int shown = std::max(0, rows - 1);
  const int first =
      std::clamp(cursor_ - shown + 1, 0, std::max(0, static_cast<int>(all.size()) - shown));
  for (int k = 0; k < shown && first + k < static_cast<int>(all.size()); ++k) {
    const RosterRow& r = all[static_cast<size_t>(first + k)];
    const int line = top + 1 + k;
    const bool sel = selected_.count(r.id) > 0;
    const std::string mark = std::string(first + k == cursor_ ? ">" : " ") + (sel ? "*" : " ");
    std::string text;
    if (!r.heard) {
      text = Fmt("%s %2u %-6s %-14s %s", mark.c_str(), r.id, types::ToString(r.role), "-",
                 "never heard");
    } else {
      const auto& s = r.state;
      text = Fmt("%s %2u %-6s %-14s %7.1f %7.1f %7.1f %4.1f %4.0f%% %5.2fV %5.1fs%s %-16s %s",
                 mark.c_str(), r.id, types::ToString(r.role), types::ToString(s.mode), s.p_W.x(),
                 s.p_W.y(), s.p_W.z(), r.speed_m_s, 100.0 * s.battery_soc, s.battery_voltage_v,
                 r.link_age_s, r.leader ? "L" : " ", r.task.substr(0, 16).c_str(),
                 Bar(r.progress, 10).c_str());
    }
    attr_t attr = A_NORMAL;
    if (!r.heard) attr = A_DIM;
    if (r.heard &&
        (r.status == coordination::MemberStatus::kLost ||
         r.status == coordination::MemberStatus::kFailed || r.state.mode == types::Mode::kFailed)) {
      attr = Pair(kAlarm) | A_BOLD;
    } else if (r.heard && (r.status == coordination::MemberStatus::kSuspected ||
                           r.state.battery_soc < 0.25 || r.state.mode == types::Mode::kHold)) {
      attr = Pair(kWarn);
    }
    if (r.leader) attr |= A_BOLD;
    if (first + k == cursor_) attr |= A_REVERSE;
    move(line, 0);
    clrtoeol();
    Put(line, 0, text, cols, attr);
  }
}

void ConsoleUi::DrawMap(
    const ConsoleModel& model, double now_s, int top, int left, int rows, int cols) {
  if (rows < 5 || cols < 12) return;
  const MapImage img = RenderMap(model, cols, rows - 1, now_s);
  Put(top, left,
      Fmt("map  %.0f m/col  B base  > agent  X report  + rescued  ? sighting  O collection",
          img.m_per_col),
      cols, A_BOLD);
  for (int r = 0; r < img.height; ++r) {
    for (int c = 0; c < img.width; ++c) {
      const MapCell& cell = img.at(c, r);
      const attr_t a = StyleAttr(cell.style);
      attron(a);
      mvaddch(top + 1 + r, left + c, static_cast<chtype>(cell.glyph));
      attroff(a);
    }
  }
}

void ConsoleUi::DrawFeed(const ConsoleModel& model, int top, int left, int rows, int cols) {
  if (rows < 3 || cols < 10) return;
  // Commands: the last few, with their outcome.
  const int cmd_rows = std::min(5, rows / 3);
  Put(top, left, "commands", cols, A_BOLD);
  int line = top + 1;
  const auto& commands = model.commands();
  int k = 0;
  for (auto it = commands.rbegin(); it != commands.rend() && k < cmd_rows; ++it, ++k) {
    const TrackedCommand& c = it->second;
    const Outcome o = c.Overall();
    int done = 0;
    std::string why;
    for (const auto& [id, a] : c.targets) {
      done += a.outcome == Outcome::kDone;
      if ((a.outcome == Outcome::kFailed || a.outcome == Outcome::kTimedOut) && why.empty()) {
        why = " (" + std::to_string(id) + ": " + a.reason + ")";
      }
    }
    const attr_t attr = o == Outcome::kDone      ? Pair(kGood)
                        : o == Outcome::kPending ? A_NORMAL
                                                 : Pair(kAlarm) | A_BOLD;
    Put(line++, left,
        Fmt("%-22s %-9s %d/%zu%s", c.label.substr(0, 22).c_str(), ToString(o), done,
            c.targets.size(), why.c_str()),
        cols, attr);
  }
  line = top + 2 + cmd_rows;
  Put(line++, left, Fmt("alerts (%zu)", model.alerts().size()), cols, A_BOLD);
  // Alerts, newest first.
  const auto& alerts = model.alerts();
  for (auto it = alerts.rbegin(); it != alerts.rend() && line < top + rows; ++it) {
    const std::string t =
        std::isfinite(it->mission_time_s) ? Fmt("%6.1f", it->mission_time_s) : "     -";
    Put(line++, left, t + " " + it->text, cols, SeverityAttr(it->severity));
  }
}

void ConsoleUi::Draw(const ConsoleModel& model, double now_s, const UiStatus& status) {
  int H = 0, W = 0;
  getmaxyx(stdscr, H, W);
  erase();
  if (H < 20 || W < 80) {
    Put(0, 0, Fmt("terminal %dx%d: the console needs at least 80x20", W, H), W, A_BOLD);
    refresh();
    return;
  }
  const auto& tr = model.tracker();
  const mission::Scenario& sc = model.scenario();
  std::string clock = status.started ? Fmt("mission %7.1f s", model.mission_time_s())
                                     : std::string("waiting for start");
  std::string header =
      Fmt(" swarmsar ground station | %s | %s | %s | leader %u term %u ", sc.name.c_str(),
          status.source.c_str(), clock.c_str(), tr.leader(), tr.term());
  header.resize(static_cast<size_t>(W), ' ');
  Put(0, 0, header, W, Pair(kHeader) | A_BOLD);
  const auto live = model.LiveAgents();
  Put(1, 0,
      Fmt(" coverage %5.1f %%   survivors found %d  confirmed %d  rescued %d  (of %zu; "
          "%zu sightings)   agents alive %zu/%zu   rejected samples %llu",
          100.0 * tr.coverage(), tr.SurvivorsReported(), tr.TrueSurvivorsFound(),
          tr.SurvivorsRescued(), sc.survivors.size(), model.sightings().size(), live.size(),
          sc.agents.size(), static_cast<unsigned long long>(model.RejectedTotal())),
      W, model.RejectedTotal() > 0 ? Pair(kWarn) | A_BOLD : A_BOLD);
  const int roster_rows = std::min(static_cast<int>(sc.agents.size()) + 1, std::max(4, H / 3));
  DrawRoster(model, now_s, 2, roster_rows, W);
  const int body_top = 2 + roster_rows + 1;
  const int body_rows = H - body_top - 2;
  const int map_cols = std::max(40, W * 3 / 5);
  DrawMap(model, now_s, body_top, 0, body_rows, map_cols - 1);
  DrawFeed(model, body_top, map_cols + 1, body_rows, W - map_cols - 1);
  // The prompt line and the key help.
  std::string prompt;
  attr_t prompt_attr = A_BOLD;
  if (prompt_ == Prompt::kConfirm) {
    prompt = question_;
    prompt_attr = Pair(kWarn) | A_BOLD;
  } else if (prompt_ == Prompt::kText) {
    prompt = question_ + text_ + "_";
    prompt_attr = Pair(kWarn) | A_BOLD;
  } else if (!notice_.empty()) {
    prompt = notice_;
  } else {
    prompt = status.banner;
    prompt_attr = Pair(kGood) | A_BOLD;
  }
  Put(H - 2, 0, prompt, W, prompt_attr);
  Put(H - 1, 0, status.replay ? kReplayHelp : kHelp, W, A_DIM);
  refresh();
}

}  // namespace swarm::gs
