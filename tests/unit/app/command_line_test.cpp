// The product's command lines: every field spelled as the agent and the ground station read it.
#include "swarm/app/command_line.hpp"

#include <gtest/gtest.h>

namespace swarm::app {
namespace {

using Argv = std::vector<std::string>;

TEST(AgentCommand, WaitsForTheStartWithoutAnEpochAndSaysOnlyWhatIsSet) {
  AgentCommand a;
  a.bin_dir = "/opt/bin";
  a.id = 4;
  a.scenario = "s.yaml";
  a.dds = {"--domain", "42"};
  EXPECT_EQ(a.Argv(), (Argv{"/opt/bin/swarm_agent", "--id", "4", "--scenario", "s.yaml",
                            "--wait-start", "--domain", "42"}));
  a.epoch_unix_ns = 1700000000000000000LL;
  a.time_scale = 25.0;
  a.accept_faults = true;
  a.clock_offset_ms = -300.0;
  EXPECT_EQ(a.Argv(),
            (Argv{"/opt/bin/swarm_agent", "--id", "4", "--scenario", "s.yaml", "--epoch-unix-ns",
                  "1700000000000000000", "--domain", "42", "--time-scale", "25.000000",
                  "--accept-faults", "--clock-offset-ms", "-300.000000"}));
}

TEST(GroundStationCommand, EachFaceAndClause) {
  GroundStationCommand g;
  g.bin_dir = "b";
  g.scenario = "s.yaml";
  g.run_dir = "runs/x";
  EXPECT_EQ(g.Argv(), (Argv{"b/swarm_gs", "--scenario", "s.yaml", "--run-dir", "runs/x"}));
  g.face = GroundStationCommand::Face::kHeadless;
  g.start_when_discovered = true;
  g.until = "mission-complete";
  g.quiet = true;
  g.timeout_s = 90.0;
  g.epoch_unix_ns = 5;
  g.dds = {"--transport", "udp"};
  EXPECT_EQ(g.Argv(),
            (Argv{"b/swarm_gs", "--scenario", "s.yaml", "--run-dir", "runs/x", "--headless",
                  "--start-when-discovered", "--until", "mission-complete", "--quiet", "--timeout",
                  "90.000000", "--epoch-unix-ns", "5", "--transport", "udp"}));
  GroundStationCommand console;
  console.bin_dir = "b";
  console.scenario = "s.yaml";
  console.run_dir = "r";
  console.face = GroundStationCommand::Face::kConsole;
  console.allow_faults = true;
  EXPECT_EQ(console.Argv(), (Argv{"b/swarm_gs", "--scenario", "s.yaml", "--run-dir", "r",
                                  "--console", "--allow-faults"}));
}

}  // namespace
}  // namespace swarm::app
