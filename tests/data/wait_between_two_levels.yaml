# Twenty searchers climbing out of a row of bases, distributed search (a fuzzed scenario,
# swarm_faults fuzz seed 415). Agent 5 waited in its climb for agent 4 about to set off over it,
# 1 m under the level of agent 2, which then set off across its base: its give-way climb for
# agent 2 stopped 5 m under agent 4 (3.4 m). A climb now waits only where waiting is clear.
name: random_415
seed: 415
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[-227, 119], [-232, -119], [30, -247], [181, -262], [252, 63], [-41, 310]]}
base_enu_m: [-60, 30]
search_height_m: 81
coverage_cell_m: 10
max_duration_s: 3600
rescue_level: fixed
wind: {speed_20ft_m_s: 1.5, from_direction_deg: 31, turbulence: false}
terrain:
  peaks:
    - {center_enu_m: [-202.98068116, 1.17575534979], height_m: 81, width_x_m: 126, width_y_m: 160}
survivors:
  - {id: 1, position_enu_m: [-202.970753739, 1.17455272322]}
  - {id: 2, position_enu_m: [84.125909307, 204.506024836]}
  - {id: 3, position_enu_m: [-63.4743036054, -201.322150308]}
  - {id: 4, position_enu_m: [37.6515090034, -247.750457768]}
  - {id: 5, position_enu_m: [29.9984083674, -246.990127477]}
  - {id: 6, position_enu_m: [-231.222334621, -82.4406111777]}
  - {id: 7, position_enu_m: [-104.78735729, 244.484991392]}
  - {id: 8, position_enu_m: [81.3673983947, -252.093732733]}
agents:
  - {id: 1, role: search, start_enu_m: [-210, 30, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-195, 30, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-180, 30, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-165, 30, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [-150, 30, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [-135, 30, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [-120, 30, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [-105, 30, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [-90, 30, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [-75, 30, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [-60, 30, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [-45, 30, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [-30, 30, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [-15, 30, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [0, 30, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [15, 30, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [30, 30, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [45, 30, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [60, 30, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [75, 30, 0], airframe: sar_1_5kg}
