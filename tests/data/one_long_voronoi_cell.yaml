# Eleven searchers and two rescuers, hybrid search on the packs they took off with (a fuzzed
# scenario, swarm_faults fuzz seed 3965). The meeting points lie east of the middle, so the
# Voronoi cell of searcher 11's takes in the whole long west of the area: it swept that alone
# for 300 s while the others hovered with theirs done, and everyone went home on low packs
# with 99.97 % swept and survivor 1, in the west corner, never reported. Now the leader shares
# the busiest searcher's cells with the idle ones.
name: random_3965
seed: 3965
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[279, -238], [487, -126], [412, 640], [-120, 440], [-635, 140], [-383, -56], [-64, -410]]}
base_enu_m: [-630, -1171]
search_height_m: 97
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
terrain:
  peaks:
    - {center_enu_m: [263.957624814, 501.630073837], height_m: 96, width_x_m: 147, width_y_m: 124}
meeting_points_enu_m: [[70.7185969444, 2.25939333849], [369.391918029, -34.4054205604], [-41.6025684772, 131.231169231], [90.8768542053, 106.453030379], [258.132389971, 251.856404214], [225.202855585, 494.394662002], [389.769736921, 157.19744719], [238.445222369, 526.558335267], [118.122611709, 423.771588331], [166.667266187, -237.598002042], [-163.248198607, 117.934772998]]
survivors:
  - {id: 1, position_enu_m: [-634.990087878, 139.998677188]}
agents:
  - {id: 1, role: search, start_enu_m: [-720, -1171, 0]}
  - {id: 2, role: search, start_enu_m: [-705, -1171, 0]}
  - {id: 3, role: search, start_enu_m: [-690, -1171, 0]}
  - {id: 4, role: search, start_enu_m: [-675, -1171, 0]}
  - {id: 5, role: search, start_enu_m: [-660, -1171, 0]}
  - {id: 6, role: search, start_enu_m: [-645, -1171, 0]}
  - {id: 7, role: search, start_enu_m: [-630, -1171, 0]}
  - {id: 8, role: search, start_enu_m: [-615, -1171, 0]}
  - {id: 9, role: search, start_enu_m: [-600, -1171, 0]}
  - {id: 10, role: search, start_enu_m: [-585, -1171, 0]}
  - {id: 11, role: search, start_enu_m: [-570, -1171, 0]}
  - {id: 12, role: rescue, start_enu_m: [-555, -1171, 0]}
  - {id: 13, role: rescue, start_enu_m: [-540, -1171, 0]}
