name: bad
duration: 2.0
leader: {start: [0, 0, 20], velocity: [6, 6, 0]}
swarm: {init: {h: [15, 25]}}
ground: {level: 0}
