# A 3000 x 300 m strip searched by four searchers from a base at one short end: the place
# farthest from them is 3 km away, so no plan finishes before about 3 km / v, whatever A/(NWv)
# says (swarm_sim: search complete at 329 s, a strip 3 km long each, against the bound of
# 309 s; cut in blocks one after another it took 483 s).
name: long_strip
seed: 1
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[0, 0], [3000, 0], [3000, 300], [0, 300]]}
base_enu_m: [10, 150]
search_height_m: 80
coverage_cell_m: 10
max_duration_s: 3600
survivors:
  - {id: 1, position_enu_m: [2990, 290]}
agents:
  - {id: 1, role: search, start_enu_m: [10, 120, 0]}
  - {id: 2, role: search, start_enu_m: [10, 140, 0]}
  - {id: 3, role: search, start_enu_m: [10, 160, 0]}
  - {id: 4, role: search, start_enu_m: [10, 180, 0]}
