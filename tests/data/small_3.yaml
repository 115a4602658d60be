# Unit-test fixture: tools/scenarios/small_3.yaml as the unit tests were written against it, kept
# here so that tuning the shipped file changes no unit test's result.
# A small scenario for tests and quick runs: three searchers over a 300 m x 300 m flat area.
name: small_3
description: three searchers, flat 300 m square, three survivors
seed: 7
time_scale: 50
strategy: distributed
area: {x_min_m: 0, y_min_m: 0, x_max_m: 300, y_max_m: 300}
base_enu_m: [150, 0]
search_height_m: 50
coverage_cell_m: 5
max_duration_s: 600
comms:
  state_rate_hz: 10
survivors:
  - {id: 1, position_enu_m: [60, 240]}
  - {id: 2, position_enu_m: [150, 150]}
  - {id: 3, position_enu_m: [260, 40]}
agents:
  - {id: 1, role: search, start_enu_m: [140, 5, 0]}
  - {id: 2, role: search, start_enu_m: [150, 5, 0]}
  - {id: 3, role: search, start_enu_m: [160, 5, 0]}
