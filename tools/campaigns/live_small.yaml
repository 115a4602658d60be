# Real processes (swarm_faults run): three searchers on loopback DDS, one or two faults per run
# early in the search, by signal, through the agents' fault hook, or by killing and restarting
# the ground station. The CI runs three of these. Partitions and network loss over real
# processes need a network of namespaces: live_netns.yaml (swarm_faults run --netns).
name: live_small
description: three searchers, real processes, process and vehicle faults
scenario: ../scenarios/small_3.yaml
seeds: 200
runs: 3
bounds: {leader_within_s: 3, min_separation_m: 2}
random:
  count: [1, 2]
  between_s: [15, 70]
  duration_s: [5, 40]
  actions: [kill, freeze, motor, battery_drain, comms_mute, crash, ground_station]
