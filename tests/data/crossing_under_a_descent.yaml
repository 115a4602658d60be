# Eight searchers and two rescuers, squadron search (a fuzzed scenario, swarm_faults fuzz seed
# 2273): going home, searcher 4 crossed under searcher 3 coming down through its level; its
# give-way climb capped by the one above, it flew on into the descent (2.5 m). A climb with
# no room waits short of the conflict.
name: random_2273
seed: 2273
time_scale: 50
strategy: squadron_decentralised
area: {polygon_enu_m: [[-83, 302], [-534, 11], [-6, -367], [364, -236], [229, 441]]}
base_enu_m: [351, -775]
search_height_m: 97
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
battery_swap_s: 150
wind: {speed_20ft_m_s: 0.2, from_direction_deg: 29, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [53.2181761055, -158.934356166], height_m: 124, width_x_m: 156, width_y_m: 185}
    - {center_enu_m: [211.849644594, 201.423011892], height_m: 31, width_x_m: 122, width_y_m: 127}
    - {center_enu_m: [64.4688121178, 123.176051159], height_m: 108, width_x_m: 56, width_y_m: 41}
agents:
  - {id: 1, role: search, start_enu_m: [276, -775, 0]}
  - {id: 2, role: search, start_enu_m: [291, -775, 0]}
  - {id: 3, role: search, start_enu_m: [306, -775, 0]}
  - {id: 4, role: search, start_enu_m: [321, -775, 0]}
  - {id: 5, role: search, start_enu_m: [336, -775, 0]}
  - {id: 6, role: search, start_enu_m: [351, -775, 0]}
  - {id: 7, role: search, start_enu_m: [366, -775, 0]}
  - {id: 8, role: search, start_enu_m: [381, -775, 0]}
  - {id: 9, role: rescue, start_enu_m: [396, -775, 0]}
  - {id: 10, role: rescue, start_enu_m: [411, -775, 0]}
