# Thesis chapter 6.5.2, the full case study: five searchers sweep a 1 km x 1 km hybrid area
# (two 100 m mountains, ten survivors) with the expanding/contour plan and its meeting points;
# UAV 5 leads and is the only one that talks to the base. Then six rescuers R1-R6 fly from the
# base to the survivor collections (radius 100 m), at the lowest level the terrain on their way
# allows (`rescue_level: fixed` flies them at the thesis' 120 m).
name: case_study
description: thesis 6.5.2 full case study, 5 searchers + 6 rescuers, hybrid area
seed: 20190612
time_scale: 20
strategy: hybrid
area: {x_min_m: 0, y_min_m: 0, x_max_m: 1000, y_max_m: 1000}
base_enu_m: [500, 0]
search_height_m: 100
rescue_height_m: 120
coverage_cell_m: 10
max_duration_s: 1800
comms:
  state_rate_hz: 10
  leader_relays: true
wind:
  speed_20ft_m_s: 3.0
  from_direction_deg: 270
  turbulence: true
terrain:
  peaks:
    - {center_enu_m: [300, 700], height_m: 100, width_x_m: 120, width_y_m: 120}
    - {center_enu_m: [700, 300], height_m: 100, width_x_m: 120, width_y_m: 120}
survivors:
  - {id: 1, position_enu_m: [120, 180]}
  - {id: 2, position_enu_m: [170, 230]}
  - {id: 3, position_enu_m: [420, 860]}
  - {id: 4, position_enu_m: [470, 900]}
  - {id: 5, position_enu_m: [820, 780]}
  - {id: 6, position_enu_m: [610, 520]}
  - {id: 7, position_enu_m: [880, 150]}
  - {id: 8, position_enu_m: [920, 210]}
  - {id: 9, position_enu_m: [250, 560]}
  - {id: 10, position_enu_m: [660, 640]}
meeting_points_enu_m: [[250, 250], [750, 750], [750, 250], [250, 750], [500, 500]]
agents:
  - {id: 1, role: search, start_enu_m: [250, 50, 0]}
  - {id: 2, role: search, start_enu_m: [750, 50, 0]}
  - {id: 3, role: search, start_enu_m: [550, 50, 0]}
  - {id: 4, role: search, start_enu_m: [450, 50, 0]}
  - {id: 5, role: search, start_enu_m: [500, 50, 0]}
  - {id: 6, role: rescue, start_enu_m: [470, 10, 0]}
  - {id: 7, role: rescue, start_enu_m: [480, 10, 0]}
  - {id: 8, role: rescue, start_enu_m: [490, 10, 0]}
  - {id: 9, role: rescue, start_enu_m: [510, 10, 0]}
  - {id: 10, role: rescue, start_enu_m: [520, 10, 0]}
  - {id: 11, role: rescue, start_enu_m: [530, 10, 0]}
