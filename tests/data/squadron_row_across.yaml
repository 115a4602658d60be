# Twenty-two searchers in squadron search from a row of bases across the legs (a fuzzed
# scenario, swarm_faults fuzz seed 644): seven formations over bands of a 0.11 km2 area. Dealt
# to the bands in contiguous runs along the row, each run spread across the width from its own
# end of the row and crossed the next run's way: two climbing out passed 3.2 m apart. Dealt
# out in turn along the row, each formation spreads from its share of the whole row.
name: squadron_row_across
seed: 644
time_scale: 50
strategy: squadron_decentralised
area: {polygon_enu_m: [[157, 160], [-234, 263], [51, -291], [168, -69]]}
base_enu_m: [1, -6]
search_height_m: 79
coverage_cell_m: 10
max_duration_s: 3600
battery_swap_s: 180
wind: {speed_20ft_m_s: 6.5, from_direction_deg: 219, turbulence: false}
terrain:
  peaks:
    - {center_enu_m: [61.3904913468, 1.07795787279], height_m: 126, width_x_m: 72, width_y_m: 54}
survivors:
  - {id: 1, position_enu_m: [43.3964760723, 48.4365281664]}
  - {id: 2, position_enu_m: [45.6469817084, -170.298071353]}
  - {id: 3, position_enu_m: [61.381791235, 1.08288819276]}
agents:
  - {id: 1, role: search, start_enu_m: [-164, -6, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-149, -6, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-134, -6, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-119, -6, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [-104, -6, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [-89, -6, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [-74, -6, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [-59, -6, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [-44, -6, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [-29, -6, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [-14, -6, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [1, -6, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [16, -6, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [31, -6, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [46, -6, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [61, -6, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [76, -6, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [91, -6, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [106, -6, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [121, -6, 0], airframe: sar_1_5kg}
  - {id: 21, role: search, start_enu_m: [136, -6, 0], airframe: sar_1_5kg}
  - {id: 22, role: search, start_enu_m: [151, -6, 0], airframe: sar_1_5kg}
