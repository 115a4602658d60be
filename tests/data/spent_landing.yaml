# Fourteen searchers fly a hybrid plan 1.2 km from their base and come home on what is left
# (a fuzzed scenario, swarm_faults fuzz seed 19). Four once fell onto the base: the climb to
# give way unwound on top of the descent (6 m/s), and a pack at 7 % cannot brake it.
name: spent_landing
seed: 19
time_scale: 50
strategy: hybrid
area: {polygon_enu_m: [[717, -405], [300, 767], [-368, -736]]}
base_enu_m: [-1063, -237]
search_height_m: 65
coverage_cell_m: 10
max_duration_s: 3600
rescue_dispatch: as_found
wind: {speed_20ft_m_s: 1.9, from_direction_deg: 59, turbulence: true}
meeting_points_enu_m: [[174.708262978, 109.093263731], [334.363824587, 339.503378684], [-231.651591644, -638.11237144], [560.490073309, -173.713185955], [287.364523806, -143.478922483], [440.391833529, 75.5439273895], [318.969761286, 282.176788943], [111.063833698, -210.874316021], [621.151383975, -374.662836216], [18.1225540013, -129.326655166], [53.6745912134, -399.430240284], [627.135754915, -265.405784617], [537.675029272, -227.824178379], [73.1318965986, -438.736941776]]
survivors:
  - {id: 1, position_enu_m: [299.999065786, 766.990043733]}
  - {id: 2, position_enu_m: [123.711907425, 370.337824087]}
  - {id: 3, position_enu_m: [-367.993090369, -735.992771099]}
  - {id: 4, position_enu_m: [278.952916325, 341.60884337]}
  - {id: 5, position_enu_m: [-229.971083044, -425.448006455]}
  - {id: 6, position_enu_m: [716.991274643, -404.995114497]}
  - {id: 7, position_enu_m: [346.451894341, -81.6829087482]}
  - {id: 8, position_enu_m: [-309.234894648, -718.067117471]}
  - {id: 9, position_enu_m: [280.259602527, 576.081768016]}
  - {id: 10, position_enu_m: [405.13745839, 412.379222804]}
agents:
  - {id: 1, role: search, start_enu_m: [-1168, -237, 0]}
  - {id: 2, role: search, start_enu_m: [-1153, -237, 0]}
  - {id: 3, role: search, start_enu_m: [-1138, -237, 0]}
  - {id: 4, role: search, start_enu_m: [-1123, -237, 0]}
  - {id: 5, role: search, start_enu_m: [-1108, -237, 0]}
  - {id: 6, role: search, start_enu_m: [-1093, -237, 0]}
  - {id: 7, role: search, start_enu_m: [-1078, -237, 0]}
  - {id: 8, role: search, start_enu_m: [-1063, -237, 0]}
  - {id: 9, role: search, start_enu_m: [-1048, -237, 0]}
  - {id: 10, role: search, start_enu_m: [-1033, -237, 0]}
  - {id: 11, role: search, start_enu_m: [-1018, -237, 0]}
  - {id: 12, role: search, start_enu_m: [-1003, -237, 0]}
  - {id: 13, role: search, start_enu_m: [-988, -237, 0]}
  - {id: 14, role: search, start_enu_m: [-973, -237, 0]}
