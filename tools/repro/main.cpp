// swarm_repro: reproductions of the thesis' chapters with the project's own models.
//   build/bin/swarm_repro ch3 [--out DIR] [--thesis-gains]
//   build/bin/swarm_repro ch4 [--out DIR]
//   build/bin/swarm_repro ch5 [--out DIR] [--airframe sar_1_5kg]
//   build/bin/swarm_repro ch6 [--out DIR]
#include <iostream>

#include <CLI/CLI.hpp>

#include "repro.hpp"
#include "swarm/app/process.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"reproductions of the thesis' simulation chapters"};
  cli.require_subcommand(1);
  std::string out = "runs/repro";
  bool thesis_gains = false;
  CLI::App* ch3 = cli.add_subcommand("ch3", "chapter 3: control and trajectories, 5 scenarios");
  ch3->add_option("--out", out, "output directory (report and plots)");
  ch3->add_flag("--thesis-gains", thesis_gains, "fly Tables 3.1/3.2 instead of our gains");
  CLI::App* ch4 = cli.add_subcommand("ch4", "chapter 4: formation, gust, leader failure");
  ch4->add_option("--out", out, "output directory (report and plots)");
  CLI::App* ch5 = cli.add_subcommand("ch5", "chapter 5: IAMSAR patterns with one searcher");
  ch5->add_option("--out", out, "output directory (report and pictures)");
  std::string airframe = "thesis";
  ch5->add_option("--airframe", airframe, "thesis (default) or sar_1_5kg");
  bool ideal_battery = false;
  ch5->add_flag("--ideal-battery", ideal_battery,
                "a battery that never drains: the patterns' time and coverage alone");
  CLI::App* ch6 =
      cli.add_subcommand("ch6", "chapter 6: squadron and distributed search, case study");
  ch6->add_option("--out", out, "output directory (report and plots)");
  if (const auto rc = swarm::app::ParseCommandLine(&cli, argc, argv)) return *rc;
  std::string error;
  if (!swarm::app::MakeDirs(out, &error)) {
    std::cerr << error << "\n";
    return swarm::app::kExitUsage;
  }
  if (ch3->parsed()) return swarm::repro::RunCh3(out, thesis_gains);
  if (ch4->parsed()) return swarm::repro::RunCh4(out);
  if (ch5->parsed()) return swarm::repro::RunCh5(out, airframe, ideal_battery);
  if (ch6->parsed()) return swarm::repro::RunCh6(out);
  return swarm::app::kExitUsage;
}
