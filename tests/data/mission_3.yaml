# Three searchers over a flat 300 m square with three survivors, slow enough (time scale 25)
# for the mission tests to act mid-search.
name: mission_3
description: three searchers, flat 300 m square, three survivors, time scale 25
seed: 11
time_scale: 25
strategy: distributed
area: {x_min_m: 0, y_min_m: 0, x_max_m: 300, y_max_m: 300}
base_enu_m: [150, 0]
search_height_m: 50
coverage_cell_m: 5
max_duration_s: 900
survivors:
  - {id: 1, position_enu_m: [60, 240]}
  - {id: 2, position_enu_m: [150, 150]}
  - {id: 3, position_enu_m: [260, 40]}
agents:
  - {id: 1, role: search, start_enu_m: [140, 5, 0]}
  - {id: 2, role: search, start_enu_m: [150, 5, 0]}
  - {id: 3, role: search, start_enu_m: [160, 5, 0]}
