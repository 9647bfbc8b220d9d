name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
obstacles:
  - {shape: mesh, file: building.obj, position: [50, 50, 0], scale: 0}
