// Reproductions of the thesis' simulation chapters.
#pragma once

#include <string>

namespace swarm::repro {

/// Chapter 3: five single-vehicle scenarios for LQR and OBS; writes ch3.md and SVG plots to
/// out_dir. `thesis_gains` flies the thesis' Table 3.1/3.2 gains instead of ours.
int RunCh3(const std::string& out_dir, bool thesis_gains);

/// Chapter 4 (scenarios 1, 2, 4): a formation of four with the full physics, a gust, the
/// leader's failure and election; writes ch4.md and plots to out_dir.
int RunCh4(const std::string& out_dir);

/// Chapter 5: one searcher flying each IAMSAR pattern over the flat, mountain and hybrid areas;
/// writes ch5.md and a picture per search to out_dir.
/// `ideal_battery` never drains: it measures the patterns' geometry and time alone.
int RunCh5(const std::string& out_dir, const std::string& airframe, bool ideal_battery);

/// Chapter 6: squadron and distributed search with 2, 5 and 10 searchers, a failure at
/// Y = 450 m, and the full case study with its rescue, in the deterministic mission
/// simulation; writes ch6.md, ch6.json and coverage plots to out_dir.
int RunCh6(const std::string& out_dir);

}  // namespace swarm::repro
