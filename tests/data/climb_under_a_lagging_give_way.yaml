# Eighteen searchers and five rescuers in a squadron on a row of bases, 7 m/s wind with
# turbulence (a fuzzed scenario, swarm_faults fuzz seed 978): rescuer 23, giving way upwards to
# rescuer 21 climbing out of a collection under its way, lagged 10 m behind its setpoint; the
# climb was let go once the setpoint was past, the vehicle still over the other (3.8 m).
name: random_978
seed: 978
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[317, 108], [160, 294], [-36, 333], [-220, 252], [-335, 7], [-222, -251], [-92, -322], [133, -308], [288, -171]]}
base_enu_m: [275, -23]
search_height_m: 63
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
battery_swap_s: 150
wind: {speed_20ft_m_s: 7.2, from_direction_deg: 257, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [18.0248704865, 59.99056575], height_m: 64, width_x_m: 96, width_y_m: 129}
    - {center_enu_m: [-205.807802774, -9.40946431921], height_m: 27, width_x_m: 100, width_y_m: 109}
survivors:
  - {id: 1, position_enu_m: [-59.2278324266, 149.85843688]}
  - {id: 2, position_enu_m: [18.0221472234, 59.9809437004]}
  - {id: 3, position_enu_m: [316.990591545, 107.99661164]}
  - {id: 4, position_enu_m: [-256.660446937, -96.1687866929]}
  - {id: 5, position_enu_m: [54.3463086132, 315.012735948]}
  - {id: 6, position_enu_m: [110.218398642, 303.895436744]}
  - {id: 7, position_enu_m: [-69.6423836639, 83.8359857174]}
agents:
  - {id: 1, role: search, start_enu_m: [110, -23, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [125, -23, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [140, -23, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [155, -23, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [170, -23, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [185, -23, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [200, -23, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [215, -23, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [230, -23, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [245, -23, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [260, -23, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [275, -23, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [290, -23, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [305, -23, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [320, -23, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [335, -23, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [350, -23, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [365, -23, 0], airframe: sar_1_5kg}
  - {id: 19, role: rescue, start_enu_m: [380, -23, 0], airframe: sar_1_5kg}
  - {id: 20, role: rescue, start_enu_m: [395, -23, 0], airframe: sar_1_5kg}
  - {id: 21, role: rescue, start_enu_m: [410, -23, 0], airframe: sar_1_5kg}
  - {id: 22, role: rescue, start_enu_m: [425, -23, 0], airframe: sar_1_5kg}
  - {id: 23, role: rescue, start_enu_m: [440, -23, 0], airframe: sar_1_5kg}
