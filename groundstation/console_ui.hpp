// The operator console's terminal front end (curses; works over SSH): header and mission
// panel, roster, map, alert feed, command outcomes, and one-key commands with confirmation.
// It paints the ConsoleModel and turns keys into OperatorActions; the ground station carries
// them out.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "console_model.hpp"

namespace swarm::gs {

struct OperatorAction {
  enum class Kind : std::uint8_t {
    kCommand,       ///< a MissionCommand to `targets` (empty: everyone)
    kFault,         ///< `fault` to its target
    kLoadScenario,  ///< validate (and adopt, before the start) the scenario at `path`
    kQuit,
    kReplaySpeed,  ///< multiply the replay speed by `factor`
    kReplayPause,  ///< pause or resume the replay
  };
  Kind kind = Kind::kCommand;
  types::CommandKind command = types::CommandKind::kStart;
  std::vector<types::AgentId> targets;
  types::Region region;
  types::FaultCommand fault;
  std::string path;
  double factor = 1.0;
  std::string label;  ///< how the console names it, e.g. "hold all"
};

/// What the console shows beside the model.
struct UiStatus {
  std::string source = "LIVE";  ///< or e.g. "REPLAY x4"
  bool replay = false;
  bool started = false;         ///< the mission clock runs
  bool faults_allowed = false;  ///< the mission allows fault injection
  std::string banner;           ///< e.g. "mission complete; report: RUN/report.html"
};

/// Parses "x0 y0 x1 y1" into a rectangle region (counter-clockwise); nullopt on bad input.
std::optional<types::Region> ParseRectangle(const std::string& text);
/// Parses "KIND INDEX MAGNITUDE START_IN_S DURATION_S" (start relative to mission time now_s)
/// into a fault for `target`; nullopt with *error on bad input.
std::optional<types::FaultCommand> ParseFault(const std::string& text,
                                              types::AgentId target,
                                              double now_s,
                                              std::string* error);

class ConsoleUi {
 public:
  ConsoleUi();
  ~ConsoleUi();
  ConsoleUi(const ConsoleUi&) = delete;
  ConsoleUi& operator=(const ConsoleUi&) = delete;

  void Draw(const ConsoleModel& model, double now_s, const UiStatus& status);
  /// Reads the keys waiting (never blocks); @returns the actions the operator confirmed.
  std::vector<OperatorAction> PollKeys(const ConsoleModel& model, const UiStatus& status);
  /// A one-line message in the prompt line until the next key.
  void Notice(const std::string& text) { notice_ = text; }

 private:
  enum class Prompt : std::uint8_t { kNone, kConfirm, kText };
  void Key(int ch,
           const ConsoleModel& model,
           const UiStatus& status,
           std::vector<OperatorAction>* out);
  void Ask(OperatorAction a, const std::string& question);
  void AskText(OperatorAction a, const std::string& question);
  void TextDone(const ConsoleModel& model);
  std::vector<types::AgentId> Targets(const ConsoleModel& model, bool all_if_none) const;
  void DrawRoster(const ConsoleModel& model, double now_s, int top, int rows, int cols);
  void DrawMap(const ConsoleModel& model, double now_s, int top, int left, int rows, int cols);
  void DrawFeed(const ConsoleModel& model, int top, int left, int rows, int cols);

  int cursor_ = 0;
  std::set<types::AgentId> selected_;
  Prompt prompt_ = Prompt::kNone;
  OperatorAction pending_;
  std::string question_;
  std::string text_;
  std::string notice_;
};

}  // namespace swarm::gs
