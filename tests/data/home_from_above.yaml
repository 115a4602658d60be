# Twelve searchers over 0.13 km2 (a fuzzed scenario, swarm_faults fuzz seed 32): going home from
# a transit higher than their home levels, two came down on the way through each other's
# levels, 2.58 m apart.
name: home_from_above
seed: 32
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[-145, -157], [-56, -206], [71, -201], [173, -125], [211, -29], [204, 62], [110, 183], [55, 206], [-108, 184], [-172, 126], [-213, -5], [-203, -67]]}
base_enu_m: [-121, 64]
search_height_m: 68
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
wind: {speed_20ft_m_s: 8, from_direction_deg: 217, turbulence: false}
terrain:
  peaks:
    - {center_enu_m: [144.907309233, 35.7839386665], height_m: 33, width_x_m: 23, width_y_m: 17}
    - {center_enu_m: [-137.405156297, -130.321271251], height_m: 101, width_x_m: 98, width_y_m: 105}
    - {center_enu_m: [-22.9921374728, -153.489685758], height_m: 132, width_x_m: 56, width_y_m: 38}
meeting_points_enu_m: [[79.8133816997, 12.4830847344], [203.344567352, 55.5931433021], [-59.300228979, 169.596889348], [84.7203856444, 153.7836457], [119.722545278, 149.507497242], [33.6353012461, -30.5798031099], [-73.0640334087, -80.200254449], [180.089537094, 3.85006836206], [21.0080182291, 165.414589893], [-183.103405253, -7.75246007564], [48.8597914278, 22.2273207876], [126.291696628, -60.7810041195]]
agents:
  - {id: 1, role: search, start_enu_m: [-211, 64, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [-196, 64, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [-181, 64, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [-166, 64, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [-151, 64, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [-136, 64, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [-121, 64, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [-106, 64, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [-91, 64, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [-76, 64, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [-61, 64, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [-46, 64, 0], airframe: sar_1_5kg}
  - {id: 13, role: rescue, start_enu_m: [-31, 64, 0], airframe: sar_1_5kg}
