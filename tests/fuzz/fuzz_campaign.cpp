// libFuzzer: any text as a campaign file. The loader either returns a campaign or throws
// ScenarioError with its FILE:LINE: FIELD messages; nothing else may escape, crash or leak.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "campaign_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const swarm::faults::CampaignFile c = swarm::faults::ParseCampaignFile(text, "fuzz.yaml");
    if (c.scenario_path.empty() || c.seeds < 1 || c.runs < 1) std::abort();  // checked
    for (const auto& f : c.campaign.timed) {
      if (!(f.at_s >= 0.0) || !(f.duration_s >= 0.0)) std::abort();
    }
    if (c.campaign.random.count_min > c.campaign.random.count_max) std::abort();
  } catch (const swarm::mission::ScenarioError& e) {
    if (e.problems().empty()) std::abort();  // a refusal says why
    for (const auto& p : e.problems()) {
      if (p.rfind("fuzz.yaml:", 0) != 0) std::abort();  // and names the file
    }
  }
  return 0;
}
