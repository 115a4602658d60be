# One rescuer for eleven survivors over 1.1 km2 (a fuzzed scenario, swarm_faults fuzz seed 5 of
# the first generator): it serves one collection and comes home spent. The rest can only be
# left unserved, and the mission must say so and end, not wait for max_duration_s. At the
# thesis' fixed rescue level: at the level the terrain allows, its one rescuer serves all eleven.
name: spent_rescuer
seed: 5
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[145, 720], [-184, 602], [-530, 212], [-575, -540], [-12, -393], [319, -186], [775, -53]]}
base_enu_m: [33, 1162]
search_height_m: 110
coverage_cell_m: 10
max_duration_s: 3600
rescue_level: fixed
wind: {speed_20ft_m_s: 1.3, from_direction_deg: 15, turbulence: false}
survivors:
  - {id: 1, position_enu_m: [346.954267828, 461.430951474]}
  - {id: 2, position_enu_m: [-5.0885720294, 414.610591572]}
  - {id: 3, position_enu_m: [-74.9881939985, -195.530712148]}
  - {id: 4, position_enu_m: [-332.577632522, 412.286139141]}
  - {id: 5, position_enu_m: [316.523493149, -87.3602915811]}
  - {id: 6, position_enu_m: [144.997756426, 719.990254931]}
  - {id: 7, position_enu_m: [-574.993086783, -539.992774529]}
  - {id: 8, position_enu_m: [-383.378992096, -489.960776144]}
  - {id: 9, position_enu_m: [29.9634729398, 415.594421834]}
  - {id: 10, position_enu_m: [464.081994367, 210.577055575]}
  - {id: 11, position_enu_m: [-314.991369216, -472.104107006]}
agents:
  - {id: 1, role: search, start_enu_m: [-57, 1162, 0]}
  - {id: 2, role: search, start_enu_m: [-42, 1162, 0]}
  - {id: 3, role: search, start_enu_m: [-27, 1162, 0]}
  - {id: 4, role: search, start_enu_m: [-12, 1162, 0]}
  - {id: 5, role: search, start_enu_m: [3, 1162, 0]}
  - {id: 6, role: search, start_enu_m: [18, 1162, 0]}
  - {id: 7, role: search, start_enu_m: [33, 1162, 0]}
  - {id: 8, role: search, start_enu_m: [48, 1162, 0]}
  - {id: 9, role: search, start_enu_m: [63, 1162, 0]}
  - {id: 10, role: search, start_enu_m: [78, 1162, 0]}
  - {id: 11, role: search, start_enu_m: [93, 1162, 0]}
  - {id: 12, role: rescue, start_enu_m: [108, 1162, 0]}
