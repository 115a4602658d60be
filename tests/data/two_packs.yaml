# One searcher on the rescue airframe against a W20 of 8.4 m/s, 1 km downwind of its area
# (a fuzzed scenario, swarm_faults fuzz seed 317, its area made 1.25 times as wide once the
# formation was paced to the wind and one pack swept all of it): one pack sweeps 88 % of the
# area before the way home against the wind takes what is left. With a crew at the base
# swapping the pack in 120 s it flies out again and finishes; without, the search ends short.
name: two_packs
seed: 317
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[-189, -311], [341, -123], [337, 139], [-106, 353], [-348, -113]]}
base_enu_m: [166, 1012]
search_height_m: 80
coverage_cell_m: 10
max_duration_s: 3600
battery_swap_s: 120
rescue_dispatch: as_found
wind: {speed_20ft_m_s: 8.4, from_direction_deg: 342, turbulence: true}
survivors:
  - {id: 1, position_enu_m: [-106.40445402, -15.4179316279]}
  - {id: 2, position_enu_m: [-113.365246413, 74.1152799575]}
agents:
  - {id: 1, role: search, start_enu_m: [166, 1012, 0], airframe: sar_1_5kg}
