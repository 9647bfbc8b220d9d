# The browser test's run (tests/browser/view_page_test.js): a small swarm
# flying past one obstacle of every shape, two of them moving, so the top view
# shows cylinder, sphere and box tops, UAVs and a moving threat apart.
name: view_shapes
seed: 3
duration: 6.0
dt: 0.025
record_every: 4
safety_margin: 1.0
swarm:
  count: 8
  init: {x: [0, 10], y: [0, 10], h: [5, 15], speed: [5, 10], climb_rate: [0, 1], heading: [0.5, 1.0]}
vehicle: {tau_v: 5, tau_psi: 0.75, tau_hdot: 0.3, tau_h: 1, v_min: 5, v_max: 15, n_max: 5, climb_max: 5, glide_min: -5, g: 10, body_radius: 0.5}
controller: {type: starling}
sensor: {type: raycast, range: 15, azimuth_rays: 36, elevation_rays: 5, elevation_spread_deg: 60, rate_hz: 40}
leader:
  start: [5, 5, 10]
  velocity: [6, 6, 0]
obstacles:
  - {shape: cylinder, center: [75, 20], radius: 6, z: [-10, 60]}
  - {shape: sphere, center: [20, 75, 20], radius: 7}
  - {shape: box, center: [70, 70, 20], size: [12, 8, 40]}
  - {shape: sphere, center: [-40, 40, 20], radius: 5, motion: {type: constant_velocity, velocity: [0, -8, 0]}}
  - {shape: box, center: [40, -30, 10], size: [8, 8, 8], motion: {type: back_and_forth, to: [70, -30, 10], speed: 10}}
  - {shape: cylinder, center: [36, 32], radius: 3, z: [-10, 60]}   # on the leader's path: some UAVs evade
