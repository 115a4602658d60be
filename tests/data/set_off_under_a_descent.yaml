# Ten searchers and two rescuers on a row of bases, squadron search (a fuzzed scenario,
# swarm_faults fuzz seed 2004): rescuer 11 set off from a hover on a shallow descent along the
# row, under searcher 8 coming down onto its base faster (4.1 m): one setting off waits for a
# descent onto its level, level or not.
name: random_2004
seed: 2004
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[417, 661], [-212, 574], [-806, 88], [-498, -445], [-246, -718], [519, -394], [616, 153]]}
base_enu_m: [82, -443]
search_height_m: 70
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
battery_swap_s: 180
wind: {speed_20ft_m_s: 5.2, from_direction_deg: 123, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [177.77434393, -145.866090138], height_m: 110, width_x_m: 200, width_y_m: 134}
    - {center_enu_m: [153.582266922, -260.585598981], height_m: 77, width_x_m: 116, width_y_m: 93}
survivors:
  - {id: 1, position_enu_m: [177.765945509, -145.86066183]}
agents:
  - {id: 1, role: search, start_enu_m: [-8, -443, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [7, -443, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [22, -443, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [37, -443, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [52, -443, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [67, -443, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [82, -443, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [97, -443, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [112, -443, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [127, -443, 0], airframe: sar_1_5kg}
  - {id: 11, role: rescue, start_enu_m: [142, -443, 0], airframe: sar_1_5kg}
  - {id: 12, role: rescue, start_enu_m: [157, -443, 0], airframe: sar_1_5kg}
