# Eleven searchers sweep in a squadron over a 147 m peak (a fuzzed scenario, swarm_faults fuzz
# seed 38). One reached its start after the formation had set off and flew straight at its slot,
# at the level of the slot's ground, past the peak: into the peak's side at 126 m.
name: formation_peak
seed: 38
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[-289, -527], [403, 446], [-594, -92]]}
base_enu_m: [781, -304]
search_height_m: 66
coverage_cell_m: 10
max_duration_s: 3600
wind: {speed_20ft_m_s: 6.4, from_direction_deg: 128, turbulence: false}
terrain:
  peaks:
    - {center_enu_m: [-376.307619027, -248.425713942], height_m: 35, width_x_m: 190, width_y_m: 270}
    - {center_enu_m: [-148.85755493, 50.3303360982], height_m: 147, width_x_m: 67, width_y_m: 103}
agents:
  - {id: 1, role: search, start_enu_m: [691, -304, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [706, -304, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [721, -304, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [736, -304, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [751, -304, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [766, -304, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [781, -304, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [796, -304, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [811, -304, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [826, -304, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [841, -304, 0], airframe: sar_1_5kg}
  - {id: 12, role: rescue, start_enu_m: [856, -304, 0], airframe: sar_1_5kg}
