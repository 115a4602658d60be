# Twenty-one searchers and two rescuers in a row of bases 15 m apart (a fuzzed scenario,
# swarm_faults fuzz seed 269). A rescuer came home from a collection north of the row to its
# approach point south of it, crossing the row at 76 m as a searcher came down onto its base
# from 160 m; giving way upwards to another agent, it climbed into that one and passed 1.6 m
# from it.
name: rescuer_over_a_row
seed: 269
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[-466, -408], [200, -586], [619, 19], [348, 512], [-142, 602]]}
base_enu_m: [740, 68]
search_height_m: 88
coverage_cell_m: 10
max_duration_s: 3600
battery_swap_s: 180
wind: {speed_20ft_m_s: 2.7, from_direction_deg: 42, turbulence: true}
survivors:
  - {id: 1, position_enu_m: [566.505044124, 89.5812838858]}
agents:
  - {id: 1, role: search, start_enu_m: [575, 68, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [590, 68, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [605, 68, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [620, 68, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [635, 68, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [650, 68, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [665, 68, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [680, 68, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [695, 68, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [710, 68, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [725, 68, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [740, 68, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [755, 68, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [770, 68, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [785, 68, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [800, 68, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [815, 68, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [830, 68, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [845, 68, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [860, 68, 0], airframe: sar_1_5kg}
  - {id: 21, role: search, start_enu_m: [875, 68, 0], airframe: sar_1_5kg}
  - {id: 22, role: rescue, start_enu_m: [890, 68, 0], airframe: sar_1_5kg}
  - {id: 23, role: rescue, start_enu_m: [905, 68, 0], airframe: sar_1_5kg}
