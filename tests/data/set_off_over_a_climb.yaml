# Nineteen agents on a row of bases on the slope of a peak, squadron search (a fuzzed scenario,
# swarm_faults fuzz seed 812). Each climbs out to its level and sets off across the row: agent
# 12, up first, set off over agent 14 still climbing from its base through that level (3.4 m).
# The one setting off now waits for the climb under its way, the one climbing for the one
# about to pass over it.
name: random_812
seed: 812
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[-179, 81], [-301, -82], [-218, -157], [-101, -299], [79, -162], [199, -71], [281, -15], [216, 212], [6, 183], [-180, 290]]}
base_enu_m: [-181, 6]
search_height_m: 76
coverage_cell_m: 10
max_duration_s: 3600
battery_swap_s: 120
wind: {speed_20ft_m_s: 7, from_direction_deg: 182, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [-189.473658576, 31.2596050515], height_m: 111, width_x_m: 52, width_y_m: 57}
agents:
  - {id: 1, role: search, start_enu_m: [-316, 6, 0]}
  - {id: 2, role: search, start_enu_m: [-301, 6, 0]}
  - {id: 3, role: search, start_enu_m: [-286, 6, 0]}
  - {id: 4, role: search, start_enu_m: [-271, 6, 0]}
  - {id: 5, role: search, start_enu_m: [-256, 6, 0]}
  - {id: 6, role: search, start_enu_m: [-241, 6, 0]}
  - {id: 7, role: search, start_enu_m: [-226, 6, 0]}
  - {id: 8, role: search, start_enu_m: [-211, 6, 0]}
  - {id: 9, role: search, start_enu_m: [-196, 6, 0]}
  - {id: 10, role: search, start_enu_m: [-181, 6, 0]}
  - {id: 11, role: search, start_enu_m: [-166, 6, 0]}
  - {id: 12, role: search, start_enu_m: [-151, 6, 0]}
  - {id: 13, role: search, start_enu_m: [-136, 6, 0]}
  - {id: 14, role: search, start_enu_m: [-121, 6, 0]}
  - {id: 15, role: search, start_enu_m: [-106, 6, 0]}
  - {id: 16, role: rescue, start_enu_m: [-91, 6, 0]}
  - {id: 17, role: rescue, start_enu_m: [-76, 6, 0]}
  - {id: 18, role: rescue, start_enu_m: [-61, 6, 0]}
  - {id: 19, role: rescue, start_enu_m: [-46, 6, 0]}
