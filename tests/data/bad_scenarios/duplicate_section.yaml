name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
vehicle:
  v_min: 10
vehicle:
  v_max: 20
