# Unit-test fixture: tools/scenarios/ch6/squadron_decentralised_5.yaml as the unit tests were written against it,
# kept here so that tuning the shipped file changes no unit test's result.
# Thesis chapter 6 (fig. 6.11): 5 searchers over a flat 1 km x 1 km area with the case
# study's ten survivors. squadron search in line abreast, decentralised (thesis 6.3.1): every searcher flies its slot of the shared plan.
name: squadron_decentralised_5
description: "squadron search in line abreast, decentralised (thesis 6.3.1): every searcher flies its slot of the shared plan, 5 searchers"
seed: 6
time_scale: 50
strategy: squadron_decentralised
area: {x_min_m: 0, y_min_m: 0, x_max_m: 1000, y_max_m: 1000}
base_enu_m: [500, 0]
search_height_m: 100
coverage_cell_m: 10
max_duration_s: 2400
survivors:
  - {id: 1, position_enu_m: [120, 180]}
  - {id: 2, position_enu_m: [170, 230]}
  - {id: 3, position_enu_m: [420, 860]}
  - {id: 4, position_enu_m: [470, 900]}
  - {id: 5, position_enu_m: [820, 780]}
  - {id: 6, position_enu_m: [610, 520]}
  - {id: 7, position_enu_m: [880, 150]}
  - {id: 8, position_enu_m: [920, 210]}
  - {id: 9, position_enu_m: [250, 560]}
  - {id: 10, position_enu_m: [660, 640]}
agents:
  - {id: 1, role: search, start_enu_m: [250, 50, 0]}
  - {id: 2, role: search, start_enu_m: [750, 50, 0]}
  - {id: 3, role: search, start_enu_m: [550, 50, 0]}
  - {id: 4, role: search, start_enu_m: [450, 50, 0]}
  - {id: 5, role: search, start_enu_m: [500, 50, 0]}
