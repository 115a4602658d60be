// libFuzzer: any text as a scenario file. The parser either returns a scenario or throws
// ScenarioError with its FILE:LINE: FIELD messages; nothing else may escape, crash or leak.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "swarm/mission/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const swarm::mission::Scenario s = swarm::mission::ParseScenario(text, "fuzz.yaml");
    if (s.agents.empty()) std::abort();  // a scenario that parsed has agents
  } catch (const swarm::mission::ScenarioError& e) {
    if (e.problems().empty()) std::abort();  // a refusal says why
    for (const auto& p : e.problems()) {
      if (p.rfind("fuzz.yaml:", 0) != 0) std::abort();  // and names the file
    }
  }
  return 0;
}
