# Twenty-five agents in an 8 m/s wind with turbulence, distributed search (a fuzzed scenario,
# swarm_faults fuzz seed 404; states 5 mission s apart at time scale 50). Agent 25 came down to
# its commence point while agent 20, hovering below it 26 m away, set off across its way: its
# last state still said it hovered (2.6 m). States now carry the way on (onward_vel_enu_m_s).
name: random_404
seed: 404
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[-510, -135], [-214, -504], [13, -295], [241, -175], [520, 370], [-14, 457], [-182, 156]]}
base_enu_m: [-374, -275]
search_height_m: 90
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
battery_swap_s: 180
wind: {speed_20ft_m_s: 8.2, from_direction_deg: 5, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [119.239813115, -60.8078442533], height_m: 86, width_x_m: 225, width_y_m: 248}
survivors:
  - {id: 1, position_enu_m: [-253.109678554, 92.8995250565]}
  - {id: 2, position_enu_m: [214.372327004, -173.37856003]}
  - {id: 3, position_enu_m: [-381.904489688, -85.2403593388]}
  - {id: 4, position_enu_m: [97.7710797752, -250.372342621]}
  - {id: 5, position_enu_m: [-308.270629785, 43.9625330635]}
  - {id: 6, position_enu_m: [-52.1244475494, 128.832153079]}
  - {id: 7, position_enu_m: [240.99142342, -174.994857795]}
  - {id: 8, position_enu_m: [-196.855336021, -36.2324064256]}
agents:
  - {id: 1, role: search, start_enu_m: [-554, -275, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-539, -275, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-524, -275, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-509, -275, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [-494, -275, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [-479, -275, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [-464, -275, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [-449, -275, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [-434, -275, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [-419, -275, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [-404, -275, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [-389, -275, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [-374, -275, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [-359, -275, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [-344, -275, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [-329, -275, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [-314, -275, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [-299, -275, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [-284, -275, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [-269, -275, 0], airframe: sar_1_5kg}
  - {id: 21, role: search, start_enu_m: [-254, -275, 0], airframe: sar_1_5kg}
  - {id: 22, role: search, start_enu_m: [-239, -275, 0], airframe: sar_1_5kg}
  - {id: 23, role: search, start_enu_m: [-224, -275, 0], airframe: sar_1_5kg}
  - {id: 24, role: search, start_enu_m: [-209, -275, 0], airframe: sar_1_5kg}
  - {id: 25, role: search, start_enu_m: [-194, -275, 0], airframe: sar_1_5kg}
