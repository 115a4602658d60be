# Twenty-one searchers from a row of bases east of the area, distributed search
# (a fuzzed scenario, swarm_faults fuzz seed 3198): in file along the row at 31 s, searcher 8,
# slowed by the ones ahead, climbed for one below it into the level of searcher 9 overtaking
# it from behind: 9 was heard setting off 3.4 s before and, seen from where it was heard, was
# 25 m behind, out of the look-ahead (4.5 m). Traffic is now looked at from where its way on
# would have it too, and a climb is capped by what either the plan or the vehicle sees.
name: random_3198
seed: 3198
time_scale: 50
strategy: distributed
area: {polygon_enu_m: [[-833, -140], [231, -1342], [1376, -101], [180, 732], [-936, 583]]}
base_enu_m: [1673, -428]
search_height_m: 75
coverage_cell_m: 10
max_duration_s: 3600
battery_swap_s: 150
terrain:
  peaks:
    - {center_enu_m: [505.72511682, -107.682625669], height_m: 41, width_x_m: 124, width_y_m: 81}
survivors:
  - {id: 1, position_enu_m: [305.795835673, 396.471574233]}
  - {id: 2, position_enu_m: [-346.869208787, -315.720977734]}
  - {id: 3, position_enu_m: [143.291481957, 389.472928754]}
  - {id: 4, position_enu_m: [104.364001281, 400.326661202]}
  - {id: 5, position_enu_m: [840.34679172, -214.14308323]}
  - {id: 6, position_enu_m: [-321.456453267, -451.859913584]}
  - {id: 7, position_enu_m: [179.997809134, 731.990242946]}
  - {id: 8, position_enu_m: [-935.991721209, 582.994390934]}
  - {id: 9, position_enu_m: [18.3008781215, -656.434207481]}
  - {id: 10, position_enu_m: [-271.158629435, -423.183474788]}
  - {id: 11, position_enu_m: [-903.237852384, 431.798637913]}
  - {id: 12, position_enu_m: [1170.83431584, -323.354536713]}
agents:
  - {id: 1, role: search, start_enu_m: [1523, -428, 0], airframe: sar_1_5kg}
  - {id: 2, role: search, start_enu_m: [1538, -428, 0], airframe: sar_1_5kg}
  - {id: 3, role: search, start_enu_m: [1553, -428, 0], airframe: sar_1_5kg}
  - {id: 4, role: search, start_enu_m: [1568, -428, 0], airframe: sar_1_5kg}
  - {id: 5, role: search, start_enu_m: [1583, -428, 0], airframe: sar_1_5kg}
  - {id: 6, role: search, start_enu_m: [1598, -428, 0], airframe: sar_1_5kg}
  - {id: 7, role: search, start_enu_m: [1613, -428, 0], airframe: sar_1_5kg}
  - {id: 8, role: search, start_enu_m: [1628, -428, 0], airframe: sar_1_5kg}
  - {id: 9, role: search, start_enu_m: [1643, -428, 0], airframe: sar_1_5kg}
  - {id: 10, role: search, start_enu_m: [1658, -428, 0], airframe: sar_1_5kg}
  - {id: 11, role: search, start_enu_m: [1673, -428, 0], airframe: sar_1_5kg}
  - {id: 12, role: search, start_enu_m: [1688, -428, 0], airframe: sar_1_5kg}
  - {id: 13, role: search, start_enu_m: [1703, -428, 0], airframe: sar_1_5kg}
  - {id: 14, role: search, start_enu_m: [1718, -428, 0], airframe: sar_1_5kg}
  - {id: 15, role: search, start_enu_m: [1733, -428, 0], airframe: sar_1_5kg}
  - {id: 16, role: search, start_enu_m: [1748, -428, 0], airframe: sar_1_5kg}
  - {id: 17, role: search, start_enu_m: [1763, -428, 0], airframe: sar_1_5kg}
  - {id: 18, role: search, start_enu_m: [1778, -428, 0], airframe: sar_1_5kg}
  - {id: 19, role: search, start_enu_m: [1793, -428, 0], airframe: sar_1_5kg}
  - {id: 20, role: search, start_enu_m: [1808, -428, 0], airframe: sar_1_5kg}
  - {id: 21, role: search, start_enu_m: [1823, -428, 0], airframe: sar_1_5kg}
