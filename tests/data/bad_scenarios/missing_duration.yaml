name: bad
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
