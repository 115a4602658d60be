# Nine searchers over a flat 450 m square with four survivors, for the multi-host tests: three
# hosts of three agents each (three_hosts.yaml) and a ground-station host. Time scale 20.
name: nine_agents
description: nine searchers, flat 450 m square, four survivors, time scale 20
seed: 23
time_scale: 20
strategy: distributed
area: {x_min_m: 0, y_min_m: 0, x_max_m: 450, y_max_m: 450}
base_enu_m: [225, 0]
search_height_m: 50
coverage_cell_m: 5
max_duration_s: 1200
survivors:
  - {id: 1, position_enu_m: [60, 400]}
  - {id: 2, position_enu_m: [225, 225]}
  - {id: 3, position_enu_m: [400, 60]}
  - {id: 4, position_enu_m: [100, 120]}
agents:
  - {id: 1, role: search, start_enu_m: [185, 5, 0]}
  - {id: 2, role: search, start_enu_m: [195, 5, 0]}
  - {id: 3, role: search, start_enu_m: [205, 5, 0]}
  - {id: 4, role: search, start_enu_m: [215, 5, 0]}
  - {id: 5, role: search, start_enu_m: [225, 5, 0]}
  - {id: 6, role: search, start_enu_m: [235, 5, 0]}
  - {id: 7, role: search, start_enu_m: [245, 5, 0]}
  - {id: 8, role: search, start_enu_m: [255, 5, 0]}
  - {id: 9, role: search, start_enu_m: [265, 5, 0]}
