# Twenty-five agents on a row of bases, distributed search (a fuzzed scenario, swarm_faults
# fuzz seed 788): agent 12 set off across the row at its level while agent 15 climbed from
# its base through it (4.0 m); with waits alone, agent 12 still gave way upwards into the level
# of agent 11 setting off over it (3.8 m): a climb stays under a hover about to set off too.
name: random_788
seed: 788
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[-342, 390], [-519, 1], [-428, -293], [-243, -459], [303, -421], [491, -169], [515, 63], [382, 352], [-156, 495]]}
base_enu_m: [118, 142]
search_height_m: 79
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
battery_swap_s: 150
wind: {speed_20ft_m_s: 6, from_direction_deg: 347, turbulence: false}
terrain:
  peaks:
    - {center_enu_m: [56.0448392171, 78.8647805402], height_m: 148, width_x_m: 135, width_y_m: 137}
meeting_points_enu_m: [[-163.346857435, 472.993851088], [397.77610385, -94.4945388893], [275.9837391, 204.89177132], [265.722046264, -245.251909871], [93.497364891, 168.390842152], [-47.9902024574, -101.704761275], [22.7941656791, 191.798196386], [-256.64501219, 424.907545814], [278.551187345, 116.32817663], [281.378267866, -301.054606058], [192.627856865, 163.099549305], [333.664992215, 122.891489691], [-452.390210398, 18.5886227039], [-280.634096863, 164.311240728], [48.4696498184, -281.048135312], [-207.650598809, -183.587039491], [-333.614867669, 25.3578045649], [327.768296813, 148.487757701], [-228.182769796, 51.3555949463], [-410.276736114, -28.6132550972], [224.601832643, -218.668213546], [168.23999131, -90.126295318], [105.833047645, -154.216426966]]
survivors:
  - {id: 1, position_enu_m: [-242.99527958, -458.991184239]}
  - {id: 2, position_enu_m: [140.721921468, -168.891483917]}
  - {id: 3, position_enu_m: [56.0392854571, 78.8564645466]}
agents:
  - {id: 1, role: search, start_enu_m: [-47, 142, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-32, 142, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-17, 142, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-2, 142, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [13, 142, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [28, 142, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [43, 142, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [58, 142, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [73, 142, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [88, 142, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [103, 142, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [118, 142, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [133, 142, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [148, 142, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [163, 142, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [178, 142, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [193, 142, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [208, 142, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [223, 142, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [238, 142, 0], airframe: sar_1_5kg}
  - {id: 21, role: search, start_enu_m: [253, 142, 0], airframe: sar_1_5kg}
  - {id: 22, role: search, start_enu_m: [268, 142, 0], airframe: sar_1_5kg}
  - {id: 23, role: search, start_enu_m: [283, 142, 0], airframe: sar_1_5kg}
