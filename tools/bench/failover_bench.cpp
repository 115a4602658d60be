// swarm_bench_failover: time from the leader's death (SIGKILL-like: nobody is told) to a new
// leader known to every survivor, over many seeds of the deterministic election simulation.
//   build/bin/swarm_bench_failover [--agents 5] [--runs 1000] [--loss 0]
#include <algorithm>
#include <cstdio>
#include <vector>

#include <CLI/CLI.hpp>

#include "swarm/coordination/election_swarm.hpp"

int main(int argc, char** argv) {
  namespace co = swarm::coordination;
  CLI::App cli{"leader failover time in the deterministic election simulation"};
  int agents = 5, runs = 1000;
  double loss = 0.0;
  co::ElectionParams ep;
  cli.add_option("--agents", agents, "swarm size")->check(CLI::Range(3, 99));
  cli.add_option("--runs", runs, "seeds")->check(CLI::Range(1, 1000000));
  cli.add_option("--loss", loss, "message loss probability")->check(CLI::Range(0.0, 0.5));
  cli.add_option("--heartbeat", ep.heartbeat_period_s, "leader heartbeat period, s");
  CLI11_PARSE(cli, argc, argv);
  co::SimNetworkParams np;  // 2-20 ms latency
  np.loss = loss;
  const double dt = 0.001;
  std::vector<double> failover;
  int failed = 0;
  for (int run = 0; run < runs; ++run) {
    co::ElectionSwarm s(agents, ep, np, 7 + run);
    while (s.now() < 2.0) s.Step(dt);
    const swarm::types::AgentId old = s.AgreedLeader(s.ids());
    if (old == swarm::types::kNoAgent) {
      ++failed;
      continue;
    }
    s.Crash(old);
    const double killed = s.now();
    std::vector<swarm::types::AgentId> survivors;
    for (auto id : s.ids()) {
      if (id != old) survivors.push_back(id);
    }
    while (s.now() < killed + 10.0 && s.AgreedLeader(survivors) == swarm::types::kNoAgent) {
      s.Step(dt);
    }
    if (s.AgreedLeader(survivors) == swarm::types::kNoAgent) {
      ++failed;
    } else {
      failover.push_back(s.now() - killed);
    }
  }
  std::sort(failover.begin(), failover.end());
  auto pct = [&](double p) {
    return failover.empty()
               ? 0.0
               : failover[static_cast<size_t>(p * static_cast<double>(failover.size() - 1))];
  };
  std::printf(
      "agents %d, heartbeat %.0f ms, timeout %.0f-%.0f ms, latency 2-20 ms, loss %.0f %%: "
      "%zu failovers, p50 %.0f ms, p90 %.0f ms, p99 %.0f ms, max %.0f ms, %d without a new "
      "leader in 10 s\n",
      agents, 1e3 * ep.heartbeat_period_s, 1e3 * ep.timeout_min_s, 1e3 * ep.timeout_max_s,
      100 * loss, failover.size(), 1e3 * pct(0.5), 1e3 * pct(0.9), 1e3 * pct(0.99), 1e3 * pct(1.0),
      failed);
  return 0;
}
