name: bad
area: {x_min_m: 0, y_min_m: 0, x_max_m: 100, y_max_m: 100}
base_enu_m: [50, 0]
agents:
  - {id: 1, role: search, start_enu_m: [10, 10, 0]}
  - {id: 1, role: search, start_enu_m: [20, 10, 0]}
