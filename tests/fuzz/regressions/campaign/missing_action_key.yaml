# Real processes on a laboratory network (swarm_faults run --netns): a host per agent and one
# for the ground station, in network namespaces. Every run has one partition (a minority cut off
# for a while, then healed) and a lossy network, and one or.yaml
runs: 2
time_scale: 20
network: {loss: [0, 0.05], duplicate: [0, 0.05], latency_ms: [1, 5]}
bounds: {leader_within_s: 3, min_separation_m: 2}
faults:
  - {actממממממממממion: partition, at_s: 25, duration_s: 60}
random:
  count: [1, 2]
  between_s: [40, 150]
  duration_s: [10, 60]
  actions: [kill, freeze, motor, battery_drain, comms_mute, crash, partition, ground_station]
