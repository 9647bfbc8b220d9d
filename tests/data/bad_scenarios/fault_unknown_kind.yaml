name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
swarm:
  count: 5
faults:
  - {uav: 1, at: 1, kind: engine}
