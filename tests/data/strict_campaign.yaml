# A leader bound no election can meet: every seed that loses its leader fails, so the harness
# must report it and print a command that replays it.
name: strict
scenario: ../../tools/scenarios/small_3.yaml
seeds: 3
bounds: {leader_within_s: 0.01}
faults:
  - {action: kill, target: leader, at_s: 60}
