name: bad
seed: -1
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
