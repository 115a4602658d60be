# Twenty searchers and five rescuers, survivors reported as found (a fuzzed scenario,
# swarm_faults fuzz seed 519). A searcher done with its cells hovered at its search level
# 4.5 m beside survivor 2; the rescuer sent there came straight down at the fixed level's
# end, its give-way climb at its 40 m limit, and sank through the searcher's level 4.5 m
# from it. Now its descent is held 10 m above that searcher until it has gone.
name: descent_beside_hover
seed: 519
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[331, -145], [361, -13], [315, 179], [110, 345], [-76, 354], [-285, 222], [-351, 87], [-338, -128], [-219, -288], [-75, -354], [134, -336]]}
base_enu_m: [-274, -534]
search_height_m: 72
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
rescue_level: fixed
battery_swap_s: 180
wind: {speed_20ft_m_s: 7, from_direction_deg: 345, turbulence: false}
meeting_points_enu_m: [[-136.941190546, 14.0785975889], [-0.106230449376, -319.107006076], [43.3447456632, 254.081104786], [-96.612238128, -229.030095726], [104.966147638, -79.6456544566], [-146.859108903, 192.30647207], [-119.643948125, 278.252745689], [19.9605555628, 158.991615049], [64.8996721699, -227.550072867], [-29.1913582527, -76.4689567601], [-5.88483839606, 268.066441903], [63.7252555928, -58.8734463649], [68.2765874761, 217.363291877], [53.0924824261, -131.804584401], [146.389584025, 21.3760532189], [109.654742389, -148.634344028], [288.684524307, 194.655363187], [1.62437020012, 262.573721745], [86.6477324442, 304.391262258], [-107.566867618, -126.436361061]]
survivors:
  - {id: 1, position_enu_m: [247.732704157, 40.8791905217]}
  - {id: 2, position_enu_m: [-74.9981165842, -353.990178964]}
  - {id: 3, position_enu_m: [133.996026559, -335.990823303]}
agents:
  - {id: 1, role: search, start_enu_m: [-454, -534, 0]}
  - {id: 2, role: search, start_enu_m: [-439, -534, 0]}
  - {id: 3, role: search, start_enu_m: [-424, -534, 0]}
  - {id: 4, role: search, start_enu_m: [-409, -534, 0]}
  - {id: 5, role: search, start_enu_m: [-394, -534, 0]}
  - {id: 6, role: search, start_enu_m: [-379, -534, 0]}
  - {id: 7, role: search, start_enu_m: [-364, -534, 0]}
  - {id: 8, role: search, start_enu_m: [-349, -534, 0]}
  - {id: 9, role: search, start_enu_m: [-334, -534, 0]}
  - {id: 10, role: search, start_enu_m: [-319, -534, 0]}
  - {id: 11, role: search, start_enu_m: [-304, -534, 0]}
  - {id: 12, role: search, start_enu_m: [-289, -534, 0]}
  - {id: 13, role: search, start_enu_m: [-274, -534, 0]}
  - {id: 14, role: search, start_enu_m: [-259, -534, 0]}
  - {id: 15, role: search, start_enu_m: [-244, -534, 0]}
  - {id: 16, role: search, start_enu_m: [-229, -534, 0]}
  - {id: 17, role: search, start_enu_m: [-214, -534, 0]}
  - {id: 18, role: search, start_enu_m: [-199, -534, 0]}
  - {id: 19, role: search, start_enu_m: [-184, -534, 0]}
  - {id: 20, role: search, start_enu_m: [-169, -534, 0]}
  - {id: 21, role: rescue, start_enu_m: [-154, -534, 0]}
  - {id: 22, role: rescue, start_enu_m: [-139, -534, 0]}
  - {id: 23, role: rescue, start_enu_m: [-124, -534, 0]}
  - {id: 24, role: rescue, start_enu_m: [-109, -534, 0]}
  - {id: 25, role: rescue, start_enu_m: [-94, -534, 0]}
