# Sixteen searchers and four rescuers from a row of bases, decentralised squadron search (a
# fuzzed scenario, swarm_faults fuzz seed 3004): survivor 1 lies 1.6 m from searcher 8's base.
# Rescuer 17, climbing out from that collection, waited under searcher 8 coming home over its
# base; when 8 came down to land, 17 could neither climb over it nor wait it out, and climbed
# into it (1.6 m). Now 8 waits over the rescuer there, and the rescuer stands aside, off its
# column, before it climbs.
name: random_3004
seed: 3004
time_scale: 50
strategy: squadron_decentralised
area: {polygon_enu_m: [[161, 291], [-68, 326], [-299, 146], [-313, -112], [-139, -302], [128, -307], [330, -40], [305, 133]]}
base_enu_m: [222, 68]
search_height_m: 116
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
battery_swap_s: 180
wind: {speed_20ft_m_s: 2.3, from_direction_deg: 295, turbulence: true}
terrain:
  peaks:
    - {center_enu_m: [0.295785757715, 130.885435806], height_m: 142, width_x_m: 34, width_y_m: 21}
survivors:
  - {id: 1, position_enu_m: [178.306600293, 68.8826232143]}
agents:
  - {id: 1, role: search, start_enu_m: [72, 68, 0]}
  - {id: 2, role: search, start_enu_m: [87, 68, 0]}
  - {id: 3, role: search, start_enu_m: [102, 68, 0]}
  - {id: 4, role: search, start_enu_m: [117, 68, 0]}
  - {id: 5, role: search, start_enu_m: [132, 68, 0]}
  - {id: 6, role: search, start_enu_m: [147, 68, 0]}
  - {id: 7, role: search, start_enu_m: [162, 68, 0]}
  - {id: 8, role: search, start_enu_m: [177, 68, 0]}
  - {id: 9, role: search, start_enu_m: [192, 68, 0]}
  - {id: 10, role: search, start_enu_m: [207, 68, 0]}
  - {id: 11, role: search, start_enu_m: [222, 68, 0]}
  - {id: 12, role: search, start_enu_m: [237, 68, 0]}
  - {id: 13, role: search, start_enu_m: [252, 68, 0]}
  - {id: 14, role: search, start_enu_m: [267, 68, 0]}
  - {id: 15, role: search, start_enu_m: [282, 68, 0]}
  - {id: 16, role: search, start_enu_m: [297, 68, 0]}
  - {id: 17, role: rescue, start_enu_m: [312, 68, 0]}
  - {id: 18, role: rescue, start_enu_m: [327, 68, 0]}
  - {id: 19, role: rescue, start_enu_m: [342, 68, 0]}
  - {id: 20, role: rescue, start_enu_m: [357, 68, 0]}
