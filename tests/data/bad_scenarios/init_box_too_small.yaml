name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
swarm: {count: 50, init: {x: [0, 1], y: [0, 1], h: [0, 1], min_separation: 1.5}}
