# Sixteen searchers and three rescuers, hybrid search (a fuzzed scenario, swarm_faults fuzz
# seed 2119): searcher 14 ended a sweep 4 m from searcher 15 hovering and climbed in place;
# its last state, 5 mission s old, said it swept on away from 15, which let go of its climb
# (4.4 m). States say a change of the way on when it happens.
name: random_2119
seed: 2119
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[434, 441], [-162, 597], [-611, 99], [-302, -540], [180, -592], [619, -10]]}
base_enu_m: [38, 212]
search_height_m: 83
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
rescue_level: fixed
battery_swap_s: 180
wind: {speed_20ft_m_s: 2.6, from_direction_deg: 239, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [189.233975575, -35.4606860274], height_m: 139, width_x_m: 273, width_y_m: 339}
meeting_points_enu_m: [[365.301207807, 20.502670536], [173.692721347, -49.5238006386], [-27.7677037479, -436.806120714], [-306.682533308, -411.559182329], [94.4326860742, -465.846457967], [-408.017674835, -115.657564287], [-217.46861359, -457.122041852], [-222.214799346, 473.161294822], [191.0899859, -3.13837932638], [-100.283444868, 219.986349615], [-60.3545324782, 555.550236432], [420.232677109, 173.898499139], [-6.78320144895, -222.58745828], [411.056903626, 2.40485403289], [225.809326174, -267.684075609], [296.043862999, 442.00004397]]
survivors:
  - {id: 1, position_enu_m: [179.997484224, -591.990321629]}
  - {id: 2, position_enu_m: [-204.097182313, -550.552490119]}
  - {id: 3, position_enu_m: [-278.163111633, 22.0899736579]}
  - {id: 4, position_enu_m: [-15.6744005745, -207.700643425]}
  - {id: 5, position_enu_m: [226.731368831, -406.785133619]}
agents:
  - {id: 1, role: search, start_enu_m: [-97, 212, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-82, 212, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-67, 212, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-52, 212, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [-37, 212, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [-22, 212, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [-7, 212, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [8, 212, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [23, 212, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [38, 212, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [53, 212, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [68, 212, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [83, 212, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [98, 212, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [113, 212, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [128, 212, 0], airframe: sar_1_5kg}
  - {id: 17, role: rescue, start_enu_m: [143, 212, 0], airframe: sar_1_5kg}
  - {id: 18, role: rescue, start_enu_m: [158, 212, 0], airframe: sar_1_5kg}
  - {id: 19, role: rescue, start_enu_m: [173, 212, 0], airframe: sar_1_5kg}
