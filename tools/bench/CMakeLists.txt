# Benchmarks: run by hand (docs/benchmarks.md), never by CI.
add_executable(swarm_bench_latency latency_bench.cpp)
target_link_libraries(swarm_bench_latency PRIVATE swarm::app nlohmann_json::nlohmann_json)
swarm_warnings(swarm_bench_latency)

add_executable(swarm_bench_failover failover_bench.cpp)
target_link_libraries(swarm_bench_failover PRIVATE swarm::coordination CLI11::CLI11)
swarm_warnings(swarm_bench_failover)
