name: bad
duration: 2.01
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
