# A rescuer's battery in a 6.2 m/s turbulent wind with the base 750 m south of the area (swarm_faults
# fuzz seed 14): with a fixed 25 % hand-back agent 10 ran flat on the way home and failed.
name: windy_rescue
seed: 14
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[-251, 5], [-96, -232], [196, -156], [214, 132], [3, 251]]}
base_enu_m: [212, -750]
search_height_m: 82
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
wind: {speed_20ft_m_s: 6.2, from_direction_deg: 41, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [205.480263618, 48.7018248726], height_m: 145, width_x_m: 80, width_y_m: 122}
    - {center_enu_m: [112.92234039, 186.038644686], height_m: 128, width_x_m: 52, width_y_m: 76}
meeting_points_enu_m: [[191.518765019, 41.0373086069], [-148.901816351, -33.6086875837], [-12.8011983545, 29.3909899332], [-224.377121475, 12.5000589969], [143.543371225, 28.7600539357], [-9.50154192169, 6.99987362406], [-30.2437161796, 99.0233312314], [-77.4716698681, -19.5360984141], [153.6784964, -91.3915414652]]
survivors:
  - {id: 1, position_enu_m: [68.4508282739, -64.043176825]}
  - {id: 2, position_enu_m: [3.00040603937, 250.990008247]}
  - {id: 3, position_enu_m: [-27.175097653, 141.527758921]}
  - {id: 4, position_enu_m: [-10.7416695912, 235.463697079]}
  - {id: 5, position_enu_m: [69.721948348, 213.3589752]}
  - {id: 6, position_enu_m: [197.90733922, -21.9630640003]}
  - {id: 7, position_enu_m: [178.130287923, -111.044619892]}
  - {id: 8, position_enu_m: [-118.020596367, -140.908601858]}
  - {id: 9, position_enu_m: [-52.5809914649, -102.433175111]}
  - {id: 10, position_enu_m: [57.7346098007, -181.027350954]}
  - {id: 11, position_enu_m: [-183.265440678, -45.3922456647]}
agents:
  - {id: 1, role: search, start_enu_m: [122, -750, 0]}
  - {id: 2, role: search, start_enu_m: [137, -750, 0]}
  - {id: 3, role: search, start_enu_m: [152, -750, 0]}
  - {id: 4, role: search, start_enu_m: [167, -750, 0]}
  - {id: 5, role: search, start_enu_m: [182, -750, 0]}
  - {id: 6, role: search, start_enu_m: [197, -750, 0]}
  - {id: 7, role: search, start_enu_m: [212, -750, 0]}
  - {id: 8, role: search, start_enu_m: [227, -750, 0]}
  - {id: 9, role: search, start_enu_m: [242, -750, 0]}
  - {id: 10, role: rescue, start_enu_m: [257, -750, 0]}
  - {id: 11, role: rescue, start_enu_m: [272, -750, 0]}
  - {id: 12, role: rescue, start_enu_m: [287, -750, 0]}
