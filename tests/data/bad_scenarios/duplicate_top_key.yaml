name: bad
seed: 3
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
seed: 4
