# Nineteen searchers and four rescuers over a peak (a fuzzed scenario, swarm_faults fuzz seed 74).
# Coming home, one descending over its base climbed back to give way to a lower-ranked one
# crossing over it at 202.5 m, and met it at its level: 1.94 m apart.
name: crossing_home
seed: 74
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[-69, -321], [198, -350], [167, -159], [300, -18], [254, 322], [80, 316], [-169, 149], [-452, 142], [-466, -108]]}
base_enu_m: [-55, 68]
search_height_m: 94
coverage_cell_m: 10
max_duration_s: 3600
wind: {speed_20ft_m_s: 6.8, from_direction_deg: 147, turbulence: false}
terrain:
  peaks:
    - {center_enu_m: [-132.023822035, 76.7128503574], height_m: 67, width_x_m: 84, width_y_m: 109}
    - {center_enu_m: [43.3180207826, -315.453756196], height_m: 25, width_x_m: 165, width_y_m: 103}
    - {center_enu_m: [84.5560282749, -261.122664062], height_m: 104, width_x_m: 146, width_y_m: 97}
survivors:
  - {id: 1, position_enu_m: [-132.015613167, 76.707139449]}
  - {id: 2, position_enu_m: [253.993589643, 321.99232489]}
  - {id: 3, position_enu_m: [204.350422938, 238.767377819]}
agents:
  - {id: 1, role: search, start_enu_m: [-220, 68, 0]}
  - {id: 2, role: search, start_enu_m: [-205, 68, 0]}
  - {id: 3, role: search, start_enu_m: [-190, 68, 0]}
  - {id: 4, role: search, start_enu_m: [-175, 68, 0]}
  - {id: 5, role: search, start_enu_m: [-160, 68, 0]}
  - {id: 6, role: search, start_enu_m: [-145, 68, 0]}
  - {id: 7, role: search, start_enu_m: [-130, 68, 0]}
  - {id: 8, role: search, start_enu_m: [-115, 68, 0]}
  - {id: 9, role: search, start_enu_m: [-100, 68, 0]}
  - {id: 10, role: search, start_enu_m: [-85, 68, 0]}
  - {id: 11, role: search, start_enu_m: [-70, 68, 0]}
  - {id: 12, role: search, start_enu_m: [-55, 68, 0]}
  - {id: 13, role: search, start_enu_m: [-40, 68, 0]}
  - {id: 14, role: search, start_enu_m: [-25, 68, 0]}
  - {id: 15, role: search, start_enu_m: [-10, 68, 0]}
  - {id: 16, role: search, start_enu_m: [5, 68, 0]}
  - {id: 17, role: search, start_enu_m: [20, 68, 0]}
  - {id: 18, role: search, start_enu_m: [35, 68, 0]}
  - {id: 19, role: search, start_enu_m: [50, 68, 0]}
  - {id: 20, role: rescue, start_enu_m: [65, 68, 0]}
  - {id: 21, role: rescue, start_enu_m: [80, 68, 0]}
  - {id: 22, role: rescue, start_enu_m: [95, 68, 0]}
  - {id: 23, role: rescue, start_enu_m: [110, 68, 0]}
