# Three hosts of three agents and a ground-station host, for nine_agents.yaml. The addresses
# are what --print-commands and --write-scripts use; with --netns the lab gives its own. The
# ground host runs the primary discovery server and alpha the backup (--discovery server).
hosts:
  - {name: ground, address: 192.168.10.1, ground_station: true, discovery_server: 0}
  - {name: alpha, address: 192.168.10.11, agents: [1, 2, 3], discovery_server: 1}
  - {name: bravo, address: 192.168.10.12, agents: [4, 5, 6]}
  - {name: charlie, address: 192.168.10.13, agents: [7, 8, 9], clock_offset_ms: 300}
