// Supervising a launch's children, reporting their ends: see supervise.hpp.
#include "supervise.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "swarm/app/process.hpp"

namespace swarm::launch {

bool ReportExits(const Supervisor& sup, const std::string& run_dir) {
  nlohmann::json report = nlohmann::json::array();
  bool all_clean = true;
  for (const auto& c : sup.children()) {
    std::cout << "  " << c.name << " (pid " << c.pid << "): " << c.Describe()
              << (c.Clean() ? "" : "  <-- not clean") << "\n";
    all_clean = all_clean && c.Clean();
    report.push_back({{"name", c.name},
                      {"pid", c.pid},
                      {"exit_code", c.exit_code},
                      {"signal", c.term_signal},
                      {"clean", c.Clean()}});
  }
  std::ofstream(run_dir + "/launch.json") << report.dump(2) << "\n";
  return all_clean;
}

void SuperviseUntilGroundStationEnds(Supervisor* sup,
                                     std::size_t gs_index,
                                     const std::function<void()>& each) {
  bool stopping = false;
  while (sup->children()[gs_index].running) {
    for (std::size_t i : sup->Reap()) {
      if (i != gs_index) {
        std::cout << "launcher: " << sup->children()[i].name
                  << " ended early: " << sup->children()[i].Describe() << std::endl;
      }
    }
    if (each) each();
    if (app::StopRequested() && !stopping) {
      std::cout << "launcher: stop requested; stopping the ground station" << std::endl;
      sup->Stop(gs_index);
      stopping = true;
    }
    usleep(50 * 1000);
  }
  std::cout << "launcher: ground station ended (" << sup->children()[gs_index].Describe()
            << "); stopping the others" << std::endl;
  sup->StopAll(5.0);
}

bool HoldsARun(const std::string& run_dir) {
  const std::string recorded = app::RecordedRunIn(run_dir);
  if (recorded.empty()) return false;
  std::cerr << run_dir << ": --run-dir: holds an earlier run (" << recorded
            << "); choose another directory (nothing was changed)\n";
  return true;
}

void CleanStaleSharedMemory() {
  if (std::system("command -v fastdds >/dev/null 2>&1 && fastdds shm clean >/dev/null 2>&1") != 0) {
    std::cerr << "launcher: note: 'fastdds shm clean' unavailable; stale shared memory is not "
                 "cleaned (install fastdds-tools)\n";
  }
}

int LaunchExitCode(const Supervisor& sup, std::size_t gs_index, bool all_clean) {
  const int gs_code = sup.children()[gs_index].exit_code;
  if (gs_code > 0) return gs_code;
  return all_clean ? app::kExitOk : app::kExitFailure;
}

}  // namespace swarm::launch
