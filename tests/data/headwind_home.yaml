# Fourteen searchers fly home 2 km into a quartering wind of 14 m/s at their levels, with
# turbulence (a fuzzed scenario, swarm_faults fuzz seed 17). Two ran flat over their base: the
# reserve took the top airspeed the gusts do not leave and the charge of a fuller pack.
name: headwind_home
seed: 17
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[426, 951], [-1032, 143], [735, -739]]}
base_enu_m: [1063, 935]
search_height_m: 82
coverage_cell_m: 10
max_duration_s: 3600
wind: {speed_20ft_m_s: 7.8, from_direction_deg: 35, turbulence: true}
meeting_points_enu_m: [[572.299919754, -555.520740434], [-252.274491016, -174.648967815], [-269.98580393, 429.479511193], [525.07041321, -152.323324361], [-194.554324676, -40.8829243805], [-424.923811065, 423.533509891], [-438.693222426, -33.1147215666], [482.224136863, -87.9755731226], [250.444800695, -150.920696868], [31.4918366588, -303.59499352], [35.0974186828, 626.926581545], [-591.658885701, 50.7743043314], [-581.682971805, 96.6424532792], [-178.588767055, 34.8673088415]]
survivors:
  - {id: 1, position_enu_m: [-740.78002736, 136.23907611]}
  - {id: 2, position_enu_m: [-1031.99000263, 142.999770603]}
agents:
  - {id: 1, role: search, start_enu_m: [958, 935, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [973, 935, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [988, 935, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [1003, 935, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [1018, 935, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [1033, 935, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [1048, 935, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [1063, 935, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [1078, 935, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [1093, 935, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [1108, 935, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [1123, 935, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [1138, 935, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [1153, 935, 0], airframe: sar_1_5kg}
