// swarm_tune: NSGA-II tuning of the backstepping gains on the full physics; writes the Pareto
// front (CSV and SVG) and prints the chosen (knee) gains.
//   build/bin/swarm_tune --airframe thesis --population 24 --generations 30 --out runs/tune
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "swarm/app/process.hpp"
#include "swarm/app/svg.hpp"
#include "swarm/control/tuning.hpp"

int main(int argc, char** argv) {
  namespace control = swarm::control;
  CLI::App cli{"NSGA-II tuning of the optimal backstepping gains"};
  std::string airframe_name = "thesis", out_dir = "runs/tune";
  control::TuningParams params;
  cli.add_option("--airframe", airframe_name, "thesis or sar_1_5kg")
      ->check(CLI::IsMember({"thesis", "sar_1_5kg"}));
  cli.add_option("--population", params.population, "multiple of 4, >= 8");
  cli.add_option("--generations", params.generations, "generations");
  cli.add_option("--seed", params.seed, "random seed");
  cli.add_option("--out", out_dir, "directory for front.csv and front.svg");
  if (const auto rc = swarm::app::ParseCommandLine(&cli, argc, argv)) return *rc;
  std::string error;
  swarm::physics::Airframe airframe;
  swarm::physics::AirframeByName(airframe_name, &airframe);
  if (!params.IsValid(&error) || !swarm::app::MakeDirs(out_dir, &error)) {
    std::cerr << error << "\n";
    return swarm::app::kExitUsage;
  }
  const control::TuningPoint hand =
      control::EvaluateGains(airframe, control::ObsGainVector::FromGains({}), 200.0);
  std::printf("airframe %s: current default gains: IAE %.4f m s, energy %.4f Wh\n",
              airframe.name.c_str(), hand.iae_m_s, hand.energy_wh);
  const auto t0 = std::chrono::steady_clock::now();
  const control::TuningResult r = control::TuneObsGains(airframe, params, [&](int g, double best) {
    std::printf("generation %d/%d: best IAE %.4f m s\n", g, params.generations, best);
    std::fflush(stdout);
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream csv(out_dir + "/front.csv");
  csv << "iae_m_s,energy_wh,att_c1_xy,att_c1_z,att_c2_xy,att_c2_z,pos_c1_xy,pos_c1_z,pos_c2_xy,"
         "pos_c2_z\n";
  std::vector<double> fx, fy;
  for (const auto& p : r.front) {
    csv << p.iae_m_s << "," << p.energy_wh;
    for (double v : p.x) csv << "," << v;
    csv << "\n";
    fx.push_back(p.iae_m_s);
    fy.push_back(p.energy_wh);
  }
  swarm::app::SvgChart chart("NSGA-II Pareto front, OBS gains, airframe " + airframe.name,
                             "IAE (m s)", "energy (Wh)");
  chart.AddSeries("front", fx, fy, "#1f77b4", true);
  chart.AddSeries("chosen (knee)", {r.chosen.iae_m_s}, {r.chosen.energy_wh}, "#d62728", true);
  chart.AddSeries("current defaults", {hand.iae_m_s}, {hand.energy_wh}, "#2ca02c", true);
  chart.Write(out_dir + "/front.svg");
  std::printf("%zu points on the front, %d evaluations, %.1f s wall\n", r.front.size(),
              r.evaluations, wall);
  std::printf(
      "chosen: IAE %.4f m s, energy %.4f Wh; gains attitude c1 [%.3g %.3g %.3g] c2 "
      "[%.3g %.3g %.3g], position c1 [%.3g %.3g %.3g] c2 [%.3g %.3g %.3g]\n",
      r.chosen.iae_m_s, r.chosen.energy_wh, r.chosen.x[0], r.chosen.x[0], r.chosen.x[1],
      r.chosen.x[2], r.chosen.x[2], r.chosen.x[3], r.chosen.x[4], r.chosen.x[4], r.chosen.x[5],
      r.chosen.x[6], r.chosen.x[6], r.chosen.x[7]);
  std::printf("wrote %s/front.csv and %s/front.svg\n", out_dir.c_str(), out_dir.c_str());
  return 0;
}
