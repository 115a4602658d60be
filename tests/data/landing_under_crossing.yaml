# Fourteen searchers on a row of bases (a fuzzed scenario, swarm_faults fuzz seed 183): one
# landing at its base climbed for a peer crossing over it, let the climb go once its descending
# plan was under that peer, and came down to 4.48 m from it.
name: landing_under_crossing
seed: 183
time_scale: 50
strategy: squadron_decentralised
area: {polygon_enu_m: [[23, -296], [233, -101], [323, 81], [113, 232], [-21, 373], [-296, 281], [-392, -40], [-160, -262]]}
base_enu_m: [117, -99]
search_height_m: 66
coverage_cell_m: 10
max_duration_s: 3600
rescue_level: fixed
wind: {speed_20ft_m_s: 0.7, from_direction_deg: 72, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [50.5066190965, -231.158365777], height_m: 39, width_x_m: 153, width_y_m: 179}
    - {center_enu_m: [-248.5927635, 260.712715084], height_m: 80, width_x_m: 125, width_y_m: 104}
    - {center_enu_m: [208.615355086, -120.880591733], height_m: 108, width_x_m: 129, width_y_m: 83}
survivors:
  - {id: 1, position_enu_m: [50.5039725941, -231.148722332]}
  - {id: 2, position_enu_m: [-21.0000331368, 372.990000055]}
agents:
  - {id: 1, role: search, start_enu_m: [12, -99, 0]}
  - {id: 2, role: search, start_enu_m: [27, -99, 0]}
  - {id: 3, role: search, start_enu_m: [42, -99, 0]}
  - {id: 4, role: search, start_enu_m: [57, -99, 0]}
  - {id: 5, role: search, start_enu_m: [72, -99, 0]}
  - {id: 6, role: search, start_enu_m: [87, -99, 0]}
  - {id: 7, role: search, start_enu_m: [102, -99, 0]}
  - {id: 8, role: search, start_enu_m: [117, -99, 0]}
  - {id: 9, role: search, start_enu_m: [132, -99, 0]}
  - {id: 10, role: search, start_enu_m: [147, -99, 0]}
  - {id: 11, role: search, start_enu_m: [162, -99, 0]}
  - {id: 12, role: search, start_enu_m: [177, -99, 0]}
  - {id: 13, role: search, start_enu_m: [192, -99, 0]}
  - {id: 14, role: search, start_enu_m: [207, -99, 0]}
  - {id: 15, role: rescue, start_enu_m: [222, -99, 0]}
