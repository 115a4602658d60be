# libFuzzer harnesses: clang only, configured with -DSWARM_FUZZ=ON (tools/run.sh fuzz does it in
# build-fuzz/). Every target of that build is instrumented for coverage, ASan and UBSan.
add_executable(swarm_fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(swarm_fuzz_scenario PRIVATE swarm::mission)
add_executable(swarm_fuzz_samples fuzz_samples.cpp)
target_link_libraries(swarm_fuzz_samples PRIVATE swarm::comms)
foreach(t swarm_fuzz_scenario swarm_fuzz_samples)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  swarm_warnings(${t})
endforeach()
add_executable(swarm_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(swarm_fuzz_seeds PRIVATE swarm::comms)
swarm_warnings(swarm_fuzz_seeds)
