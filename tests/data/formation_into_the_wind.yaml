# Five searchers in a squadron into a 6.5 m/s wind with turbulence (a fuzzed scenario,
# swarm_faults fuzz seed 827). Timed at cruise into a headwind they could not fly, the
# members fell behind their slots, each by its own lag, and one cut the corner of a turn
# across the way of another (4.9 m): the formation is now paced to what its slowest member
# makes against the forecast wind.
name: random_827
seed: 827
time_scale: 50
strategy: squadron_centralised
area: {polygon_enu_m: [[-261, 277], [-485, 88], [-275, -352], [95, -390], [211, -239], [486, -47], [320, 315], [-51, 194]]}
base_enu_m: [691, 232]
search_height_m: 116
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
rescue_level: fixed
battery_swap_s: 120
wind: {speed_20ft_m_s: 6.5, from_direction_deg: 286, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [-383.308707881, -73.0912727034], height_m: 25, width_x_m: 185, width_y_m: 247}
survivors:
  - {id: 1, position_enu_m: [27.2093554066, 95.6057837646]}
agents:
  - {id: 1, role: search, start_enu_m: [646, 232, 0]}
  - {id: 2, role: search, start_enu_m: [661, 232, 0]}
  - {id: 3, role: search, start_enu_m: [676, 232, 0]}
  - {id: 4, role: search, start_enu_m: [691, 232, 0]}
  - {id: 5, role: search, start_enu_m: [706, 232, 0]}
  - {id: 6, role: rescue, start_enu_m: [721, 232, 0]}
