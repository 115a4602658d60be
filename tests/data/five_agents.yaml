# Five searchers on a small flat area: the failure-detection integration test.
name: five_agents
area: {x_min_m: 0, y_min_m: 0, x_max_m: 500, y_max_m: 500}
base_enu_m: [250, 0]
time_scale: 20
comms: {state_rate_hz: 10}
agents:
  - {id: 1, role: search, start_enu_m: [50, 10, 0]}
  - {id: 2, role: search, start_enu_m: [150, 10, 0]}
  - {id: 3, role: search, start_enu_m: [250, 10, 0]}
  - {id: 4, role: search, start_enu_m: [350, 10, 0]}
  - {id: 5, role: search, start_enu_m: [450, 10, 0]}
