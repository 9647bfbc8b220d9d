name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
ground: {height: 2}
