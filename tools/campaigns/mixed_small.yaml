# Mixed faults on the small scenario: one to three faults per run, drawn from the whole
# vocabulary, over a lossy, duplicating network. The CI runs a few hundred seeds of it; the
# long campaign (tools/run.sh campaign) runs ten thousand.
name: mixed_small
description: three searchers, mixed faults, lossy network
scenario: ../scenarios/small_3.yaml
seeds: 300
runs: 3
network: {loss: [0, 0.1], duplicate: [0, 0.1], latency_ms: [2, 20]}
bounds: {leader_within_s: 3, min_separation_m: 2}
random:
  count: [1, 3]
  between_s: [10, 200]
  duration_s: [5, 60]
  actions: [kill, freeze, motor, battery_drain, sensor_noise, comms_mute, crash, partition,
            ground_station]
