# Twenty searchers leave a row of bases 15 m apart on paths that cross (a fuzzed scenario,
# swarm_faults fuzz seed 20): climbing on crossing diagonals, two passed 1.1 m apart.
name: row_departure
seed: 20
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[256, 901], [-854, -385], [819, -454]]}
base_enu_m: [-75, -1100]
search_height_m: 70
coverage_cell_m: 10
max_duration_s: 3600
wind: {speed_20ft_m_s: 3.5, from_direction_deg: 297, turbulence: true}
survivors:
  - {id: 1, position_enu_m: [453.03137673, -128.242650049]}
  - {id: 2, position_enu_m: [209.872041968, -428.868117028]}
  - {id: 3, position_enu_m: [68.3394738396, 211.919486028]}
  - {id: 4, position_enu_m: [286.003653577, -432.008606494]}
  - {id: 5, position_enu_m: [218.287455893, -316.93994481]}
  - {id: 6, position_enu_m: [255.99797186, 900.990207827]}
  - {id: 7, position_enu_m: [585.848855149, -188.228614384]}
agents:
  - {id: 1, role: search, start_enu_m: [-225, -1100, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-210, -1100, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-195, -1100, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-180, -1100, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [-165, -1100, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [-150, -1100, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [-135, -1100, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [-120, -1100, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [-105, -1100, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [-90, -1100, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [-75, -1100, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [-60, -1100, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [-45, -1100, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [-30, -1100, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [-15, -1100, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [0, -1100, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [15, -1100, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [30, -1100, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [45, -1100, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [60, -1100, 0], airframe: sar_1_5kg}
