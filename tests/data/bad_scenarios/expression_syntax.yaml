name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: ["10*sin(t/16", 6, 4]}
