# Four searchers in a squadron into a gusty 7.5 m/s wind over two peaks (a fuzzed scenario,
# swarm_faults fuzz seed 44). One reached its start 60 s after the formation set off, chased
# its slot with the raw setpoint at 27 m/s, and dove 100 m into the ground when the level over
# the peaks on the way fell away.
name: late_member
seed: 44
time_scale: 50
strategy: squadron_decentralised
area: {polygon_enu_m: [[333, 102], [225, 265], [5, 348], [-198, 286], [-337, 89], [-346, -41], [-254, -238], [-155, -312], [143, -318], [271, -218], [344, -54]]}
base_enu_m: [167, -146]
search_height_m: 73
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
wind: {speed_20ft_m_s: 7.5, from_direction_deg: 278, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [14.7295151994, -144.789543608], height_m: 91, width_x_m: 115, width_y_m: 178}
    - {center_enu_m: [3.55849813524, -138.156538415], height_m: 149, width_x_m: 68, width_y_m: 65}
agents:
  - {id: 1, role: search, start_enu_m: [137, -146, 0]}
  - {id: 2, role: search, start_enu_m: [152, -146, 0]}
  - {id: 3, role: search, start_enu_m: [167, -146, 0]}
  - {id: 4, role: search, start_enu_m: [182, -146, 0]}
