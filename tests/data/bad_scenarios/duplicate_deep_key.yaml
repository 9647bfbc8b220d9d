name: bad
duration: 2.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
obstacles:
  - {shape: cylinder, center: [50, 50], radius: 3}
  - shape: sphere
    center: [80, 80, 40]
    motion:
      type: back_and_forth
      to: [90, 80, 40]
      speed: 2
      to: [70, 80, 40]
    radius: 2
